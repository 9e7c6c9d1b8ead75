// SPDX-License-Identifier: MIT
// Overrides compose: every override merges (objects key by key, anything
// else replaces), a variant's `set` merges into the base, and the command line wins over a
// variant's own set, saying so in one line. Children are named "<parent>.<label>", one path
// component, so rerunning a child's scenario.json gets its own default output directory.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "build_info.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "core/error.h"
#include "scenario/json_path.h"
#include "scenario/names.h"

namespace armbench::test_overrides {
namespace {

using armbench::testing::CliResult;
using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

const std::string kScenarios = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/";
const std::string kModels = std::string(ARMBENCH_SOURCE_DIR) + "/models/";

json ReadJson(const std::string& path) { return json::parse(ReadFile(path)); }

// Runs armbench with `cwd` as the working directory (default output paths are relative).
CliResult RunIn(const std::string& cwd, const std::string& args) {
  return RunArmbench(args, "cd " + cwd + " && ");
}

// Merging an override: objects merge key by key; arrays and scalars are replaced whole, and an
// object over a number replaces it.
TEST(MergeJson, ObjectsMergeOthersReplace) {
  json doc = {{"controller", {{"kind", "sofpd_s"}, {"kp", {10, 6, 6}}}}, {"duration", 1}};
  MergeJson(doc, {{"controller", {{"kind", "lopd_s"}}}});
  EXPECT_EQ(doc["controller"]["kp"], json({10, 6, 6}));  // kept
  EXPECT_EQ(doc["controller"]["kind"], "lopd_s");
  MergeJson(doc, {{"controller", {{"kp", {12}}}}});
  EXPECT_EQ(doc["controller"]["kp"], json({12}));  // arrays replace, never merge
  MergeJson(doc, {{"duration", {{"x", 1}}}});
  EXPECT_EQ(doc["duration"], json({{"x", 1}}));  // an object over a number replaces it
}

// NameProblem accepts plain names up to 100 characters (or a given limit) and names the
// problem of an empty name, a leading '.' or '-', '/', '\', '%', a space or control byte, or a
// name too long.
TEST(Names, OneAlphabetForEveryName) {
  EXPECT_EQ(NameProblem("arm3_sim1.lopd_s"), "");
  EXPECT_EQ(NameProblem("noise_std=1e-05_mismatch=0.2"), "");
  EXPECT_EQ(NameProblem("a+b"), "");
  EXPECT_EQ(NameProblem(""), "is empty");
  EXPECT_EQ(NameProblem("."), "starts with '.'");
  EXPECT_EQ(NameProblem(".."), "starts with '.'");
  EXPECT_EQ(NameProblem("-x"), "starts with '-'");
  EXPECT_EQ(NameProblem("a/b"), "contains '/'");
  EXPECT_EQ(NameProblem("a\\b"), "contains '\\'");
  EXPECT_EQ(NameProblem("a b"), "contains byte 0x20");
  EXPECT_EQ(NameProblem("a\tb"), "contains byte 0x09");
  EXPECT_EQ(NameProblem("50%"), "contains '%'");
  EXPECT_EQ(NameProblem(std::string(100, 'a')), "");
  EXPECT_EQ(NameProblem(std::string(101, 'a')), "has 101 characters (at most 100)");
  EXPECT_EQ(NameProblem(std::string(200, 'a'), kMaxScenarioNameLength), "");
  EXPECT_THROW(CheckName("../x", "f.json", "name"), InputError);
}

// SafeName maps values to fixed names (brackets and '/' to '_', a leading '.' or '-' prefixed)
// that NameProblem accepts, even for "../x", control bytes and UTF-8.
TEST(Names, ValuesMapIntoAlphabet) {
  EXPECT_EQ(SafeName("1e-05"), "1e-05");
  EXPECT_EQ(SafeName("[1.05,0.95]"), "_1.05_0.95_");
  EXPECT_EQ(SafeName("-1"), "_-1");
  EXPECT_EQ(SafeName(".."), "_..");
  EXPECT_EQ(SafeName("../../escaped"), "_.._.._escaped");
  EXPECT_EQ(SafeName(""), "_");
  for (const char* t : {"a b", "../x", "-3", "\x01", "caf\xc3\xa9"})
    EXPECT_EQ(NameProblem(SafeName(t)), "") << t;
}

// IsValidUtf8 accepts 2-, 3- and 4-byte sequences and rejects a stray byte, a truncated
// sequence, an overlong '/' and a surrogate.
TEST(Names, Utf8) {
  EXPECT_TRUE(IsValidUtf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"));
  EXPECT_FALSE(IsValidUtf8("\xff"));
  EXPECT_FALSE(IsValidUtf8("\xc3"));          // truncated
  EXPECT_FALSE(IsValidUtf8("\xc0\xaf"));      // overlong '/'
  EXPECT_FALSE(IsValidUtf8("\xed\xa0\x80"));  // surrogate
}

// The CLI page's own example (docs/cli.md) must change kp in every run.
TEST(Overrides, CliExampleChangesKp) {
  ScratchDir dir;
  CliResult kp12 = RunArmbench("run " + kScenarios + "arm3_sim1.json --set duration=3 --set " +
                               "controller.kp=[12,6,6] --quiet --out " + (dir / "kp12"));
  ASSERT_EQ(kp12.exit_code, 0) << kp12.err;
  EXPECT_EQ(kp12.err, "");  // no variant of arm3_sim1 sets kp itself: nothing is shadowed
  CliResult kp10 = RunArmbench("run " + kScenarios + "arm3_sim1.json --set duration=3 --quiet " +
                               "--out " + (dir / "kp10"));
  ASSERT_EQ(kp10.exit_code, 0) << kp10.err;
  for (const char* v : {"sofpd_s", "lopd_s"}) {
    const json a = ReadJson(dir / ("kp12/" + std::string(v) + "/scenario.json"));
    const json b = ReadJson(dir / ("kp10/" + std::string(v) + "/scenario.json"));
    EXPECT_EQ(a["controller"]["kind"], v);
    EXPECT_EQ(a["controller"]["kp"], json({12.0, 6.0, 6.0})) << v;
    EXPECT_EQ(b["controller"]["kp"], json({10.0, 6.0, 6.0})) << v;
    EXPECT_EQ(a["name"], "arm3_sim1." + std::string(v));
    const json ma = ReadJson(dir / ("kp12/" + std::string(v) + "/metrics.json"));
    const json mb = ReadJson(dir / ("kp10/" + std::string(v) + "/metrics.json"));
    EXPECT_NE(ma["setpoint"]["iae"], mb["setpoint"]["iae"]) << v;
  }
}

std::string TwoVariantScenario() {
  return "{\"name\": \"two\", \"model\": \"" + kModels +
         "arm3.xml\", \"duration\": 0.05, \"reference\": {\"kind\": \"setpoint\", \"q\": [1, 1, "
         "1]}, \"controller\": {\"kind\": \"sofpd_s\", \"kp\": [10, 6, 6], \"kd\": [13, 6, 6]}, "
         "\"variants\": ["
         "{\"name\": \"own_kp\", \"set\": {\"controller\": {\"kp\": [20, 7, 7]}}},"
         "{\"name\": \"lopd_s\", \"set\": {\"controller\": {\"kind\": \"lopd_s\"}}}]}";
}

// A variant's `set` merges into the base scenario: it replaces what it names and keeps the
// base's other fields.
TEST(Overrides, VariantSetMergesIntoTheBase) {
  ScratchDir dir;
  WriteFile(dir / "two.json", TwoVariantScenario());
  CliResult r = RunArmbench("run " + (dir / "two.json") + " --quiet --out " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json own = ReadJson(dir / "out/own_kp/scenario.json");
  const json lopd = ReadJson(dir / "out/lopd_s/scenario.json");
  EXPECT_EQ(own["controller"]["kp"], json({20.0, 7.0, 7.0}));
  EXPECT_EQ(own["controller"]["kd"], json({13.0, 6.0, 6.0}));  // kept from the base
  EXPECT_EQ(lopd["controller"]["kind"], "lopd_s");
  EXPECT_EQ(lopd["controller"]["kd"], json({13.0, 6.0, 6.0}));
}

// --set wins over a variant's own set with one note line; the parent's scenario.json records
// the effective sets, so rerunning it gives identical time series and no note.
TEST(Overrides, CommandLineWinsOverVariant) {
  ScratchDir dir;
  WriteFile(dir / "two.json", TwoVariantScenario());
  CliResult r = RunArmbench("run " + (dir / "two.json") + " --quiet --set controller.kp[0]=12 " +
                            "--set duration=0.06 --out " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err,
            "armbench: note: --set controller.kp[0]=12 also replaces what variant own_kp sets "
            "there (the command line wins over a variant's set; each run's scenario.json records "
            "what ran)\n");
  // own_kp keeps its own kp[1], kp[2] and gets the command line's kp[0].
  EXPECT_EQ(ReadJson(dir / "out/own_kp/scenario.json")["controller"]["kp"], json({12.0, 7.0, 7.0}));
  EXPECT_EQ(ReadJson(dir / "out/lopd_s/scenario.json")["controller"]["kp"], json({12.0, 6.0, 6.0}));
  // The parent's scenario.json records the effective sets, so it reruns exactly.
  CliResult again =
      RunArmbench("run " + (dir / "out/scenario.json") + " --quiet --out " + (dir / "again"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.err, "");
  for (const char* v : {"own_kp", "lopd_s"})
    EXPECT_EQ(ReadFile(dir / ("out/" + std::string(v) + "/timeseries.csv")),
              ReadFile(dir / ("again/" + std::string(v) + "/timeseries.csv")))
        << v;
}

// --set variants[1].set... changes only that variant's run, silently.
TEST(Overrides, TargetOneVariant) {
  ScratchDir dir;
  WriteFile(dir / "two.json", TwoVariantScenario());
  CliResult r =
      RunArmbench("run " + (dir / "two.json") +
                  " --quiet --set 'variants[1].set.controller.kp=[9,6,6]' --out " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(ReadJson(dir / "out/own_kp/scenario.json")["controller"]["kp"], json({20.0, 7.0, 7.0}));
  EXPECT_EQ(ReadJson(dir / "out/lopd_s/scenario.json")["controller"]["kp"], json({9.0, 6.0, 6.0}));
}

// Rerunning a variant's scenario.json writes to results/runs/<parent.child>/, leaves the
// parent's result untouched, and gives the same time series.
TEST(ChildNames, ChildRerunOwnDirectory) {
  ScratchDir dir;
  WriteFile(dir / "two.json", TwoVariantScenario());
  ASSERT_EQ(RunIn(dir.path().string(), "run two.json --quiet").exit_code, 0);
  const std::string child = dir / "results/runs/two/lopd_s/scenario.json";
  EXPECT_EQ(ReadJson(child)["name"], "two.lopd_s");
  const std::string before = ReadFile(dir / "results/runs/two/lopd_s/metrics.json");
  CliResult r = RunIn(dir.path().string(), "run results/runs/two/lopd_s/scenario.json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "results/runs/two.lopd_s/timeseries.csv"));
  EXPECT_EQ(ReadFile(dir / "results/runs/two/lopd_s/metrics.json"), before);
  EXPECT_EQ(ReadFile(dir / "results/runs/two.lopd_s/timeseries.csv"),
            ReadFile(dir / "results/runs/two/lopd_s/timeseries.csv"));
}

// A name that climbs out ("../../src") is refused with exit 2 and nothing is written or
// changed outside.
TEST(ChildNames, ANameThatClimbsOutTouchesNothing) {
  ScratchDir dir;
  fs::create_directories(dir / "work/src");
  WriteFile(dir / "work/src/keep.txt", "mine");
  CliResult r = RunIn(dir / "work",
                      "run " + kScenarios + "arm3_sim2.json --set duration=1 --set name=../../src");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("name: expected a name"));
  EXPECT_EQ(ReadFile(dir / "work/src/keep.txt"), "mine");
  EXPECT_FALSE(fs::exists(dir / "work/results"));
}

// A sweep value's label is mapped to a plain name (-0.5 -> "_-0.5"), which an error names.
TEST(ChildNames, SweepLabelsMapped) {
  ScratchDir dir;
  WriteFile(
      dir / "s.json",
      "{\"name\": \"s\", \"model\": \"" + kModels +
          "arm3.xml\", \"duration\": 0.02, \"reference\": {\"kind\": \"setpoint\", \"q\": "
          "[1, 1, 1]}, \"controller\": {\"kind\": \"sofpd_s\"}, \"sweep\": {\"axes\": ["
          "{\"name\": \"kp\", \"paths\": [\"controller.kp\"], \"values\": [[10, 6, 6], -0.5]}]}}");
  CliResult r = RunArmbench("validate " + (dir / "s.json"));
  // -0.5 is not a valid gain: the error names the mapped label, which is a plain name.
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("kp=_-0.5"));
}

}  // namespace
}  // namespace armbench::test_overrides
