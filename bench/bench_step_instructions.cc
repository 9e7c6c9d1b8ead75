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
__attribute__((noinline)) void BareSteps(const mjModel* m, mjData* d, long steps) {
  for (long k = 0; k < steps; ++k) mj_step(m, d);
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
  MjDataPtr d(mj_makeData(m.get()));
  BareSteps(m.get(), d.get(), run.steps);  // as bench_step: at rest from the reference pose
  const double last = RunnerSteps(run);
  std::printf("steps %ld (bare and runner), last value %g\n", run.steps, last);
  return 0;
}
