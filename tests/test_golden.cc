// Regression: the runs of results/golden/MANIFEST are pinned in results/golden/. The golden files
// pin ensemble statistics (the mean of every figure over 16 seeds, tolerance 4 standard errors;
// verdicts and verdict counts exactly) and, for the noise-free controller runs, every figure with
// a relative tolerance of 1e-6 and floors at chatter level (src/studies/golden.h). They survive a
// change of floating-point order (tools/test_fp_variant.sh runs this test on an FMA build) and
// fail on a real change (the tests below inject one). The comparison is `armbench check`, the
// same command tools/regen_golden.sh writes the files with.
//
// Regenerate on purpose only (say why, with old and new numbers): tools/regen_golden.sh
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "build_info.h"
#include "cli_support.h"

namespace armbench {
namespace {

using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;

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

TEST(Golden, ManifestListsTheCommittedRuns) { ASSERT_GE(Manifest().size(), 6u); }

// One case per manifest entry (named by its golden file), so each has its own timeout.
class GoldenRunMatches : public ::testing::TestWithParam<GoldenRun> {};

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

TEST(Golden, AnObserverGainFivePercentOffIsCaught) {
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

TEST(Golden, AControllerGainChangeIsCaught) {
  ScratchDir dir;
  GoldenRun sim1;
  for (const auto& g : Manifest())
    if (g.golden == "arm3_sim1.json") sim1 = g;
  auto c = RunAndCheck(sim1, "--set variants[0].set.controller.kp=[10.5,6,6]", dir);
  EXPECT_EQ(c.exit_code, 4) << c.out.substr(0, 2000);
  EXPECT_NE(c.out.find("settling_time"), std::string::npos) << c.out.substr(0, 2000);
}

TEST(Golden, CheckRejectsBadInput) {
  ScratchDir dir;
  auto r = RunArmbench("check " + (dir / "nothing") + " --against x.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("metrics.json: cannot open"), std::string::npos) << r.err;
  auto n = RunArmbench("check " + (dir / "nothing"));
  EXPECT_EQ(n.exit_code, 2);
}

}  // namespace
}  // namespace armbench
