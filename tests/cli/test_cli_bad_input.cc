// SPDX-License-Identifier: MIT
// Bad input of every kind gets one clear line on stderr naming the file, the field and what was
// expected, exit code 2 (3 for a failed run), and leaves no results behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "build_info.h"

#include <sys/stat.h>

#include <filesystem>
#include <map>
#include <tuple>
#include <vector>

#include "cli_support.h"
#include "controllers/registry.h"
#include "observers/registry.h"
#include "plugin_host/catalog.h"
#include "references/reference.h"

namespace armbench::test_cli_bad_input {
namespace {

using armbench::testing::CliResult;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using ::testing::HasSubstr;

const std::string kModels = std::string(ARMBENCH_SOURCE_DIR) + "/models";

// A valid arm3 scenario body with one field replaced or added by `extra` (raw JSON members).
std::string Scenario(const std::string& extra, bool with_duration = true) {
  return std::string("{\"model\": \"") + kModels + "/arm3.xml\"," +
         (with_duration ? "\"duration\": 0.6," : "") +
         "\"reference\": {\"kind\": \"setpoint\", \"q\": [1, 1, 1]}," + extra + "}";
}

struct Case {
  const char* name;
  std::string scenario;  // file content ("" = do not write a file)
  std::string args;      // after "run <file>"; "$DIR" is replaced by the scratch directory
  std::string expected;  // substring of the one stderr line
  int code = 2;
  void (*setup)(const ScratchDir&) = nullptr;  // extra files (a FIFO, a directory, ...)
};

// gtest prints a parameter in test listings and failures: by its name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// Every entry under `root` with its size and modification time: "nothing outside the output
// directory touched" means this is the same before and after a failed run.
std::map<std::string, std::string> Snapshot(const std::filesystem::path& root) {
  std::map<std::string, std::string> entries;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    struct stat st;
    lstat(e.path().c_str(), &st);
    entries[e.path().string()] = std::to_string(st.st_mode) + " " + std::to_string(st.st_size) +
                                 " " + std::to_string(st.st_mtim.tv_sec) + "." +
                                 std::to_string(st.st_mtim.tv_nsec);
  }
  return entries;
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

class BadInput : public ::testing::TestWithParam<Case> {};

// Each bad input below gives its exit code and one line "armbench: ..." with the expected text,
// and the run leaves no output directory and changes nothing else in the directory.
TEST_P(BadInput, OneLineAndExitCode) {
  const Case& c = GetParam();
  ScratchDir dir;
  const std::string file = dir / "x.json";
  if (!c.scenario.empty()) WriteFile(file, c.scenario);
  if (c.setup) c.setup(dir);
  const auto before = Snapshot(dir.path());
  const std::string out = dir / "out";
  CliResult r = RunArmbench("run " + file + " --out " + out + " " +
                            Replace(c.args, "$DIR", dir.path().string()));
  EXPECT_EQ(r.exit_code, c.code) << r.err;
  EXPECT_THAT(r.err, HasSubstr(c.expected));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_THAT(r.err, ::testing::StartsWith("armbench: ")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "a failed run must not leave results";
  EXPECT_EQ(Snapshot(dir.path()), before) << "a failed run must not touch anything else";
}

// Building blocks of the malformed inputs below.
std::string Repeat(const std::string& s, int n) {
  std::string r;
  for (int i = 0; i < n; ++i) r += s;
  return r;
}
std::string Range(int n) {
  std::string r;
  for (int i = 0; i < n; ++i) r += (i ? "," : "") + std::to_string(i);
  return r;
}
const std::string kVariants =
    ", \"variants\": [{\"name\": \"a\", \"set\": {\"controller\": {\"kind\": \"sofpd_s\"}}}]";
std::string WithVariantName(const std::string& json_name) {
  return Scenario(std::string("\"controller\": {\"kind\": \"sofpd_s\"}") +
                  ", \"variants\": [{\"name\": " + json_name + ", \"set\": {}}]");
}
std::string WithAxis(const std::string& axis_members) {
  return Scenario(std::string("\"controller\": {\"kind\": \"sofpd_s\"}") +
                  ", \"sweep\": {\"axes\": [{" + axis_members + "}]}");
}
std::string WithObserverId(const std::string& json_id) {
  return Scenario(std::string("\"controller\": {\"kind\": \"sofpd_s\"}") +
                  ", \"observers\": [{\"kind\": \"stsmo\", \"id\": " + json_id + "}]");
}
void MakeFifo(const ScratchDir& dir) { mkfifo((dir / "fifo.xml").c_str(), 0644); }
void MakeDirectory(const ScratchDir& dir) { std::filesystem::create_directory(dir / "dir.xml"); }

const std::string kCtl = "\"controller\": {\"kind\": \"sofpd_s\"}";

INSTANTIATE_TEST_SUITE_P(
    Scenarios, BadInput,
    ::testing::Values(
        Case{"unknown_top_field", Scenario(kCtl + ", \"duraton\": 3"), "",
             "x.json: duraton: unknown field; expected one of: name,"},
        Case{"negative_gain",
             Scenario("\"controller\": {\"kind\": \"sofpd_s\", \"kp\": [10, 6, -1]}"), "",
             "x.json: controller.kp[2]: expected a number > 0, got -1"},
        Case{"unknown_controller", Scenario("\"controller\": {\"kind\": \"pid\"}"), "",
             "x.json: controller.kind: unknown controller 'pid'; expected one of: lopd_s, "
             "pd_gravity, sofpd, sofpd_s, sopd, sopd_s"},
        Case{"missing_duration", Scenario(kCtl, false), "",
             "x.json: duration: required field is missing"},
        Case{"rk4_rejected", Scenario(kCtl + ", \"integrator\": \"RK4\""), "",
             "x.json: integrator: expected one of: euler, implicit; got \"RK4\""},
        Case{"invalid_json", "{\"model\": ", "", "x.json: invalid JSON"},
        Case{"missing_model", "{\"model\": \"nope.xml\", \"duration\": 1}", "",
             "x.json: model: cannot load model"},
        Case{"wrong_length_gain",
             Scenario("\"controller\": {\"kind\": \"sofpd_s\", \"kd\": [1, 2]}"), "",
             "x.json: controller.kd: expected 3 values (one per joint) or one scalar, got 2"},
        Case{"unknown_nested_field",
             Scenario(kCtl + ", \"sensors\": {\"position\": {\"noise\": 1}}"), "",
             "x.json: sensors.position.noise: unknown field; expected one of: noise_std, "
             "resolution"},
        Case{"negative_noise",
             Scenario(kCtl + ", \"sensors\": {\"position\": {\"noise_std\": -1}}"), "",
             "x.json: sensors.position.noise_std: expected a number >= 0, got -1"},
        Case{"unknown_observer", Scenario(kCtl + ", \"observers\": [{\"kind\": \"kalman\"}]"), "",
             "x.json: observers[0].kind: unknown observer 'kalman'; expected one of: " +
                 PluginCatalog::Builtins()->ObserverNames()},
        Case{"duplicate_observer_id",
             Scenario(kCtl + ", \"observers\": [{\"kind\": \"stsmo\"}, {\"kind\": \"stsmo\"}]"), "",
             "x.json: observers[1].id: duplicate observer id \"stsmo\""},
        Case{"nan_like_gain", Scenario("\"controller\": {\"kind\": \"sofpd_s\", \"a1\": 1.5}"), "",
             "x.json: controller.a1: expected a number in (0, 1), got 1.5"},
        Case{"wrong_type", Scenario(kCtl + ", \"duration\": \"long\"", false), "",
             "x.json: duration: expected a number > 0, got \"long\""},
        Case{"set_unknown_path", Scenario(kCtl), "--set controler.kp=1",
             "--set controler.kp=1: controler: unknown field"},
        Case{"set_bad_syntax", Scenario(kCtl), "--set duration",
             "--set duration: expected PATH=JSON"},
        Case{"set_bad_value", Scenario(kCtl), "--set controller.kp=-3",
             "--set controller.kp=-3: controller.kp: expected a number > 0, got -3"},
        Case{"missing_file", "", "",
             "x.json: cannot open scenario file: No such file or directory"},
        // A typo gets its nearest spelling.
        Case{"misspelled_field_hint", Scenario(kCtl + ", \"duraton\": 3"), "",
             "; did you mean 'duration'?"},
        Case{"misspelled_nested_field",
             Scenario(kCtl + ", \"sensors\": {\"position\": {\"noise_sdt\": 1}}"), "",
             "x.json: sensors.position.noise_sdt: unknown field; expected one of: noise_std, "
             "resolution; did you mean 'noise_std'?"},
        Case{"misspelled_controller", Scenario("\"controller\": {\"kind\": \"sofpd_z\"}"), "",
             "did you mean 'sofpd_s'?"},
        Case{"misspelled_observer", Scenario(kCtl + ", \"observers\": [{\"kind\": \"stmso\"}]"), "",
             "x.json: observers[0].kind: unknown observer 'stmso'; expected one of:"},
        Case{"misspelled_observer_hint",
             Scenario(kCtl + ", \"observers\": [{\"kind\": \"stmso\"}]"), "",
             "did you mean 'stsmo'?"},
        Case{"misspelled_reference", Scenario(kCtl), "--set 'reference.kind=\"setpont\"'",
             "reference.kind: unknown reference 'setpont'; expected one of:"},
        Case{"misspelled_reference_hint", Scenario(kCtl), "--set 'reference.kind=\"setpont\"'",
             "did you mean 'setpoint'?"},
        Case{"misspelled_report", Scenario(kCtl + ", \"report\": \"controller_studdy\""), "",
             "x.json: report: expected one of:"},
        Case{"misspelled_report_hint", Scenario(kCtl + ", \"report\": \"controller_studdy\""), "",
             "got \"controller_studdy\"; did you mean 'controller_study'?"},
        Case{"misspelled_variant_member",
             Scenario(kCtl + ", \"variants\": [{\"name\": \"a\", \"set\": {}, \"nmae\": 1}]"), "",
             "x.json: variants[0].nmae: unknown field; expected one of: name, set; did you mean "
             "'name'?"},
        // provenance is informational, but only armbench's own fields.
        Case{"provenance_unknown_field", Scenario(kCtl + ", \"provenance\": {\"junk\": 1}"), "",
             "x.json: provenance.junk: unknown field; expected one of: armbench_version,"},
        // Nesting past the parser's limit names where.
        Case{"nesting_too_deep",
             Scenario(kCtl + ", \"description\": " + Repeat("[", 70) + Repeat("]", 70)), "",
             "x.json: description" + Repeat("[0]", 64) +
                 ": invalid JSON: nesting deeper than 64 levels"},
        // The scenario's video fields are named in their own errors.
        Case{"video_size_odd", Scenario(kCtl + ", \"video\": {\"size\": \"641x480\"}"),
             "--frame 0.1 $DIR/f.png", "x.json: video.size: expected even width and height"},
        Case{"video_fps_too_high", Scenario(kCtl + ", \"video\": {\"fps\": 5000}"),
             "--frame 0.1 $DIR/f.png", "x.json: video.fps: expected a frame rate in [0.01, 1000]"},
        Case{"video_camera_unknown", Scenario(kCtl + ", \"video\": {\"camera\": \"nope\"}"),
             "--frame 0.1 $DIR/f.png", "x.json: video.camera: camera 'nope' not found in model"},
        Case{"option_size_named", Scenario(kCtl), "--frame 0.1 $DIR/f.png --size 641x480",
             "--size 641x480: expected even width and height"},
        // Found by the structural mutator: an integer beyond its member's type was converted
        // (2147483648 draws became -2147483648) instead of refused.
        Case{"draws_beyond_int",
             Scenario(kCtl + ", \"ensemble\": {\"setpoints\": {\"draws\": 2147483648}}"), "",
             "x.json: ensemble.setpoints.draws: expected an integer in [0, 2147483647], got "
             "2147483648"},
        Case{"bad_jobs", Scenario(kCtl), "--jobs 0", "command line: --jobs"},
        Case{"unknown_flag", Scenario(kCtl), "--speed 3", "command line:"},
        Case{"diverged_run",
             Scenario("\"controller\": {\"kind\": \"pd_gravity\", \"kp\": 1e9, \"kd\": 1e7}, "
                      "\"plant\": {\"torque_limit\": \"ignore\"}"),
             "", "x.json: run failed at t = ", 3},
        // Names become path components: one alphabet, checked at load (names.h).
        Case{"name_climbs_out", Scenario(kCtl + ", \"name\": \"../../src\""), "",
             "x.json: name: expected a name of 1..200 characters from [A-Za-z0-9._+=-]"},
        Case{"name_dot", Scenario(kCtl + ", \"name\": \".\""), "", "x.json: name: expected a name"},
        Case{"name_empty", Scenario(kCtl + ", \"name\": \"\""), "", "which is empty"},
        Case{"name_slash", Scenario(kCtl + ", \"name\": \"a/b\""), "", "which contains '/'"},
        Case{"name_tab", Scenario(kCtl + ", \"name\": \"a\\tb\""), "", "contains byte 0x09"},
        Case{"name_bel", Scenario(kCtl + ", \"name\": \"a\\u0007\""), "", "contains byte 0x07"},
        Case{"name_leading_dash", Scenario(kCtl + ", \"name\": \"-rf\""), "",
             "which starts with '-'"},
        Case{"name_too_long", Scenario(kCtl + ", \"name\": \"" + Repeat("n", 300) + "\""), "",
             "which has 300 characters (at most 200)"},
        Case{"name_non_ascii", Scenario(kCtl + ", \"name\": \"caf\u00e9\""), "",
             "contains byte 0xc3"},
        Case{"set_name_climbs_out", Scenario(kCtl), "--set name=../../src",
             "--set name=../../src: name: expected a name"},
        Case{"variant_name_too_long", WithVariantName("\"" + Repeat("v", 300) + "\""), "",
             "x.json: variants[0].name: expected a name of 1..100 characters"},
        Case{"variant_name_dotdot", WithVariantName("\"..\""), "",
             "x.json: variants[0].name: expected a name"},
        Case{"variant_name_tab", WithVariantName("\"a\\tb\""), "",
             "x.json: variants[0].name: expected a name"},
        Case{"variant_name_not_string", WithVariantName("3"), "",
             "x.json: variants[0].name: expected a string"},
        Case{"variant_duplicate_name",
             Scenario(kCtl + ", \"variants\": [{\"name\": \"a\", \"set\": {}}, {\"name\": "
                             "\"a\", \"set\": {}}]"),
             "", "x.json: variants[1].name: duplicate variant name \"a\""},
        Case{"variant_set_not_object",
             Scenario(kCtl + ", \"variants\": [{\"name\": \"a\", \"set\": 3}]"), "",
             "x.json: variants[0].set: expected an object"},
        Case{"variant_unknown_member",
             Scenario(kCtl + ", \"variants\": [{\"name\": \"a\", \"set\": {}, \"sett\": 1}]"), "",
             "x.json: variants[0].sett: unknown field"},
        Case{"variants_empty", Scenario(kCtl + ", \"variants\": []"), "",
             "x.json: variants: expected a non-empty array"},
        Case{"variant_sets_unknown_field",
             Scenario(kCtl + ", \"variants\": [{\"name\": \"a\", \"set\": {\"controler\": 1}}]"),
             "", "variants a: controler: unknown field"},
        Case{"observer_id_slash", WithObserverId("\"a/b\""), "",
             "x.json: observers[0].id: expected a name"},
        Case{"observer_id_bel", WithObserverId("\"a\\u0007\""), "",
             "x.json: observers[0].id: expected a name"},
        Case{"observer_id_comma", WithObserverId("\"a,b\""), "", "which contains ','"},
        Case{"axis_name_climbs_out", Scenario(kCtl),
             "--set 'sweep={\"axes\":[{\"name\":\"../../escaped\",\"paths\":[\"seed\"],"
             "\"values\":[1]}]}'",
             "sweep.axes[0].name: expected a name"},
        Case{"axis_label_slash",
             WithAxis("\"name\": \"s\", \"paths\": [\"seed\"], \"values\": [1], \"labels\": "
                      "[\"a/b\"]"),
             "", "x.json: sweep.axes[0].labels[0]: expected a name"},
        Case{"axis_labels_wrong_count",
             WithAxis("\"name\": \"s\", \"paths\": [\"seed\"], \"values\": [1, 2], \"labels\": "
                      "[\"a\"]"),
             "", "x.json: sweep.axes[0].labels: expected an array of 2 names"},
        Case{"axis_duplicate_values",
             WithAxis("\"name\": \"s\", \"paths\": [\"seed\"], \"values\": [1, 2, 1]"), "",
             "x.json: sweep.axes[0].values[2]: duplicate value 1"},
        Case{"axis_duplicate_labels",
             WithAxis("\"name\": \"s\", \"paths\": [\"seed\"], \"values\": [1, 2], \"labels\": "
                      "[\"x\", \"x\"]"),
             "", "x.json: sweep.axes[0].labels[1]: duplicate label \"x\""},
        Case{"axis_derived_labels_collide",
             WithAxis("\"name\": \"d\", \"paths\": [\"description\"], \"values\": [\"a b\", "
                      "\"a/b\"]"),
             "", "x.json: sweep.axes[0].values[1]: duplicate label \"a_b\""},
        Case{"axis_value_label_too_long",
             WithAxis("\"name\": \"d\", \"paths\": [\"description\"], \"values\": [\"" +
                      Repeat("x", 150) + "\"]"),
             "", "x.json: sweep.axes[0].values[0] (its label): expected a name"},
        Case{"axis_duplicate_names",
             Scenario(kCtl + ", \"sweep\": {\"axes\": [{\"name\": \"s\", \"paths\": [\"seed\"], "
                             "\"values\": [1]}, {\"name\": \"s\", \"paths\": [\"duration\"], "
                             "\"values\": [0.1]}]}"),
             "", "x.json: sweep.axes[1].name: duplicate axis name \"s\""},
        Case{"sweep_too_many_combinations", Scenario(kCtl),
             "--set 'sweep.axes=[{\"name\":\"a\",\"paths\":[\"seed\"],\"values\":[" + Range(1000) +
                 "]},{\"name\":\"b\",\"paths\":[\"seed\"],\"values\":[" + Range(1000) + "]}]'",
             "sweep.axes[1].values: expected at most 100000 sweep combinations"},
        Case{"sweep_and_variants",
             Scenario(kCtl + kVariants +
                      ", \"sweep\": {\"axes\": [{\"name\": \"s\", \"paths\": [\"seed\"], "
                      "\"values\": [1]}]}"),
             "", "x.json: sweep: expected either variants or sweep, not both"},
        Case{"sweep_unknown_member", Scenario(kCtl + ", \"sweep\": {\"axes\": [], \"axis\": 1}"),
             "", "x.json: sweep.axis: unknown field"},
        Case{"set_shadows_sweep_axis",
             WithAxis("\"name\": \"s\", \"paths\": [\"seed\"], \"values\": [1, 2]"), "--set seed=3",
             "--set seed=3: sets what sweep axis \"s\" (sweep.axes[0]) varies"},
        // Zero-step runs, empty windows, integers out of range.
        Case{"zero_steps", Scenario(kCtl), "--set duration=1e-4",
             "duration: expected a run of at least 2 steps"},
        Case{"huge_timestep", Scenario(kCtl + ", \"timestep\": 1e308"), "",
             "x.json: duration: expected a run of at least 2 steps"},
        Case{"too_many_steps", Scenario(kCtl), "--set duration=1e12",
             "duration: expected at most 100000000 steps"},
        Case{"record_too_large", Scenario(kCtl), "--set duration=1e5",
             "duration: expected a run whose record fits in 4 GiB"},
        Case{"number_overflow", Scenario(kCtl + ", \"duration\": 1e999", false), "",
             "x.json: invalid JSON: number overflow"},
        Case{"empty_metrics_window", Scenario(kCtl + ", \"metrics\": {\"from\": 0.6}"), "",
             "x.json: metrics.from: expected the start of the metrics window before the last step"},
        Case{"metrics_window_beyond_run", Scenario(kCtl + ", \"metrics\": {\"from\": 1e300}"), "",
             "x.json: metrics.from: expected the start"},
        Case{"log_every_overflows_int", Scenario(kCtl + ", \"log\": {\"every\": 3e9}"), "",
             "x.json: log.every: expected an integer in [1, 100000000], got 3000000000"},
        Case{"control_period_overflows_int", Scenario(kCtl + ", \"control_period_steps\": 3e9"), "",
             "x.json: control_period_steps: expected an integer in [1, 100000000]"},
        Case{"seed_beyond_uint64", Scenario(kCtl + ", \"seed\": 18446744073709551616"), "",
             "x.json: seed: expected an integer in [0, 9007199254740991]"},
        Case{"seed_max_uint64", Scenario(kCtl + ", \"seed\": 18446744073709551615"), "",
             "x.json: seed: expected an integer in [0, 9007199254740991]"},
        Case{"seed_negative", Scenario(kCtl + ", \"seed\": -1"), "", "x.json: seed: expected"},
        Case{"seed_fraction", Scenario(kCtl + ", \"seed\": 1.5"), "", "x.json: seed: expected"},
        Case{"set_index_beyond_long", Scenario(kCtl),
             "--set 'observers[99999999999999999999].k1=1'", "is too large"},
        Case{"set_index_out_of_range", Scenario(kCtl + ", \"observers\": []"),
             "--set 'observers[3].k1=1'", "observers[3]: index out of range"},
        // Malformed JSON and text.
        Case{"set_invalid_utf8", Scenario(kCtl), "--set \"description=$(printf '\\377\\376')\"",
             "expected UTF-8 text"},
        Case{"file_invalid_utf8", Scenario(kCtl + ", \"description\": \"\xff\""), "",
             "x.json: invalid JSON"},
        Case{"deep_nesting",
             Scenario(kCtl + ", \"description\": " + Repeat("{\"a\":", 35000) + "1" +
                      Repeat("}", 35000)),
             "",
             "x.json: description.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a"},
        Case{"deep_nesting_in_set", Scenario(kCtl),
             "--set 'description=" + Repeat("[", 100) + Repeat("]", 100) + "'",
             "nesting deeper than 64 levels"},
        Case{"duplicate_key", Scenario(kCtl + ", \"duration\": 0.2"), "",
             "x.json: duration: invalid JSON: duplicate key \"duration\""},
        Case{"duplicate_nested_key",
             Scenario("\"controller\": {\"kind\": \"sofpd_s\", \"kind\": \"sopd\"}"), "",
             "x.json: controller.kind: invalid JSON: duplicate key \"kind\""},
        Case{"duplicate_key_in_set", Scenario(kCtl),
             "--set 'controller={\"kind\":\"sopd\",\"kind\":\"sofpd\"}'", "duplicate key \"kind\""},
        Case{"top_level_array", "[1, 2]", "", "x.json: expected a JSON object at the top level"},
        Case{"empty_file", " ", "", "x.json: invalid JSON"},
        Case{"scenario_is_directory", "", "", "x.json: expected a scenario file", 2,
             [](const ScratchDir& d) { std::filesystem::create_directory(d / "x.json"); }},
        // Resources and shapes.
        Case{"too_many_observers",
             Scenario(kCtl + ", \"observers\": [" + Repeat("{\"kind\": \"stsmo\"},", 32) +
                      "{\"kind\": \"stsmo\"}]"),
             "", "x.json: observers: expected at most 32 observers, got 33"},
        Case{"observers_not_array", Scenario(kCtl + ", \"observers\": {}"), "",
             "x.json: observers: expected an array"},
        Case{"provenance_not_object", Scenario(kCtl + ", \"provenance\": \"x\""), "",
             "x.json: provenance: expected an object"},
        Case{"model_is_fifo",
             "{\"model\": \"fifo.xml\", \"duration\": 0.1, \"reference\": {\"kind\": \"setpoint\", "
             "\"q\": [1, 1, 1]}, " +
                 kCtl + "}",
             "", "x.json: model: cannot load model", 2, MakeFifo},
        Case{"model_is_directory",
             "{\"model\": \"dir.xml\", \"duration\": 0.1, \"reference\": {\"kind\": \"setpoint\", "
             "\"q\": [1, 1, 1]}, " +
                 kCtl + "}",
             "", "expected a regular file", 2, MakeDirectory},
        Case{"report_sweep_on_variants", Scenario(kCtl + kVariants), "--set report=sweep",
             "--set report=sweep: report: sweep needs a sweep (sweep.axes); this scenario has "
             "variants"},
        Case{"report_controller_study_single_run", Scenario(kCtl), "--set report=controller_study",
             "report: controller_study needs variants"},
        Case{"report_table2_without_observers", Scenario(kCtl), "--set report=observer_table2",
             "report: observer_table2 needs a linear and an stsmo observer in every run"},
        Case{"report_controller_study_sinusoid",
             Scenario(kCtl + kVariants + ", \"report\": \"controller_study\""),
             "--set 'variants[0].set.reference={\"kind\":\"sinusoid\",\"amplitude\":[[1],[1],[1]],"
             "\"frequency_hz\":[[1],[1],[1]],\"phase\":[[0],[0],[0]]}'",
             "report: controller_study needs a setpoint reference in every variant"},
        Case{"video_size_overflow", Scenario(kCtl + ", \"video\": {\"size\": \"99999999999x2\"}"),
             "", "x.json: video.size: expected WIDTHxHEIGHT"},
        Case{"video_size_negative", Scenario(kCtl + ", \"video\": {\"size\": \"-2x2\"}"), "",
             "x.json: video.size: expected WIDTHxHEIGHT"},
        Case{"unknown_integrator", Scenario(kCtl + ", \"integrator\": \"rk4\""), "",
             "x.json: integrator: expected one of"},
        Case{"unknown_torque_limit", Scenario(kCtl + ", \"plant\": {\"torque_limit\": \"x\"}"), "",
             "x.json: plant.torque_limit: expected one of: clamp, ignore"}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// A model whose joint is a slide, not a hinge, is exit 2 from validate, naming "x.json: model"
// and saying a hinge was expected.
TEST(BadModel, NotAnArm) {
  ScratchDir dir;
  WriteFile(
      dir / "slide.xml",
      "<mujoco><worldbody><body><joint name='s' type='slide'/><geom size='0.1'/></body></worldbody>"
      "<actuator><motor joint='s'/></actuator></mujoco>");
  WriteFile(dir / "x.json",
            "{\"model\": \"slide.xml\", \"duration\": 1, \"reference\": {\"kind\": \"setpoint\", "
            "\"q\": [0]},"
            "\"controller\": {\"kind\": \"pd_gravity\"}}");
  CliResult r = RunArmbench("validate " + (dir / "x.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("x.json: model"));
  EXPECT_THAT(r.err, HasSubstr("hinge"));
}

// Reports on committed scenarios: a report the scenario's shape cannot feed is one
// line and exit 2 (was exit 1, and exit 0 printing nothing), before anything runs.
TEST(CommittedScenarios, ReportMustMatchTheShape) {
  const std::string dir = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/";
  ScratchDir out;
  for (const auto& [file, set, expected] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"arm3_sim2.json", "report=sweep", "report: sweep needs a sweep"},
           {"er3_table2.json", "report=controller_study",
            "report: controller_study needs variants"},
           {"arm3_sim2.json", "duration=1e-4", "duration: expected a run of at least 2 steps"}}) {
    CliResult r =
        RunArmbench("run " + dir + file + " --set " + set + " --out " + (out / "o") + " --quiet");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(expected));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out / "o"));
  }
}

// A path longer than a file name may be (NAME_MAX) is bad input with the system's reason, in
// each command that looks a user's path up (was an uncaught filesystem_error: exit 1).
TEST(OverlongPaths, AreBadInputNotInternalErrors) {
  ScratchDir dir;
  const std::string longname = dir / std::string(300, 'y');
  WriteFile(dir / "x.json", "{\"base\": \"" + std::string(300, 'y') + ".json\"}");
  for (const std::string& args : {"validate " + (dir / "x.json"), "plot " + longname,
                                  "init --model " + std::string(ARMBENCH_SOURCE_DIR) +
                                      "/models/arm3.xml -o " + longname + ".json"}) {
    CliResult r = RunArmbench(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr("File name too long")) << args;
  }
  // The index lists what it can and says which directory it could not list, and why.
  CliResult r = RunArmbench("plot --index " + (dir / "idx") + " " + longname);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("not listed: no report.html (File name too long)"));
  EXPECT_TRUE(std::filesystem::exists(dir / "idx/index.html"));
}

// validate accepts every scenario in scenarios/ (exit 0, ": ok (").
TEST(Validate, AcceptsEveryCommittedScenario) {
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(ARMBENCH_SOURCE_DIR) + "/scenarios")) {
    if (e.path().extension() != ".json") continue;
    CliResult r = RunArmbench("validate " + e.path().string());
    EXPECT_EQ(r.exit_code, 0) << e.path() << ": " << r.err;
    EXPECT_THAT(r.out, HasSubstr(": ok ("));
  }
}

// `armbench list` names every registered controller, observer and reference with its defaults
// (stsmo's k3 = 1800), and `list --schema` shows the scenario fields (sensors.position).
TEST(List, ShowsEveryFamilyWithDefaults) {
  CliResult r = RunArmbench("list");
  EXPECT_EQ(r.exit_code, 0);
  auto expect_listed = [&r](const auto& table) {
    for (const auto& info : table)
      EXPECT_THAT(r.out, HasSubstr(std::string("  ") + info.name + ": "));
  };
  expect_listed(ControllerRegistry());
  expect_listed(ObserverRegistry());
  expect_listed(ReferenceRegistry());
  EXPECT_THAT(r.out, HasSubstr("1800"));  // stsmo k3 default
  CliResult s = RunArmbench("list --schema");
  EXPECT_EQ(s.exit_code, 0);
  EXPECT_THAT(s.out, HasSubstr("sensors.position"));
}

}  // namespace
}  // namespace armbench::test_cli_bad_input
