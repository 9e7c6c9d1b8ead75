// SPDX-License-Identifier: MIT
// Load-independent cost of a step: a driver for `valgrind --tool=callgrind`, which counts the
// instructions of a bare mj_step loop and of a full runner step on the same model. The machine
// is shared, so wall-clock ratios (bench_step) move with the load; instruction counts do not.
//   tools/callgrind_step.sh        (runs this under callgrind for every bench_step scenario)
// By hand:
//   valgrind --tool=callgrind --callgrind-out-file=/tmp/cg.out
//     build/bench/bench_step_instructions er3 er3_table2 duration=2
//   callgrind_annotate --inclusive=yes /tmp/cg.out | grep -E 'BareSteps|RunnerSteps'
// and divide each inclusive count by the number of steps this program prints.
// Without valgrind it just runs (and prints the step counts), so it is cheap to keep building.
// `ensemble RUNS SCENARIO [PATH=JSON ...]`: the Monte Carlo instead (tools/callgrind_ensemble.sh):
// RunnerSteps on the ensemble's first replicate (the bound's run), then RUNS replicates as
// `armbench run --seeds RUNS --jobs 1` does them (MonteCarlo: RunStudy, metrics only).
#include "build_info.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "model/contact_free.h"
#include "model/model_cache.h"
#include "runner/ensemble.h"
#include "runner/result_tree.h"
#include "runner/runner.h"
#include "scenario/scenario.h"
#include "studies/run_study.h"
#include "studies/study.h"

namespace armbench {

// noinline: callgrind attributes each loop's instructions to one named function.
// Both sides count the same things: the run's own mjData (mj_makeData, which zero-fills
// MuJoCo's whole arena: about 1.6k instructions per step of a 2 s arm3 run) and its steps.
// ExecuteRun makes its mjData inside RunnerSteps, so the bare loop makes its own inside
// BareSteps (before 2026-12-14 it was made outside, and only the runner side paid for it).
// Plugin construction (PrepareRun) is outside both.
__attribute__((noinline)) double BareSteps(const mjModel* m, long steps) {
  MjDataPtr d(mj_makeData(m));
  for (long k = 0; k < steps; ++k) mj_step(m, d.get());
  return d->qpos[0];
}

// The same bare loop on a plant whose collision detection is switched off where nothing can
// collide, as the runner's plant is (model/contact_free.h): the second measure of the ratio.
__attribute__((noinline)) double BareStepsContactFree(const mjModel* m, long steps) {
  MjDataPtr d(mj_makeData(m));
  for (long k = 0; k < steps; ++k) mj_step(m, d.get());
  return d->qpos[0];
}

__attribute__((noinline)) double RunnerSteps(PreparedRun& run) {
  RunOutput out = ExecuteRun(run);
  return out.record.data.empty() ? 0.0 : out.record.data.back();
}

__attribute__((noinline)) bool MonteCarlo(const Scenario& s) {
  BatchOptions opt;
  opt.jobs = 1;
  opt.quiet = true;
  ResultTree files;
  return RunStudy(s, opt, files).any_failed;
}

int Ensemble(int runs, const std::string& scenario, const std::vector<std::string>& sets) {
  std::vector<std::string> all = sets;
  all.push_back("ensemble.seeds=" + std::to_string(runs));
  const Scenario s = LoadScenario(scenario, all, RegisteredStudyCatalog());
  PreparedRun run = PrepareRun(ReplicateScenario(s, ExpandReplicates(s).front()));
  RunnerSteps(run);
  const bool failed = MonteCarlo(s);
  std::printf("steps %ld runs %d%s\n", run.steps, runs, failed ? " (a replicate failed)" : "");
  return failed ? 3 : 0;
}

}  // namespace armbench

int main(int argc, char** argv) {
  using namespace armbench;
  const std::string root = ARMBENCH_SOURCE_DIR;
  if (argc >= 4 && std::string(argv[1]) == "ensemble")
    return Ensemble(std::atoi(argv[2]), root + "/scenarios/" + argv[3] + ".json",
                    std::vector<std::string>(argv + 4, argv + argc));
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: %s MODEL SCENARIO [PATH=JSON ...]\n"
                 "       %s ensemble RUNS SCENARIO [PATH=JSON ...]\n",
                 argv[0], argv[0]);
    return 2;
  }
  const std::vector<std::string> sets(argv + 3, argv + argc);
  PreparedRun run = PrepareRun(
      LoadScenario(root + "/scenarios/" + argv[2] + ".json", sets, RegisteredStudyCatalog()));
  MjModelPtr m = LoadMjcf(root + "/models/" + argv[1] + ".xml", "bench");
  // As bench_step: at rest from the reference pose.
  const double bare_last = BareSteps(m.get(), run.steps);
  MjModelPtr contact_free = CopyModel(m.get());
  DisableCollisionWhereNothingCollides(contact_free.get());
  BareStepsContactFree(contact_free.get(), run.steps);
  const double last = RunnerSteps(run);
  std::printf("steps %ld (bare and runner), last values %g %g\n", run.steps, bare_last, last);
  return 0;
}
