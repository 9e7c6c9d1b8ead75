// SPDX-License-Identifier: MIT
// The controller study over setpoint draws: the single-run ledger (controller_study.cc) judged
// on every draw, then each claim as the fraction of draws where it holds with a 95 % Wilson
// interval, and the failing draws named with their q0 / q_d so that one reruns alone.
#include <cstdio>
#include <map>

#include "stats/summary.h"
#include "studies/claims.h"
#include "studies/controller/controller_study.h"

namespace armbench {
using nlohmann::json;

namespace {

std::string ExactVector(const Eigen::VectorXd& v) {
  std::string s = "[";
  char buf[40];
  for (int j = 0; j < v.size(); ++j) {
    std::snprintf(buf, sizeof(buf), "%s%.17g", j ? "," : "", v[j]);
    s += buf;
  }
  return s + "]";
}

std::string ShortVector(const Eigen::VectorXd& v) {
  std::string s = "[";
  char buf[40];
  for (int j = 0; j < v.size(); ++j) {
    std::snprintf(buf, sizeof(buf), "%s%.3f", j ? " " : "", v[j]);
    s += buf;
  }
  return s + "]";
}

struct ClaimTally {
  json first;  // the claim's entry on the first draw (text, paper)
  int holds = 0, total = 0;
  std::vector<int> failing;  // replicate indices
};

// Every claim judged on every draw: the tallies in first-seen order, and the failing claims per
// replicate.
struct DrawTallies {
  std::map<std::string, ClaimTally> tally;
  std::vector<std::string> order;
  std::vector<int> failing_per_rep;
};

DrawTallies TallyDraws(const Scenario& parent, const EnsembleResult& e) {
  const std::vector<EnsembleRun>& runs = e.runs;
  const std::vector<Replicate>& reps = e.replicates;
  DrawTallies d;
  d.failing_per_rep.assign(reps.size(), 0);
  for (size_t k = 0; k < reps.size(); ++k) {
    std::vector<ChildResult> cs;
    for (size_t i = 0; i < runs.size(); ++i) {
      ChildResult c;  // the replicate as the ledger reads a variant
      c.spec = runs[i].spec;
      c.scenario = ReplicateScenario(runs[i].scenario, reps[k]);
      c.layout = runs[i].layout;
      c.metrics = runs[i].metrics[k];
      c.study = runs[i].study[k];
      c.failure = runs[i].failures[k];
      cs.push_back(std::move(c));
    }
    json one;
    ControllerStudyReport(parent, cs, one);
    // Another arm than the paper's: its comparisons, "holds" counted as a claim's "reproduced".
    const json& ledger = one.contains("comparisons") ? one["comparisons"] : one["claims"];
    for (const auto& c : ledger) {
      const std::string id = c["id"];
      if (!d.tally.count(id)) d.order.push_back(id);
      ClaimTally& t = d.tally[id];
      if (t.first.is_null()) t.first = c;
      ++t.total;
      if (c["verdict"] == "reproduced" || c["verdict"] == "holds") {
        ++t.holds;
      } else {
        t.failing.push_back(static_cast<int>(k));
        ++d.failing_per_rep[k];
      }
    }
  }
  return d;
}

// A replicate named so that it reruns alone: its seed, and its draw's q0 / q_d exactly.
json DescribeDraw(const Scenario& parent, const std::vector<Replicate>& reps, int k) {
  const Replicate& r = reps[k];
  json d{{"replicate", k + 1}, {"seed", r.seed}};
  if (r.draw >= 0) {
    d["draw"] = r.draw + 1;
    d["q0"] = std::vector<double>(r.q0.data(), r.q0.data() + r.q0.size());
    d["q_d"] = std::vector<double>(r.q_d.data(), r.q_d.data() + r.q_d.size());
    d["rerun"] = "armbench run " + parent.file +
                 " --set ensemble=null --set initial.q=" + ExactVector(r.q0) +
                 " --set reference.q=" + ExactVector(r.q_d);
  }
  return d;
}

// One claim over the draws: the fraction holding with its Wilson interval, the verdict and the
// first failing draw; its line of the text report goes to `text`.
json DrawsClaim(const Scenario& parent, const std::vector<Replicate>& reps, const std::string& id,
                const ClaimTally& t, std::string& text, std::string* verdict_out) {
  const stats::Interval w = stats::WilsonInterval(t.holds, t.total);
  const char* verdict = t.holds == t.total ? "reproduced"
                        : w.high < 0.5     ? "contradicted"
                                           : "undecided";
  *verdict_out = verdict;
  json c{{"id", id},
         {"claim", t.first["claim"]},
         {"paper", t.first["paper"]},
         {"holds", t.holds},
         {"draws", t.total},
         {"fraction", w.estimate},
         {"wilson95", {w.low, w.high}},
         {"verdict", verdict}};
  json failing = json::array();
  for (int k : t.failing) failing.push_back(k + 1);
  c["failing_replicates"] = failing;
  if (!t.failing.empty()) c["first_failing"] = DescribeDraw(parent, reps, t.failing.front());
  char buf[512];
  std::snprintf(buf, sizeof(buf), "  %-3s [%s] holds on %d of %d (%.3f, 95%% [%.3f, %.3f]) %s\n",
                id.c_str(), verdict, t.holds, t.total, w.estimate, w.low, w.high,
                t.first["claim"].get<std::string>().c_str());
  text += buf;
  if (!t.failing.empty()) {
    const Replicate& r = reps[t.failing.front()];
    text += "      first failing: replicate " + std::to_string(t.failing.front() + 1) +
            (r.draw >= 0 ? " q0=" + ShortVector(r.q0) + " q_d=" + ShortVector(r.q_d) : "") + "\n";
  }
  return c;
}

}  // namespace

std::string ControllerDrawsReport(const Scenario& parent, const EnsembleResult& e, json& metrics,
                                  ResultTree&) {
  const std::vector<Replicate>& reps = e.replicates;
  json report;
  const DrawTallies d = TallyDraws(parent, e);
  const std::vector<int>& failing_per_rep = d.failing_per_rep;
  std::string text;
  text += "\nController claims over " + std::to_string(reps.size()) +
          " replicates (setpoint draws): fraction of draws where each holds, 95% Wilson "
          "interval\n";
  text +=
      "  rule: reproduced = holds on every draw; contradicted = the Wilson interval lies wholly "
      "below 1/2\n        (fails on most draws); undecided = holds on some draws only.\n";
  json claims = json::array();
  int nr = 0, nu = 0, nc = 0;
  for (const auto& id : d.order) {
    std::string verdict;
    claims.push_back(DrawsClaim(parent, reps, id, d.tally.at(id), text, &verdict));
    nr += verdict == "reproduced";
    nu += verdict == "undecided";
    nc += verdict == "contradicted";
  }
  text += "  claims: " + std::to_string(nr) + " reproduced, " + std::to_string(nu) +
          " undecided, " + std::to_string(nc) + " contradicted\n";
  report["claims"] = claims;
  int worst = 0;
  for (size_t k = 0; k < reps.size(); ++k)
    if (failing_per_rep[k] > failing_per_rep[worst]) worst = static_cast<int>(k);
  if (!reps.empty() && failing_per_rep[worst] > 0) {
    json w = DescribeDraw(parent, reps, worst);
    w["claims_failing"] = failing_per_rep[worst];
    report["worst"] = w;
    text += "  worst draw: replicate " + std::to_string(worst + 1) + " fails " +
            std::to_string(failing_per_rep[worst]) + " claim(s); rerun alone:\n    " +
            w.value("rerun", std::string("--set seed=") + std::to_string(reps[worst].seed)) + "\n";
  }
  metrics["report"] = report;
  return text;
}

}  // namespace armbench
