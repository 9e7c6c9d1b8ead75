// SPDX-License-Identifier: MIT
// The disturbances through the command line: bad input (one line naming file and field, exit 2,
// nothing written, as tests/cli/test_cli_bad_input.cc), and the collision results do not depend on
// --jobs nor on whether a clip is recorded.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "build_info.h"
#include "cli_support.h"
#include "scenario/json_path.h"

namespace armbench::test_cli_disturbances {
namespace {

using armbench::testing::CliResult;
using armbench::testing::ReadResultFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using nlohmann::json;
using ::testing::HasSubstr;

const std::string kScenarios = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios";

// er3_collision (its differences merged into its base, so it can be written anywhere) with
// `disturbances` replaced, model path made absolute.
std::string Collision(const json& disturbances, double duration = 2.0) {
  json derived = json::parse(armbench::testing::ReadFile(kScenarios + "/er3_collision.json"));
  json doc = json::parse(
      armbench::testing::ReadFile(kScenarios + "/" + derived["base"].get<std::string>()));
  derived.erase("base");
  MergeJson(doc, derived);
  doc["model"] = std::string(ARMBENCH_SOURCE_DIR) + "/models/er3.xml";
  doc["duration"] = duration;
  if (!disturbances.is_null()) doc["disturbances"] = disturbances;
  return doc.dump();
}

struct Case {
  const char* name;
  std::string scenario;
  std::string expected;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class BadDisturbance : public ::testing::TestWithParam<Case> {};

// Each bad disturbance below is exit 2 with one line "armbench: <file>: <field path>: <what was
// expected>", and no output directory is left behind.
TEST_P(BadDisturbance, OneLineExitTwoNothingWritten) {
  const Case& c = GetParam();
  ScratchDir dir;
  WriteFile(dir / "x.json", c.scenario);
  const std::string out = dir / "out";
  CliResult r = RunArmbench("run " + (dir / "x.json") + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(c.expected));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_THAT(r.err, ::testing::StartsWith("armbench: ")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "a failed run must not leave results";
}

json Joint(const std::string& joint, double start, double duration, const char* shape = "pulse") {
  return json{{"kind", "joint_torque"}, {"shape", shape},       {"joint", joint},
              {"start", start},         {"duration", duration}, {"amplitude", 5}};
}

INSTANTIATE_TEST_SUITE_P(
    Cli, BadDisturbance,
    ::testing::Values(
        Case{"unknown_joint", Collision(json::array({Joint("j7", 1, 0.1)})),
             "x.json: disturbances[0].joint: unknown joint 'j7' in the plant model; expected one "
             "of: j1, j2"},
        Case{"unknown_body",
             Collision({{{"kind", "wrench"}, {"body", "link9"}, {"force", {1, 0, 0}}}}),
             "x.json: disturbances[0].body: unknown body 'link9'"},
        Case{"unknown_site",
             Collision({{{"kind", "wrench"}, {"site", "tool"}, {"force", {1, 0, 0}}}}),
             "x.json: disturbances[0].site: unknown site 'tool'"},
        Case{"negative_duration", Collision(json::array({Joint("j1", 1, -0.1)})),
             "x.json: disturbances[0].duration: expected a number >= 0, got -0.1"},
        Case{"zero_width_pulse", Collision(json::array({Joint("j1", 1, 0)})),
             "x.json: disturbances[0].duration: expected a number > 0 for shape pulse"},
        Case{"event_after_end", Collision(json::array({Joint("j2", 2.5, 0.1)})),
             "x.json: disturbances[0].start: expected an onset before the end of the run (< 2 s), "
             "got 2.5"},
        Case{"impacts_after_end",
             Collision({{{"kind", "impacts"},
                         {"count", 2},
                         {"duration", 0.05},
                         {"amplitude", 5},
                         {"to", 3}}}),
             "x.json: disturbances[0].to: expected the end of the impacts' window within the run"},
        Case{"obstacle_overlaps_arm",
             Collision({{{"kind", "obstacle"},
                         {"geom", "sphere"},
                         {"pos", {0, 0, 0.25}},
                         {"size", {0.05}}}}),
             "x.json: disturbances[0].pos: obstacle 'obstacle' overlaps the arm at t = 0"},
        Case{"field_of_another_kind",
             Collision({{{"kind", "joint_torque"}, {"joint", "j1"}, {"site", "flange"}}}),
             "x.json: disturbances[0].site: not a field of kind joint_torque"},
        Case{"unknown_kind", Collision({{{"kind", "earthquake"}}}),
             "x.json: disturbances[0].kind: expected one of: joint_torque, wrench, impacts, "
             "obstacle"},
        Case{"bad_obstacle_size",
             Collision(
                 {{{"kind", "obstacle"}, {"geom", "box"}, {"pos", {1, 1, 1}}, {"size", {0.1}}}}),
             "x.json: disturbances[0].size: expected an array of 3 numbers > 0"}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

// A collision report on a scenario without disturbances is exit 2 with the line
// "x.json: report: collision needs disturbances".
TEST(CliDisturbances, CollisionReportNeedsDisturbances) {
  ScratchDir dir;
  json doc = json::parse(Collision(nullptr));
  doc.erase("disturbances");
  doc.erase("detection");
  WriteFile(dir / "x.json", doc.dump());
  CliResult r = RunArmbench("run " + (dir / "x.json") + " --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("x.json: report: collision needs disturbances"));
}

// The obstacle is hit at about 6.7 s; 7.5 s runs include it. Two seeds: replicates of their own
// impacts. --jobs 1 and 2, with and without a clip: the same metrics, byte for byte.
TEST(CliDisturbances, SameAcrossJobsAndWithClip) {
  ScratchDir dir;
  WriteFile(dir / "c.json", Collision(nullptr, 7.5));
  const std::string base = "run " + (dir / "c.json") + " --quiet --out ";
  ASSERT_EQ(RunArmbench(base + (dir / "j1") + " --seeds 2 --jobs 1").exit_code, 0);
  ASSERT_EQ(RunArmbench(base + (dir / "j2") + " --seeds 2 --jobs 2").exit_code, 0);
  EXPECT_EQ(ReadResultFile(dir / "j1/metrics.json"), ReadResultFile(dir / "j2/metrics.json"));
  EXPECT_EQ(ReadResultFile(dir / "j1/ensemble.csv"), ReadResultFile(dir / "j2/ensemble.csv"));
  ASSERT_EQ(RunArmbench(base + (dir / "plain")).exit_code, 0);
  CliResult clip =
      RunArmbench(base + (dir / "clip") + " --set video.fps=4 --video " + (dir / "c.mp4"));
  ASSERT_EQ(clip.exit_code, 0) << clip.err;
  EXPECT_EQ(ReadResultFile(dir / "plain/metrics.json"), ReadResultFile(dir / "clip/metrics.json"));
  EXPECT_EQ(ReadResultFile(dir / "plain/timeseries.csv"),
            ReadResultFile(dir / "clip/timeseries.csv"));
  const json m = json::parse(ReadResultFile(dir / "plain/metrics.json"));
  EXPECT_GE(m["collision"]["events"].get<int>(), 1);
  bool contact = false;
  for (const auto& w : m["collision"]["windows"])
    contact |= w["source"].get<std::string>().rfind("contact", 0) == 0;
  EXPECT_TRUE(contact) << "the trajectory must run into the obstacle";
}

}  // namespace
}  // namespace armbench::test_cli_disturbances
