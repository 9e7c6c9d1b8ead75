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
#include "build_info.h"

#include <cstdio>
#include <string>
#include <vector>

#include "runner/runner.h"
#include "scenario/scenario.h"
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

__attribute__((noinline)) double RunnerSteps(PreparedRun& run) {
  RunOutput out = ExecuteRun(run);
  return out.record.data.empty() ? 0.0 : out.record.data.back();
}

}  // namespace armbench

int main(int argc, char** argv) {
  using namespace armbench;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s MODEL SCENARIO [PATH=JSON ...]\n", argv[0]);
    return 2;
  }
  const std::string root = ARMBENCH_SOURCE_DIR;
  const std::vector<std::string> sets(argv + 3, argv + argc);
  PreparedRun run = PrepareRun(
      LoadScenario(root + "/scenarios/" + argv[2] + ".json", sets, RegisteredStudyCatalog()));
  MjModelPtr m = LoadMjcf(root + "/models/" + argv[1] + ".xml", "bench");
  // As bench_step: at rest from the reference pose.
  const double bare_last = BareSteps(m.get(), run.steps);
  const double last = RunnerSteps(run);
  std::printf("steps %ld (bare and runner), last values %g %g\n", run.steps, bare_last, last);
  return 0;
}
