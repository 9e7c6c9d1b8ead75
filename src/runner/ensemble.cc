// SPDX-License-Identifier: MIT
#include "runner/ensemble.h"

#include <algorithm>
#include <cstdio>

#include "core/error.h"
#include "runner/parallel_for.h"
#include "runner/progress.h"
#include "runner/reusable_data.h"

namespace armbench {
using nlohmann::json;

std::vector<Replicate> ExpandReplicates(const Scenario& s) {
  std::vector<Replicate> reps;
  // The members' draws a study section declares (the controller study's setpoints), if any.
  const std::vector<MemberDraw> drawn =
      s.studies ? s.studies->MemberDraws(s) : std::vector<MemberDraw>{};
  const int draws = std::max<int>(1, static_cast<int>(drawn.size()));
  for (int k = 0; k < draws; ++k) {
    for (int i = 0; i < s.seeds; ++i) {
      Replicate r;
      r.index = static_cast<int>(reps.size());
      r.seed = s.first_seed + static_cast<std::uint64_t>(i);
      r.draw = drawn.empty() ? -1 : k;
      if (!drawn.empty()) r.q0 = drawn[k].q0, r.q_d = drawn[k].q_d;
      reps.push_back(r);
    }
  }
  return reps;
}

Scenario ReplicateScenario(const Scenario& base, const Replicate& r) {
  Scenario s = base;
  s.seed = r.seed;
  if (r.draw >= 0) {
    s.q0 = r.q0;
    s.qd0.setZero(s.n);
    s.start_on_reference = false;
    s.reference.params["q"] = std::vector<double>(r.q_d.data(), r.q_d.data() + r.q_d.size());
  }
  return s;
}

EnsembleResult RunEnsembleBatch(const Scenario& s, const BatchOptions& opt, ResultTree& out) {
  std::vector<ChildSpec> specs = ExpandChildren(s);
  EnsembleResult result;
  result.replicates = ExpandReplicates(s);
  const std::vector<Replicate>& reps = result.replicates;
  std::vector<EnsembleRun>& runs = result.runs;
  runs.resize(specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    runs[i].spec = specs[i];
    runs[i].scenario = ChildScenario(s, specs[i]);
    runs[i].metrics.assign(reps.size(), nullptr);
    runs[i].study.assign(reps.size(), nullptr);
    runs[i].failures.assign(reps.size(), "");
  }
  const size_t R = reps.size();
  Progress progress(s.name, CountMembers(runs.size() * R, opt), !opt.quiet);
  // Each worker steps its members on one plant mjData, reset between them, and one set of
  // rigid-body evaluators (same numbers as fresh ones: runner/reusable_data.h).
  std::vector<WorkerScratch> scratch(Workers(runs.size() * R, opt.jobs));
  ParallelForWorkers(runs.size() * R, opt.jobs, [&](size_t task, int worker) {
    if (opt.run_member && !opt.run_member(task)) return;
    EnsembleRun& er = runs[task / R];
    const size_t k = task % R;
    PreparedRun run =
        PrepareRun(ReplicateScenario(er.scenario, reps[k]), scratch[worker].evaluators);
    if (k == 0) er.layout = run.layout;
    try {  // replicates write no files and no series: the record is kept only for a hook
      AnalyzedRun a = ExecuteAndAnalyze(run, opt.post_run, task / R, er.spec.label, false, false,
                                        scratch[worker].plant);
      er.metrics[k] = std::move(a.metrics);
      er.study[k] = std::move(a.study);
    } catch (const RunFailed& e) {
      er.failures[k] = e.what();
    }
    if (opt.member_done)
      opt.member_done({task, er.spec, static_cast<int>(k), run.scenario, er.metrics[k], er.study[k],
                       er.failures[k]});
    progress.Done();
  });  // each replicate's record is freed when its task ends
  progress.Finish();

  if (opt.run_member) return result;  // a shard: the merge collects the ensemble
  if (!opt.quiet)
    std::fprintf(stderr, "armbench: %s: %zu run%s x %zu replicate%s done\n", s.name.c_str(),
                 runs.size(), runs.size() == 1 ? "" : "s", R, R == 1 ? "" : "s");
  return CollectEnsemble(s, std::move(result.runs), std::move(result.replicates), out);
}

EnsembleResult CollectEnsemble(const Scenario& s, std::vector<EnsembleRun> runs,
                               std::vector<Replicate> replicates, ResultTree& out) {
  EnsembleResult result;
  result.runs = std::move(runs);
  result.replicates = std::move(replicates);
  const std::vector<Replicate>& reps = result.replicates;
  const size_t R = reps.size();
  for (auto& er : result.runs) {
    ChildResult c;
    c.spec = er.spec;
    for (size_t k = 0; k < R; ++k) {
      if (er.failures[k].empty()) continue;
      char buf[96];
      std::snprintf(buf, sizeof(buf), "replicate %zu (seed %llu", k + 1,
                    static_cast<unsigned long long>(reps[k].seed));
      c.failure = std::string(buf) +
                  (reps[k].draw >= 0 ? ", draw " + std::to_string(reps[k].draw + 1) : "") +
                  "): " + er.failures[k];
      break;
    }
    result.any_failed |= !c.failure.empty();
    c.scenario = er.scenario;
    c.layout = er.layout;
    result.children.push_back(std::move(c));
  }
  // As a batch records it: each variant's set as the patch from the resolved base, so that
  // rerunning this scenario.json repeats every run (the raw sets merged into the resolved base
  // would carry one controller kind's fields into another's).
  std::vector<Scenario> child_scenarios;
  for (const auto& er : result.runs) child_scenarios.push_back(er.scenario);
  out.Add("scenario.json", BatchScenarioJson(s, child_scenarios).dump(2) + "\n");
  return result;
}

}  // namespace armbench
