// SPDX-License-Identifier: MIT
// Regression: the runs of results/golden/MANIFEST are pinned in results/golden/. The golden files
// pin ensemble statistics (the mean of every figure over 16 seeds, tolerance 4 standard errors;
// verdicts and verdict counts exactly) and, for the noise-free controller runs, every figure with
// a relative tolerance of 1e-6 and floors at chatter level (src/studies/golden.h). They survive a
// change of floating-point order (tools/test_fp_variant.sh runs this test on an FMA build) and
// fail on a real change (the tests below inject one). The comparison is `armbench check`, the
// same command tools/regen_golden.sh writes the files with.
//
// Regenerate on purpose only (say why, with old and new numbers): tools/regen_golden.sh
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "build_info.h"
#include "cli_support.h"

namespace armbench::test_golden {
namespace {

using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;

struct GoldenRun {
  std::string golden, scenario, args;
};

std::vector<GoldenRun> Manifest() {
  std::ifstream in(std::string(ARMBENCH_SOURCE_DIR) + "/results/golden/MANIFEST");
  std::vector<GoldenRun> runs;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    GoldenRun r;
    ss >> r.golden >> r.scenario;
    std::getline(ss, r.args);
    runs.push_back(r);
  }
  return runs;
}

// Runs one manifest entry (with extra arguments) and checks it against its golden file.
armbench::testing::CliResult RunAndCheck(const GoldenRun& g, const std::string& extra,
                                         const ScratchDir& dir) {
  const std::string src = ARMBENCH_SOURCE_DIR;
  const std::string out = dir / "result";
  auto r = RunArmbench("run " + src + "/" + g.scenario + " " + g.args + " " + extra + " --out " +
                       out + " --quiet --jobs 2");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return RunArmbench("check " + out + " --against " + src + "/results/golden/" + g.golden);
}

// The golden manifest lists at least the six committed runs.
TEST(Golden, ManifestListsTheCommittedRuns) { ASSERT_GE(Manifest().size(), 6u); }

// One case per manifest entry (named by its golden file), so each has its own timeout.
class GoldenRunMatches : public ::testing::TestWithParam<GoldenRun> {};

// Each manifest entry, rerun, passes `armbench check` against its golden file (exit 0).
TEST_P(GoldenRunMatches, ItsGoldenFile) {
  const GoldenRun& g = GetParam();
  ScratchDir dir;
  auto c = RunAndCheck(g, "", dir);
  EXPECT_EQ(c.exit_code, 0) << g.golden << ":\n" << c.out.substr(0, 4000) << c.err;
}

std::string GoldenLabel(const ::testing::TestParamInfo<GoldenRun>& info) {
  std::string label;
  for (char c : info.param.golden.substr(0, info.param.golden.rfind('.')))
    label += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return label;
}

INSTANTIATE_TEST_SUITE_P(Manifest, GoldenRunMatches, ::testing::ValuesIn(Manifest()), GoldenLabel);

// The STSMO's k3 5 % off fails the check (exit 4) naming the STSMO's changed figures with old,
// new and tolerance, and no figure of the unchanged linear observer.
TEST(Golden, ObserverGainOffIsCaught) {
  // The STSMO's k3 5 % off (1800 -> 1890) is a real change: it must fail with exit 4, naming
  // the figures with their old and new values and tolerance.
  ScratchDir dir;
  auto c = RunAndCheck(Manifest().front(), "--set observers[1].k3=1890", dir);
  EXPECT_EQ(c.exit_code, 4) << c.out.substr(0, 2000);
  EXPECT_NE(c.out.find("figures.observers.stsmo.tau_error_rms[1]: old "), std::string::npos)
      << c.out.substr(0, 2000);
  EXPECT_NE(c.out.find(", new "), std::string::npos);
  EXPECT_NE(c.out.find(", tolerance "), std::string::npos);
  EXPECT_EQ(c.out.find("figures.observers.linear.tau_error_rms"), std::string::npos)
      << "the linear observer did not change and must stay within tolerance";
}

// A controller gain 5 % off (kp[0] 10 -> 10.5) fails the check (exit 4), each failing figure
// with its old and new value and relative change.
TEST(Golden, AControllerGainChangeIsCaught) {
  ScratchDir dir;
  GoldenRun sim1;
  for (const auto& g : Manifest())
    if (g.golden == "arm3_sim1.json") sim1 = g;
  auto c = RunAndCheck(sim1, "--set variants[0].set.controller.kp=[10.5,6,6]", dir);
  EXPECT_EQ(c.exit_code, 4) << c.out.substr(0, 2000);
  EXPECT_NE(c.out.find("settling_time"), std::string::npos) << c.out.substr(0, 2000);
  // Each failing figure with its relative change: IAE of joint 1 moves by a few percent.
  EXPECT_THAT(c.out, ::testing::ContainsRegex("report\\.runs\\.sofpd_s\\.iae\\[0\\]: old [0-9.]+, "
                                              "new [0-9.]+ \\([-+][0-9.]+ %\\), tolerance"))
      << c.out.substr(0, 2000);
}

GoldenRun Entry(const std::string& golden) {
  for (const auto& g : Manifest())
    if (g.golden == golden) return g;
  ADD_FAILURE() << golden << " not in the manifest";
  return {};
}

// A result the golden file was not written for is refused in one line (exit 2), not compared
// figure by figure: another scenario of the same study, another study, another seed count.
TEST(Golden, RefusesOtherScenario) {
  ScratchDir dir;
  auto c = RunAndCheck(Entry("arm3_sim1.json"), "", dir);
  ASSERT_EQ(c.exit_code, 0) << c.out.substr(0, 2000);
  const std::string src = ARMBENCH_SOURCE_DIR;
  for (const char* other : {"arm3_sim2.json", "er3_table2.json"}) {
    auto r =
        RunArmbench("check " + (dir / "result") + " --against " + src + "/results/golden/" + other);
    EXPECT_EQ(r.exit_code, 2) << other << ": " << r.out.substr(0, 2000) << r.err;
    EXPECT_EQ(r.out, "") << other;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("the result is 'arm3_sim1' (study controller_study, 1 seed)"),
              std::string::npos)
        << r.err;
  }
}

// A short ER3 run (1 s) with `args` into dir/result, checked against `golden`.
armbench::testing::CliResult ShortEr3Against(const ScratchDir& dir, const std::string& args,
                                             const std::string& golden) {
  const std::string src = ARMBENCH_SOURCE_DIR;
  auto run = RunArmbench("run " + src + "/scenarios/er3_table2.json --set duration=1 " + args +
                         " --out " + (dir / "result") + " --quiet --jobs 2");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return RunArmbench("check " + (dir / "result") + " --against " + golden);
}

// A 2-seed result checked against the 16-seed golden is refused (exit 2), naming both
// identities and that the seeds differ.
TEST(Golden, CheckRefusesAnotherSeedCount) {
  ScratchDir dir;
  auto r = ShortEr3Against(dir, "--seeds 2",
                           std::string(ARMBENCH_SOURCE_DIR) + "/results/golden/er3_table2.json");
  EXPECT_EQ(r.exit_code, 2) << r.out.substr(0, 2000) << r.err;
  EXPECT_NE(r.err.find("pins 'er3_table2' (study observer_table2, 16 seeds), the result is "
                       "'er3_table2' (study observer_table2, 2 seeds) (seeds differs)"),
            std::string::npos)
      << r.err;
}

// A golden file written before it recorded what it pins is judged by its figures: one of
// another study pins figures the result does not have.
TEST(Golden, RefusesOldGoldenOtherStudy) {
  ScratchDir dir;
  const std::string src = ARMBENCH_SOURCE_DIR;
  for (const char* old : {"arm3_sim1.json", "er3_table2.json"}) {
    std::ifstream in(src + "/results/golden/" + old);
    nlohmann::json golden = nlohmann::json::parse(in);
    golden.erase("identity");
    WriteFile(dir / "old.json", golden.dump());
    auto r = ShortEr3Against(dir, "", dir / "old.json");
    EXPECT_EQ(r.exit_code, 2) << old << ": " << r.out.substr(0, 2000) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    // The controller golden pins figures an observer result lacks; the ensemble golden pins 16
    // replicates of a single run.
    EXPECT_NE(r.err.find(old == std::string("arm3_sim1.json")
                             ? "a golden file of another study or scenario"
                             : "pins 16 replicates, the result has 1"),
              std::string::npos)
        << r.err;
  }
}

// `check --write` records the identity it pins: scenario, study, seeds and replicates.
TEST(Golden, WrittenGoldenRecordsWhatItPins) {
  ScratchDir dir;
  auto c = RunAndCheck(Entry("arm3_sim1.json"), "", dir);
  ASSERT_EQ(c.exit_code, 0);
  auto w = RunArmbench("check " + (dir / "result") + " --write " + (dir / "g.json"));
  ASSERT_EQ(w.exit_code, 0) << w.err;
  std::ifstream in(dir / "g.json");
  const nlohmann::json g = nlohmann::json::parse(in);
  EXPECT_EQ(g["identity"], nlohmann::json({{"scenario", "arm3_sim1"},
                                           {"study", "controller_study"},
                                           {"seeds", 1},
                                           {"replicates", 1}}));
}

// A golden file whose figure is not {"value": number, ...} is refused (exit 2) naming the field.
TEST(Golden, CheckRefusesAMalformedGoldenFile) {
  ScratchDir dir;
  auto c = RunAndCheck(Entry("arm3_sim1.json"), "", dir);
  ASSERT_EQ(c.exit_code, 0);
  WriteFile(dir / "bad.json", R"({"format": 2, "figures": {"a": 1}, "exact": {}})");
  auto r = RunArmbench("check " + (dir / "result") + " --against " + (dir / "bad.json"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("figures.a: expected {\"value\": number"), std::string::npos) << r.err;
}

// Checking a directory without metrics.json is bad input (exit 2), with or without --against.
TEST(Golden, CheckRejectsBadInput) {
  ScratchDir dir;
  auto r = RunArmbench("check " + (dir / "nothing") + " --against x.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("metrics.json: cannot open"), std::string::npos) << r.err;
  auto n = RunArmbench("check " + (dir / "nothing"));
  EXPECT_EQ(n.exit_code, 2);
}

}  // namespace
}  // namespace armbench::test_golden
