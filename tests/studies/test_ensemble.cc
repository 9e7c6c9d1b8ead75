// SPDX-License-Identifier: MIT
// Seed and setpoint ensembles end to end: replicates rerun alone give the same figures, results
// do not depend on --jobs, nothing but metrics is kept (no time series), Table 2 carries
// intervals and three-valued verdicts, a user's extra observer gets its rows, setpoint draws
// give fractions with Wilson intervals, and bad ensemble input is one line with exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "build_info.h"
#include "cli_support.h"

namespace armbench::test_ensemble {
namespace {

using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using nlohmann::json;

const std::string kSrc = ARMBENCH_SOURCE_DIR;
const std::string kEr3 = kSrc + "/scenarios/er3_table2.json";
const std::string kShort = " --set duration=1.5 --quiet";

// value of `figure` for replicate `rep` (1-based) of run `run` in ensemble.csv.
double CsvFigure(const std::string& csv, const std::string& run, int rep, const std::string& fig) {
  std::istringstream in(csv);
  std::string line;
  const std::string prefix = run + "," + std::to_string(rep) + ",";
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    const size_t f = line.find("," + fig + ",");
    if (f != std::string::npos) return std::stod(line.substr(f + fig.size() + 2));
  }
  ADD_FAILURE() << "no row " << prefix << "..." << fig;
  return 0;
}

// Replicate 2 of a 3-seed ensemble (seed 6 from seed=5) rerun alone gives exactly the
// ensemble.csv figures (every observer's per-joint RMS) for that replicate.
TEST(Ensemble, ReplicateRerunsAlone) {
  ScratchDir dir;
  auto e = RunArmbench("run " + kEr3 + kShort + " --seeds 3 --set seed=5 --out " + (dir / "e"));
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "e/timeseries.csv"));
  const std::string csv = ReadFile(dir / "e/ensemble.csv");
  ASSERT_EQ(csv.rfind("run,replicate,seed,draw,figure,value\n", 0), 0u);
  // Replicate 2 uses seed first_seed + 1 = 6 (first_seed defaults to the scenario's seed).
  auto one = RunArmbench("run " + kEr3 + kShort + " --set seed=6 --out " + (dir / "one"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const json m = json::parse(ReadFile(dir / "one/metrics.json"));
  for (const char* id : {"linear", "stsmo", "momentum"})
    for (int j = 0; j < 6; ++j) {
      const std::string fig =
          std::string("observers.") + id + ".tau_error_rms[" + std::to_string(j) + "]";
      EXPECT_EQ(CsvFigure(csv, "", 2, fig), m["observers"][id]["tau_error_rms"][j].get<double>())
          << fig;
    }
  EXPECT_NE(csv.find(",2,6,,"), std::string::npos);  // replicate 2 is seed 6
}

// ensemble.csv, stdout and metrics.json (but for the recorded command line) are identical with
// --jobs 1 and --jobs 2.
TEST(Ensemble, ResultsDoNotDependOnJobs) {
  ScratchDir dir;
  auto a = RunArmbench("run " + kEr3 + kShort + " --seeds 3 --jobs 1 --out " + (dir / "a"));
  auto b = RunArmbench("run " + kEr3 + kShort + " --seeds 3 --jobs 2 --out " + (dir / "b"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(ReadFile(dir / "a/ensemble.csv"), ReadFile(dir / "b/ensemble.csv"));
  // Identical but for the recorded command line (which names --jobs and --out).
  auto figures = [](const std::string& path) {
    nlohmann::json m = nlohmann::json::parse(ReadFile(path));
    m.erase("invocation");
    return m;
  };
  EXPECT_EQ(figures(dir / "a/metrics.json"), figures(dir / "b/metrics.json"));
  EXPECT_EQ(a.out, b.out);
}

// Over 4 seeds Table 2 prints intervals and the rule, every claim gets a three-valued verdict
// with counts, and each cell's 95 % interval brackets its mean.
TEST(Ensemble, Table2IntervalsAndVerdicts) {
  ScratchDir dir;
  auto r = RunArmbench("run " + kEr3 + kShort + " --seeds 4 --out " + (dir / "e"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Table 2 over 4 replicates"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("±"), std::string::npos);
  EXPECT_NE(r.out.find("rule: reproduced = the 95% Student-t interval"), std::string::npos);
  EXPECT_NE(r.out.find("claims: "), std::string::npos);
  const json m = json::parse(ReadFile(dir / "e/metrics.json"));
  const json& t = m["table2_ensemble"];
  ASSERT_TRUE(t.is_object()) << m.dump().substr(0, 500);
  for (const auto& c : t["claims"]) {
    const std::string v = c["verdict"];
    EXPECT_TRUE(v == "reproduced" || v == "undecided" || v == "contradicted") << v;
    const json& k = c["counts"];
    EXPECT_GT(k["reproduced"].get<int>() + k["undecided"].get<int>() + k["contradicted"].get<int>(),
              0);
  }
  const json& cell = t["rms_error"]["stsmo"][1];
  EXPECT_EQ(cell["n"], 4);
  EXPECT_LT(cell["ci95"][0].get<double>(), cell["mean"].get<double>());
  EXPECT_GT(cell["ci95"][1].get<double>(), cell["mean"].get<double>());
  const json& f = m["figures"]["observers.linear.tau_error_max[0]"];
  EXPECT_EQ(f["n"], 4);
  EXPECT_GT(f["se"].get<double>(), 0);
}

// One seed says it is a point estimate with no interval.
TEST(Ensemble, SingleRunSaysItHasNoInterval) {
  ScratchDir dir;
  auto r = RunArmbench("run " + kEr3 + kShort + " --out " + (dir / "s"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Point estimate from one seed: no interval"), std::string::npos) << r.out;
}

// A user's extra observer gets its Table 2 rows, its difference and claim lines in an ensemble
// and a single run, and pair.proposed chooses it by id as the proposed observer.
TEST(Ensemble, ExtraObserverGetsRows) {
  ScratchDir dir;
  const std::string obs =
      "'observers=[{\"kind\":\"linear\",\"id\":\"linear\"},{\"kind\":\"stsmo\",\"id\":\"stsmo\"},"
      "{\"kind\":\"stsmo\",\"id\":\"mine\",\"k3\":1500}]'";
  auto e =
      RunArmbench("run " + kEr3 + kShort + " --seeds 3 --set " + obs + " --out " + (dir / "e"));
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.out.find("diff mine"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("mine.max ["), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("mine rms error below linear"), std::string::npos) << e.out;
  auto s = RunArmbench("run " + kEr3 + kShort + " --set " + obs + " --out " + (dir / "s"));
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("max error  mine"), std::string::npos) << s.out;
  // The pair is chosen by id: with pair.proposed = mine, Table 2 compares mine with linear.
  auto p = RunArmbench("run " + kEr3 + kShort + " --seeds 2 --set " + obs +
                       " --set pair.proposed=mine --out " + (dir / "p"));
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.out.find("proposed 'mine'"), std::string::npos) << p.out;
}

// Setpoint draws give each claim the fraction of draws where it holds inside its Wilson
// interval, and draw 3 rerun alone gives the same IAE as inside the ensemble.
TEST(Ensemble, DrawsGiveWilsonFractions) {
  ScratchDir dir;
  auto r = RunArmbench("run " + kSrc +
                       "/scenarios/arm3_random_setpoints.json --set duration=3 "
                       "--set ensemble.setpoints.draws=4 --quiet --jobs 2 --out " +
                       (dir / "d"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("holds on"), std::string::npos) << r.out;
  const json m = json::parse(ReadFile(dir / "d/metrics.json"));
  ASSERT_EQ(m["ensemble"]["draws"].size(), 4u);
  for (const auto& c : m["report"]["claims"]) {
    EXPECT_EQ(c["draws"], 4);
    EXPECT_LE(c["wilson95"][0].get<double>(), c["fraction"].get<double>());
    EXPECT_GE(c["wilson95"][1].get<double>(), c["fraction"].get<double>());
  }
  // Draw 3 reruns alone: the same settling times as inside the ensemble.
  const json& d3 = m["ensemble"]["draws"][2];
  auto one = RunArmbench("run " + kSrc +
                         "/scenarios/arm3_random_setpoints.json --set duration=3 "
                         "--set ensemble=null --set initial.q=" +
                         d3["q0"].dump() + " --set reference.q=" + d3["q_d"].dump() +
                         " --quiet --out " + (dir / "one"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const json s = json::parse(ReadFile(dir / "one/metrics.json"));
  const std::string csv = ReadFile(dir / "d/ensemble.csv");
  EXPECT_EQ(CsvFigure(csv, "sofpd_s", 3, "setpoint.iae[1]"),
            s["runs"]["sofpd_s"]["setpoint"]["iae"][1].get<double>());
}

// Bad seeds, first_seed, baseline, a setpoint range with low > high, or draws on a trajectory
// scenario: one line, exit 2, no output directory.
TEST(Ensemble, BadInputIsOneLineAndExit2) {
  ScratchDir dir;
  for (const std::string args :
       {" --seeds 0", " --seeds -3", " --seeds 1.5", " --set ensemble.seeds=0",
        " --set ensemble.first_seed=-1", " --set pair.baseline=nosuch"}) {
    auto r = RunArmbench("run " + kEr3 + kShort + args + " --out " + (dir / "x"));
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x")) << args;
  }
  auto range = RunArmbench("run " + kSrc +
                           "/scenarios/arm3_random_setpoints.json "
                           "--set ensemble.setpoints.q0_low=1 --set ensemble.setpoints.q0_high=0 "
                           "--out " +
                           (dir / "y"));
  EXPECT_EQ(range.exit_code, 2) << range.err;
  EXPECT_NE(range.err.find("ensemble.setpoints.q0_low[0]: expected a lower bound"),
            std::string::npos)
      << range.err;
  auto draws =
      RunArmbench("run " + kEr3 + " --set ensemble.setpoints.draws=3 --out " + (dir / "z"));
  EXPECT_EQ(draws.exit_code, 2) << draws.err;
  EXPECT_NE(draws.err.find("expected reference.kind \"setpoint\""), std::string::npos) << draws.err;
}

}  // namespace
}  // namespace armbench::test_ensemble
