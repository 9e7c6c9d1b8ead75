// SPDX-License-Identifier: MIT
// The controller claims under the choices the paper leaves open (settling band, synchronization
// measure, torque instants): the measures they rest on, and `armbench robustness` on
// controller-study scenarios.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "runner/batch.h"
#include "runner/metrics.h"
#include "runner/runner.h"
#include "scenario/scenario.h"
#include "studies/controller/claim_rules.h"
#include "studies/controller/regulation_measures.h"
#include "studies/study.h"

namespace armbench::test_controller_claims {
namespace {
using nlohmann::json;
using testing::ReadFile;
using testing::RunArmbench;
using testing::ScratchDir;

const std::string kAll = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/arm3_all.json";
const std::string kDraws =
    std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/arm3_random_setpoints.json";

// The arm3_all variant running `kind`, simulated with its record kept.
struct KeptRun {
  Scenario scenario;
  PreparedRun run;
  Record record;
};
KeptRun RunVariant(const std::string& kind) {
  const Scenario all = LoadScenario(kAll, {}, RegisteredStudyCatalog());
  for (const ChildSpec& c : ExpandChildren(all)) {
    Scenario s = ChildScenario(all, c);
    if (s.controller.kind != kind) continue;
    PreparedRun run = PrepareRun(s);
    Record record = ExecuteRun(run).record;
    return {s, std::move(run), std::move(record)};
  }
  ADD_FAILURE() << "arm3_all has no variant " << kind;
  std::abort();
}

// C3 (spread <= 25 % of the slowest joint's settling time) on SOFPD+S of arm3_all holds for
// bands under 4.5 % of the step, fails from 4.5 % to 8.5 % and holds above: the verdict rests on
// the band, which the paper does not give.
TEST(ControllerClaims, BandSweepFlipsC3) {
  const KeptRun r = RunVariant("sofpd_s");
  const std::vector<SettleBand> bands{
      {"4%", 0.04, 0}, {"5%", 0.05, 0}, {"8%", 0.08, 0}, {"9%", 0.09, 0}};
  const json m = RegulationMeasures::Of(r.record, r.scenario.timestep, bands, 0.2);
  std::vector<bool> together;
  for (const json& b : m["bands"])
    together.push_back(claim_rules::SettlesTogether(b["settling_spread"], b["settling_time_all"]));
  EXPECT_EQ(together, (std::vector<bool>{true, false, false, true}));
}

// The 2 % band of the measures is the study's settling time exactly (same row convention), and
// the band list changes only the band figures: the synchronization figures stay bit-identical.
TEST(ControllerClaims, BandChangesOnlySettling) {
  const KeptRun r = RunVariant("sopd");
  const json metrics = ComputeMetrics(r.run, r.record);
  const json a = RegulationMeasures::Of(r.record, r.scenario.timestep,
                                        SettleBands(r.scenario.settle_tolerance), 0.2);
  const json b = RegulationMeasures::Of(r.record, r.scenario.timestep, {PaperMatchedBand()}, 0.2);
  ASSERT_EQ(a["bands"][0]["label"], "2%");
  EXPECT_EQ(a["bands"][0]["settling_time"], metrics["setpoint"]["settling_time"]);
  EXPECT_EQ(a["bands"][0]["settling_spread"], metrics["setpoint"]["settling_spread"]);
  EXPECT_NE(a["bands"][0]["settling_time"], b["bands"][0]["settling_time"]);
  for (const char* k :
       {"sync_error_max", "sync_error_iae", "coupled_error_max", "coupled_error_iae"})
    EXPECT_EQ(a[k], b[k]) << k;
}

// Peak |E| per controller in metrics.json equals max |T e| recomputed from the logged angles of
// timeseries.csv, with T of eq. (11) written out for n = 3.
TEST(ControllerClaims, PeakSyncErrorMatchesLoggedAngles) {
  ScratchDir dir;
  const auto r = RunArmbench("run " + kAll + " --quiet --out " + (dir / "all"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double T[3][3] = {{2, -1, -1}, {-1, 2, -1}, {-1, -1, 2}};
  const json metrics = json::parse(ReadFile(dir / "all/metrics.json"));
  int checked = 0;
  for (const auto& [label, run] : metrics["runs"].items()) {
    std::ifstream csv(dir / ("all/" + label + "/timeseries.csv"));
    std::string line;
    std::getline(csv, line);
    std::vector<std::string> names;
    std::stringstream hs(line);
    for (std::string f; std::getline(hs, f, ',');) names.push_back(f);
    auto col = [&](const std::string& n) {
      return static_cast<int>(std::find(names.begin(), names.end(), n) - names.begin());
    };
    const int q[3] = {col("q1"), col("q2"), col("q3")},
              ref[3] = {col("ref1"), col("ref2"), col("ref3")};
    double peak[3] = {0, 0, 0};
    while (std::getline(csv, line)) {
      std::vector<double> v;
      std::stringstream ls(line);
      for (std::string f; std::getline(ls, f, ',');) v.push_back(std::strtod(f.c_str(), nullptr));
      double e[3];
      for (int j = 0; j < 3; ++j) e[j] = v[q[j]] - v[ref[j]];
      for (int i = 0; i < 3; ++i)
        peak[i] = std::max(peak[i], std::fabs(T[i][0] * e[0] + T[i][1] * e[1] + T[i][2] * e[2]));
    }
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(run["setpoint"]["sync_error_max"][i].get<double>(), peak[i], 1e-12)
          << label << " joint " << i + 1;
    ++checked;
  }
  EXPECT_EQ(checked, 5);
  // By peak |E| SOFPD+S is the least synchronized law of arm3_all.
  const double s = metrics["runs"]["sofpd_s"]["setpoint"]["sync_error_max"][0];
  EXPECT_GT(s, metrics["runs"]["sopd"]["setpoint"]["sync_error_max"][0].get<double>());
}

const json& ClaimOf(const json& claims, const std::string& id) {
  for (const json& c : claims)
    if (c["id"] == id) return c;
  static const json none;
  ADD_FAILURE() << "no claim " << id;
  return none;
}

// `armbench robustness` on arm3_all: the study's own choice gives the study's ledger verdicts;
// each claim is scored only on the axes its rule depends on; within a claim the band changes
// only "slower" and the synchronization measure only "less synchronized"; the C3 flip at 5 %
// and the C2 reversal at matched instants are reported as not surviving.
TEST(ControllerClaims, RobustnessSingleRuns) {
  ScratchDir dir;
  const auto run = RunArmbench("run " + kAll + " --quiet --no-series --out " + (dir / "run"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto rob = RunArmbench("robustness " + kAll + " --quiet --out " + (dir / "rob"));
  ASSERT_EQ(rob.exit_code, 0) << rob.err;
  const json ledger = json::parse(ReadFile(dir / "run/metrics.json"))["report"]["claims"];
  const json r = json::parse(ReadFile(dir / "rob/metrics.json"))["robustness"];
  EXPECT_EQ(r["mode"], "single runs");
  const std::map<std::string, json> axes{{"C2", {"torque"}},
                                         {"C3", {"band"}},
                                         {"C4", {"band", "sync"}},
                                         {"C5", {"band"}},
                                         {"C6", {"band", "sync"}}};
  ASSERT_EQ(r["claims"].size(), axes.size());
  for (const json& c : r["claims"]) {
    const std::string id = c["id"];
    SCOPED_TRACE(id);
    EXPECT_EQ(c["axes"], axes.at(id));
    EXPECT_EQ(c["committed"], ClaimOf(ledger, id)["verdict"]);
    std::map<std::string, json> slower_by_band, sync_by_measure;
    for (const json& x : c["choices"]) {
      if (!x["parts"].contains("slower")) continue;
      const std::string band = x["band"];
      if (!slower_by_band.count(band)) slower_by_band[band] = x["parts"]["slower"];
      EXPECT_EQ(x["parts"]["slower"], slower_by_band[band]) << x["label"];
      if (!x.contains("sync")) continue;
      const std::string sync = x["sync"];
      // Measures over the whole run do not depend on the band at all.
      if (sync == "peak |E| (11)" || sync == "integral |E| (11)" || sync == "integral |eps| (12)") {
        if (!sync_by_measure.count(sync)) sync_by_measure[sync] = x["parts"]["sync"];
        EXPECT_EQ(x["parts"]["sync"], sync_by_measure[sync]) << x["label"];
      }
    }
  }
  const json& c3 = ClaimOf(r["claims"], "C3");
  EXPECT_FALSE(c3["survives"].get<bool>());
  for (const json& x : c3["choices"])
    EXPECT_EQ(x["verdict"], x["band"] == "5%" ? "not reproduced" : "reproduced") << x["label"];
  const json& c2 = ClaimOf(r["claims"], "C2");
  EXPECT_EQ(c2["choices"][0]["verdict"], "reproduced");
  EXPECT_EQ(c2["choices"][1]["verdict"], "not reproduced");
  EXPECT_TRUE(ClaimOf(r["claims"], "C5")["survives"].get<bool>());
}

// On setpoint draws the study's own choice gives the study's draws ledger: the same number of
// draws where each claim holds.
TEST(ControllerClaims, RobustnessOnDraws) {
  ScratchDir dir;
  const std::string sets = " --set ensemble.setpoints.draws=3 --set duration=4";
  const auto run = RunArmbench("run " + kDraws + sets + " --quiet --jobs 2 --out " + (dir / "run"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto rob =
      RunArmbench("robustness " + kDraws + sets + " --quiet --jobs 2 --out " + (dir / "rob"));
  ASSERT_EQ(rob.exit_code, 0) << rob.err;
  const json ledger = json::parse(ReadFile(dir / "run/metrics.json"))["report"]["claims"];
  const json r = json::parse(ReadFile(dir / "rob/metrics.json"))["robustness"];
  EXPECT_EQ(r["mode"], "setpoint draws");
  EXPECT_EQ(r["replicates"], 3);
  for (const json& c : r["claims"]) {
    SCOPED_TRACE(c["id"].get<std::string>());
    const json& study = ClaimOf(ledger, c["id"]);
    EXPECT_EQ(c["choices"][0]["holds"], study["holds"]);
    EXPECT_EQ(c["committed"], study["verdict"]);
  }
}

// A controller scenario's runs are its own: --seeds there is one line of bad input, exit 2.
TEST(ControllerClaims, RobustnessRejectsSeeds) {
  ScratchDir dir;
  const auto r = RunArmbench("robustness " + kAll + " --seeds 4 --out " + (dir / "rob"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--seeds"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "rob/metrics.json"));
}

}  // namespace
}  // namespace armbench::test_controller_claims
