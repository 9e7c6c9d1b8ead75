// SPDX-License-Identifier: MIT
// Round-off honesty: bit-identical replicates (noise-free seeds) are one run, labelled a point
// estimate everywhere (no interval, no decided verdict); the declared initial-angle
// perturbation is deterministic for a seed and any --jobs, size 0 reproduces the unperturbed
// run bit for bit, and it gives noise-free replicates a real spread; the round-off check of a
// single run reports each figure's spread and re-judges the claims; bad values of the new
// fields are one line naming the file and field, exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "build_info.h"
#include "cli_support.h"
#include "figures/report_page.h"
#include "runner/initial_perturbation.h"
#include "stats/summary.h"
#include "stats/verdict.h"
#include "studies/claims.h"
#include "studies/result_tables.h"

namespace armbench::test_roundoff {
namespace {

using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using nlohmann::json;

const std::string kSrc = ARMBENCH_SOURCE_DIR;
const std::string kEr3 = kSrc + "/scenarios/er3_table2.json";
const std::string kShort = " --set duration=1.5 --quiet";
const std::string kNoiseFree = " --set sensors.position.noise_std=0";

json Metrics(const std::string& dir) {
  json m = json::parse(ReadFile(dir + "/metrics.json"));
  m.erase("invocation");
  return m;
}

// Bit-identical replicates (not one ulp apart) are one run: no interval and a "point estimate"
// verdict, which also makes the overall one; a zero-width interval of differing runs still decides.
TEST(PointEstimate, IdenticalGiveNoVerdict) {
  EXPECT_TRUE(stats::AllIdentical({0.3, 0.3, 0.3, 0.3}));
  EXPECT_FALSE(stats::AllIdentical({0.3, 0.30000000000000004, 0.3}));  // one ulp apart
  EXPECT_FALSE(stats::AllIdentical({0.3}));
  const stats::Interval i = stats::AsOneRun(stats::MeanInterval({0.3, 0.3, 0.3, 0.3}));
  EXPECT_TRUE(i.identical);
  EXPECT_FALSE(i.defined);
  EXPECT_EQ(i.low, i.high);
  EXPECT_EQ(stats::BelowBoundary(i), stats::Verdict::kPointEstimate);
  EXPECT_EQ(stats::InsideBand(i, 0, 1), stats::Verdict::kPointEstimate);
  const stats::Interval d = stats::AsOneRun(stats::PairedDifferenceInterval({2, 2, 2}, {3, 3, 3}));
  EXPECT_EQ(stats::BelowBoundary(d), stats::Verdict::kPointEstimate);
  EXPECT_EQ(stats::PointSide(d), stats::Verdict::kReproduced);  // its one run is below 0
  // Without the one-run label a zero-width interval of differing runs is still decided.
  EXPECT_EQ(stats::BelowBoundary(stats::PairedDifferenceInterval({2, 2, 2}, {3, 3, 3})),
            stats::Verdict::kReproduced);
  stats::VerdictCounts c;
  c.Add(stats::Verdict::kReproduced);
  c.AddPoint(stats::Verdict::kContradicted);
  EXPECT_EQ(c.Overall(), stats::Verdict::kPointEstimate);
  EXPECT_EQ(c.contradicted, 1);
  const json claim = CountedClaim("T1", "x", "rule", "paper", "ours", c, "joints");
  EXPECT_EQ(claim["verdict"], "point estimate (replicates identical)");
  EXPECT_EQ(claim["counts"]["point_estimates"], 1);
  EXPECT_NE(FormatClaims(json::array({claim})).find("1 point estimates"), std::string::npos);
}

// A noise-free 3-seed ensemble is labelled "one run repeated 3 times": no intervals, and every
// claim and comparison is a point estimate.
TEST(PointEstimate, NoiseFreeIsOneRun) {
  ScratchDir dir;
  auto r = RunArmbench("run " + kEr3 + kShort + kNoiseFree + " --seeds 3 --out " + (dir / "e"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = Metrics(dir / "e");
  const json& f = m["figures"]["observers.stsmo.tau_error_rms[2]"];
  EXPECT_TRUE(f.value("identical", false));
  EXPECT_TRUE(f["ci95"].is_null());
  const json& t = m["table2_ensemble"];
  for (const auto& c : t["claims"]) {
    EXPECT_EQ(c["verdict"], "point estimate (replicates identical)") << c["id"];
    EXPECT_EQ(c["counts"]["point_estimates"], c["id"] == "T3" ? 12 : 6) << c["id"];
  }
  for (const auto& v : t["rms_error"]["verdict"])
    EXPECT_EQ(v, "point estimate (replicates identical)");
  EXPECT_TRUE(t["rms_error"]["difference"]["stsmo"][0]["ci95"].is_null());
  EXPECT_NE(r.out.find("one run repeated 3 times"), std::string::npos) << r.out;
  // The paper's four claims, then the momentum observer's two comparisons beyond the paper.
  EXPECT_NE(r.out.find("claims: 0 reproduced, 0 undecided, 0 contradicted, 4 point estimates"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("comparisons: 0 reproduced, 0 undecided, 0 contradicted, 2 point estimates"),
            std::string::npos)
      << r.out;
}

// initial.perturbation = 0 leaves the angles, the time series and metrics.json bit for bit as
// without it, whatever the draw.
TEST(Perturbation, SizeZeroIsUnperturbed) {
  double q[3] = {0.1, -0.2, 0.3};
  Scenario s;
  s.n = 3;
  s.perturbation_draw = 7;
  PerturbInitialAngles(s, q);  // initial_perturbation = 0
  EXPECT_EQ(q[0], 0.1);
  EXPECT_EQ(q[1], -0.2);
  EXPECT_EQ(q[2], 0.3);
  ScratchDir dir;
  auto a = RunArmbench("run " + kEr3 + kShort + " --out " + (dir / "a"));
  auto b = RunArmbench("run " + kEr3 + kShort +
                       " --set initial.perturbation=0 --set initial.perturbation_draw=5 --out " +
                       (dir / "b"));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(ReadFile(dir / "a/timeseries.csv"), ReadFile(dir / "b/timeseries.csv"));
  EXPECT_EQ(Metrics(dir / "a"), Metrics(dir / "b"));
}

// A 1e-12 rad perturbation is the same per seed and draw and for any --jobs, differs between
// draws, and makes noise-free seeds differ: real intervals, no point estimates.
TEST(Perturbation, DeterministicSeedsDiffer) {
  Scenario s;
  s.n = 6;
  s.seed = 3;
  s.initial_perturbation = 1e-12;
  double q1[6] = {}, q2[6] = {}, q3[6] = {};
  PerturbInitialAngles(s, q1);
  PerturbInitialAngles(s, q2);
  s.perturbation_draw = 1;
  PerturbInitialAngles(s, q3);
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(q1[j], q2[j]);
    EXPECT_NE(q1[j], q3[j]);  // another draw of the same seed
    EXPECT_GT(std::fabs(q1[j]), 0.0);
    EXPECT_LT(std::fabs(q1[j]), 1e-10);  // ~1e-12 rad, far below the 4e-7 rad encoder count
  }
  ScratchDir dir;
  const std::string run =
      "run " + kEr3 + kShort + kNoiseFree + " --set initial.perturbation=1e-12 --seeds 3 --out ";
  auto a = RunArmbench(run + (dir / "a") + " --jobs 1");
  auto b = RunArmbench(run + (dir / "b") + " --jobs 2");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(ReadFile(dir / "a/ensemble.csv"), ReadFile(dir / "b/ensemble.csv"));
  EXPECT_EQ(Metrics(dir / "a"), Metrics(dir / "b"));
  // The noise-free seeds now differ: a real interval, no point estimates.
  const json m = Metrics(dir / "a");
  int spread = 0;
  for (const auto& [path, f] : m["figures"].items()) {
    EXPECT_FALSE(f.value("identical", false)) << path;
    if (f["ci95"].is_array()) spread += f["ci95"][0].get<double>() < f["ci95"][1].get<double>();
  }
  EXPECT_GT(spread, 0);
  EXPECT_EQ(a.out.find("one run repeated"), std::string::npos);
  for (const auto& c : m["table2_ensemble"]["claims"])
    EXPECT_FALSE(c["counts"].contains("point_estimates")) << c["id"];
}

// roundoff_check.runs = 3 leaves the run's own figures unchanged, reports each figure's spread
// (also beside each cell of report.html), re-judges claims that turn between runs, and is the
// same for any --jobs.
TEST(RoundoffCheck, SpreadBesideValue) {
  ScratchDir dir;
  auto plain = RunArmbench("run " + kEr3 + kShort + " --no-series --out " + (dir / "p"));
  auto r = RunArmbench("run " + kEr3 + kShort +
                       " --no-series --set roundoff_check.runs=3 --jobs 2 --out " + (dir / "c"));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json p = Metrics(dir / "p"), m = Metrics(dir / "c");
  // The unperturbed run's own figures are unchanged by the check.
  EXPECT_EQ(p["observers"], m["observers"]);
  const json& c = m["roundoff_check"];
  EXPECT_EQ(c["runs"], 3);
  EXPECT_EQ(c["size"], 1e-12);
  EXPECT_EQ(c["figures"]["observers.stsmo.tau_error_rms[1]"]["value"],
            p["observers"]["stsmo"]["tau_error_rms"][1]);
  int moved = 0;
  for (const auto& [path, f] : c["figures"].items()) {
    EXPECT_EQ(f["runs"].size(), 4u) << path;
    EXPECT_EQ(f["runs"][0], f["value"]) << path;
    EXPECT_LE(f["min"].get<double>(), f["value"].get<double>()) << path;
    EXPECT_GE(f["max"].get<double>(), f["value"].get<double>()) << path;
    moved += f["spread"].get<double>() > 0;
  }
  EXPECT_GT(moved, 0);  // 1e-12 rad moves the plant's figures at least
  for (const auto& claim : m["table2"]["claims"]) {
    ASSERT_TRUE(claim.contains("roundoff")) << claim["id"];
    const size_t turns = claim["roundoff"]["turns_between_runs"].size();
    const size_t fails = claim["roundoff"]["fails_in_every_run"].size();
    if (turns > 0 && fails == 0) {
      EXPECT_EQ(claim["verdict"], "undecided (inside the round-off spread)");
    }
    if (fails > 0) {
      EXPECT_EQ(claim["verdict"], "not reproduced");
    }
  }
  EXPECT_NE(r.out.find("Round-off spread of Table 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" ±"), std::string::npos);
  // report.html shows the same ± beside each Table 2 cell: the largest deviation of a copy.
  figures::WriteReportPage(dir / "c", {}, StudyTables(Metrics(dir / "c")));
  const std::string html = ReadFile(dir / "c/report.html");
  const std::string cell = "table2.rms_error.improvement_percent[2]";
  const json& f = c["figures"][cell];
  const double dev = std::max(f["max"].get<double>() - f["value"].get<double>(),
                              f["value"].get<double>() - f["min"].get<double>());
  char want[64];
  std::snprintf(want, sizeof(want), "<span class=\"spread\">&plusmn;%.2g</span>", dev);
  const size_t at = html.find("data-json=\"" + cell + "\">");
  ASSERT_NE(at, std::string::npos);
  const size_t open = html.find('>', at) + 1;
  const std::string shown = html.substr(open, html.find("</td>", at) - open);
  EXPECT_NE(shown.find(want), std::string::npos) << want << " in " << shown;
  // Deterministic for any --jobs.
  auto one = RunArmbench("run " + kEr3 + kShort +
                         " --no-series --set roundoff_check.runs=3 --jobs 1 --out " + (dir / "o"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(Metrics(dir / "o"), m);
}

// A bad perturbation or roundoff_check value, or the check with an ensemble, is one line naming
// the file and field, exit 2, no output directory.
TEST(RoundoffFields, BadValuesOneLineExit2) {
  ScratchDir dir;
  const json base = json::parse(ReadFile(kEr3));
  const struct {
    const char* section;
    const char* name;
    json value;
  } cases[] = {
      {"initial", "perturbation", -1e-12},   {"initial", "perturbation", 1e-3},
      {"initial", "perturbation", "x"},      {"initial", "perturbation_draw", -1},
      {"initial", "perturbation_draw", 1.5}, {"roundoff_check", "runs", -2},
      {"roundoff_check", "runs", 1000},      {"roundoff_check", "size", 0},
      {"roundoff_check", "size", 1},         {"roundoff_check", "sise", 1e-12},
  };
  int k = 0;
  for (const auto& c : cases) {
    json doc = base;
    doc["model"] = kSrc + "/models/er3.xml";
    doc["duration"] = 1.5;
    doc[c.section][c.name] = c.value;
    const std::string file = dir / ("bad" + std::to_string(k++) + ".json");
    armbench::testing::WriteFile(file, doc.dump());
    auto r = RunArmbench("run " + file + " --quiet --out " + (dir / "x"));
    const std::string field = std::string(c.section) + "." + c.name;
    EXPECT_EQ(r.exit_code, 2) << field << " " << c.value;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("armbench: " + file + ": " + field + ": ", 0), 0u) << r.err;
  }
  // The check repeats a single run: not with an ensemble (nor a sweep, nor variants).
  auto e = RunArmbench("run " + kEr3 + kShort + " --seeds 2 --set roundoff_check.runs=2 --out " +
                       (dir / "y"));
  EXPECT_EQ(e.exit_code, 2);
  EXPECT_NE(e.err.find("roundoff_check.runs: expected 0 here"), std::string::npos) << e.err;
  EXPECT_EQ(std::count(e.err.begin(), e.err.end(), '\n'), 1) << e.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x"));
  EXPECT_FALSE(std::filesystem::exists(dir / "y"));
}

}  // namespace
}  // namespace armbench::test_roundoff
