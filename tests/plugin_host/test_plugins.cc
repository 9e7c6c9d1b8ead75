// SPDX-License-Identifier: MIT
// Plugins loaded from shared libraries (include/armbench/plugin.h): they run like built-ins,
// the C port of `linear` reproduces the built-in bit for bit, the result records them, and
// every way a library can be wrong is one line and exit 2 before anything is written. The CI
// runs this under ASan too (it loads real libraries with dlopen).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "armbench/plugin.h"
#include "cli_support.h"

namespace test_plugins {
namespace {

using armbench::testing::CliResult;
using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string Lib(const std::string& target) {
  return std::string(ARMBENCH_TEST_PLUGIN_DIR) + "/lib" + target + ".so";
}

const std::string kTable2 = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/er3_table2.json";
const std::string kAddCLinear = "--set 'observers[+]={\"kind\":\"c_linear\"}'";

int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// The columns of a CSV whose name starts with `prefix`, by name without the prefix.
std::map<std::string, std::vector<std::string>> Columns(const std::string& csv,
                                                        const std::string& prefix) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) names.push_back(cell);
  std::map<std::string, std::vector<std::string>> out;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    size_t k = 0;
    for (std::string cell; std::getline(row, cell, ','); ++k)
      if (k < names.size() && names[k].rfind(prefix, 0) == 0)
        out[names[k].substr(prefix.size())].push_back(cell);
  }
  return out;
}

// The claim: the pure-C port of eq. (40) through the ABI (nominal dynamics by function
// pointers) gives the built-in's estimates and scores exactly, not approximately.
TEST(Plugins, CPortEqualsBuiltIn) {
  ScratchDir dir;
  const CliResult r =
      RunArmbench("run " + kTable2 + " --plugin " + Lib("example_c_linear") + " " + kAddCLinear +
                  " --set duration=1.5 --quiet --out " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = json::parse(ReadFile(dir / "out/metrics.json"));
  ASSERT_TRUE(m["observers"].contains("c_linear")) << m["observers"].dump();
  json port = m["observers"]["c_linear"], builtin_scores = m["observers"]["linear"];
  EXPECT_EQ(port["kind"], "c_linear");
  port.erase("kind");
  builtin_scores.erase("kind");
  EXPECT_EQ(port, builtin_scores);
  const std::string csv = ReadFile(dir / "out/timeseries.csv");
  const auto port_columns = Columns(csv, "c_linear."), builtin_columns = Columns(csv, "linear.");
  ASSERT_FALSE(port_columns.empty());
  EXPECT_EQ(port_columns, builtin_columns);
}

// The claim: Table 2 with the port as the paper's baseline is the built-in's Table 2.
TEST(Plugins, PortAsBaselineTable2) {
  ScratchDir dir;
  const std::string common =
      " --set duration=1.5 --quiet --plugin " + Lib("example_c_linear") + " " + kAddCLinear;
  const CliResult a = RunArmbench("run " + kTable2 + common + " --out " + (dir / "a"));
  const CliResult b =
      RunArmbench("run " + kTable2 + common + " --set pair.baseline=c_linear --out " + (dir / "b"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const json ma = json::parse(ReadFile(dir / "a/metrics.json"));
  const json mb = json::parse(ReadFile(dir / "b/metrics.json"));
  ASSERT_TRUE(ma.contains("table2")) << ma.dump().substr(0, 300);
  json ta = ma["table2"], tb = mb["table2"];
  EXPECT_EQ(tb["linear"], "c_linear");  // the baseline's id; the further observers' list
  for (const char* key : {"linear", "others"}) ta.erase(key), tb.erase(key);  // names it too
  EXPECT_EQ(tb, ta);
}

// The claim: a C++ controller built on plugin.hpp runs a controller scenario, and the result
// records the library (path, sha256, version) so that scenario.json reruns without --plugin.
TEST(Plugins, CppControllerRecorded) {
  ScratchDir dir;
  const std::string scenario = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/arm3_sim1.json";
  const CliResult r =
      RunArmbench("run " + scenario + " --plugin " + Lib("example_my_pd") +
                  " --set 'controller={\"kind\":\"my_pd\"}' --set variants=null --set report=none" +
                  " --set duration=1 " + "--quiet --out " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json s = json::parse(ReadFile(dir / "out/scenario.json"));
  EXPECT_EQ(s["controller"]["kind"], "my_pd");
  EXPECT_EQ(s["controller"]["kp"], json::array({400.0, 400.0, 400.0}));
  ASSERT_EQ(s["plugins"], json::array({fs::canonical(Lib("example_my_pd")).string()}));
  ASSERT_EQ(s["provenance"]["plugins"].size(), 1u);
  EXPECT_EQ(s["provenance"]["plugins"][0]["version"], "my_pd 1.0");
  EXPECT_EQ(s["provenance"]["plugins"][0]["sha256"].get<std::string>().size(), 64u);
  const CliResult again =
      RunArmbench("run " + (dir / "out/scenario.json") + " --quiet --out " + (dir / "again"));
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.err, "");
}

// The claim: a rerun with a changed plugin file says so in one warning line, as for a model.
TEST(Plugins, ChangedLibraryWarnsOnce) {
  ScratchDir dir;
  fs::copy_file(Lib("example_c_linear"), dir / "libc_linear.so");
  const CliResult r = RunArmbench("run " + kTable2 + " --plugin " + (dir / "libc_linear.so") + " " +
                                  kAddCLinear + " --set duration=1 --quiet --out " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  WriteFile(dir / "libc_linear.so", ReadFile(dir / "libc_linear.so") + "changed");
  const CliResult again =
      RunArmbench("run " + (dir / "out/scenario.json") + " --quiet --out " + (dir / "again"));
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("warning: "));
  EXPECT_THAT(again.err, HasSubstr("plugin " + fs::canonical(dir / "libc_linear.so").string() +
                                   " changed since this result was made"));
  EXPECT_EQ(Lines(again.err), 1) << again.err;
}

// The claim: a scenario's `plugins` field loads libraries relative to the scenario file.
TEST(Plugins, PluginPathsRelative) {
  ScratchDir dir;
  fs::create_directories(dir / "sub/lib");
  fs::copy_file(Lib("example_c_linear"), dir / "sub/lib/libc_linear.so");
  json doc = json::parse(ReadFile(kTable2));
  doc["model"] = std::string(ARMBENCH_SOURCE_DIR) + "/models/er3.xml";
  doc["plugins"] = {"lib/libc_linear.so"};
  doc["observers"].push_back({{"kind", "c_linear"}});
  doc["duration"] = 1;
  WriteFile(dir / "sub/x.json", doc.dump());
  const CliResult r = RunArmbench("validate " + (dir / "sub/x.json"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const CliResult list = RunArmbench("list --plugin " + (dir / "sub/lib/libc_linear.so"));
  EXPECT_THAT(list.out, HasSubstr("  c_linear: linear third-order observer"));
  EXPECT_THAT(list.out, HasSubstr("version c_linear 1.0"));
}

struct Bad {
  std::string name, args, expected;
  int exit_code = 2;
};
void PrintTo(const Bad& c, std::ostream* os) { *os << c.name; }

class PluginBadInput : public ::testing::TestWithParam<Bad> {};

// The claim: each misbehaving library or value is refused with one line naming it, the exit
// code of its kind (2 at load, 3 during the run), and no result directory for a load error.
TEST_P(PluginBadInput, OneLine) {
  const Bad& c = GetParam();
  ScratchDir dir;
  const CliResult r = RunArmbench("run " + kTable2 + " --set duration=1 --quiet " + c.args +
                                  " --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  EXPECT_THAT(r.err, HasSubstr(c.expected));
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  if (c.exit_code == 2) {
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
}

const std::string kFixture = " --set 'observers[+]={\"kind\":\"fixture_obs\"}'";

INSTANTIATE_TEST_SUITE_P(
    Plugins, PluginBadInput,
    ::testing::Values(
        Bad{"not_a_library", "--plugin " + kTable2,
            "--plugin " + kTable2 + ": not a loadable shared library"},
        Bad{"missing_file", "--plugin /nonexistent/libx.so",
            "--plugin /nonexistent/libx.so: no such file"},
        Bad{"no_entry_point", "--plugin " + Lib("fixture_no_entry"),
            "no entry point armbench_plugin_entry()"},
        Bad{"other_abi_version", "--plugin " + Lib("fixture_other_abi"),
            "libfixture_other_abi.so: built for plugin ABI version " +
                std::to_string(ARMBENCH_PLUGIN_ABI_VERSION + 1) + ", this armbench loads version " +
                std::to_string(ARMBENCH_PLUGIN_ABI_VERSION)},
        Bad{"kind_of_a_builtin", "--plugin " + Lib("fixture_clash"),
            "observer kind 'linear' of plugin " + Lib("fixture_clash") +
                " is already defined by a built-in"},
        Bad{"two_plugins_one_kind",
            "--plugin " + Lib("fixture_nan") + " --plugin " + Lib("fixture_fails_at_run"),
            "observer kind 'fixture_obs' of plugin " + Lib("fixture_fails_at_run") +
                " is already defined by plugin " + Lib("fixture_nan")},
        Bad{"constructor_fails", "--plugin " + Lib("fixture_create_fails") + kFixture,
            "observers[3]: fixture_obs (plugin " + Lib("fixture_create_fails") +
                "): fixture refuses 6 joints"},
        Bad{"parameter_of_wrong_type",
            "--plugin " + Lib("example_c_linear") +
                " --set 'observers[+]={\"kind\":\"c_linear\",\"k1\":\"big\"}'",
            "observers[3].k1: expected"},
        Bad{"parameter_out_of_bounds",
            "--plugin " + Lib("example_c_linear") +
                " --set 'observers[+]={\"kind\":\"c_linear\",\"N\":-1}'",
            "observers[3].N: expected a number > 0, got -1"},
        Bad{"failure_status_in_the_run", "--plugin " + Lib("fixture_fails_at_run") + kFixture,
            "fixture_obs", 3},
        Bad{"non_finite_output_in_the_run", "--plugin " + Lib("fixture_nan") + kFixture,
            "non-finite tau_hat or qd_hat from the plugin", 3}),
    [](const ::testing::TestParamInfo<Bad>& i) { return i.param.name; });

}  // namespace
}  // namespace test_plugins
