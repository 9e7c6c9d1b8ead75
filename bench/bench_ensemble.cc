// Throughput of ensembles (docs/speed.md, "Throughput"): wall time of
//   (a) the 32-seed Table 2 (er3_table2, 20 s each, metrics only), and
//   (b) a Monte Carlo of er3_table2 at 10 s each, metrics only: ARMBENCH_MC_RUNS runs (default
//       100; 1000 is the target's figure (docs/speed.md), ~1 min per --jobs value on 2 cores),
// each with --jobs 1 and --jobs 2, as `armbench run` does them (RunStudy, no files written).
// Counters: per_run_s (wall / runs), cpu_per_run_s (process CPU, all threads / runs: nearly
// load-independent), runs_per_s, efficiency (jobs 2 only: T(jobs 1) /
// (2 T(jobs 2)), from the jobs-1 case of the same benchmark run), projected_1000_runs_s
// (Monte Carlo) and load1, the 1-minute load average when the case ended: wall time counts
// other processes' turns on the cores, so quote it with the figures.
//   build/bench/bench_ensemble            (ARMBENCH_MC_RUNS=1000 for the full Monte Carlo)
#include <benchmark/benchmark.h>
#include <stdlib.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <string>

#include "build_info.h"
#include "runner/result_tree.h"
#include "scenario/scenario.h"
#include "studies/run_study.h"
#include "studies/study.h"

namespace armbench {
namespace {

const std::string kRoot = ARMBENCH_SOURCE_DIR;

int MonteCarloRuns() {
  const char* v = std::getenv("ARMBENCH_MC_RUNS");
  return v && std::atoi(v) > 0 ? std::atoi(v) : 100;
}

// CPU seconds (user + system) of the whole process, every thread.
double ProcessCpuSeconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec +
         1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

// Wall seconds of one ensemble; the jobs-1 time by case name, for the efficiency.
std::map<std::string, double>& JobsOneSeconds() {
  static std::map<std::string, double> t;
  return t;
}

void Ensemble(benchmark::State& state, const std::string& name, int seeds, double duration) {
  const int jobs = static_cast<int>(state.range(0));
  const Scenario s = LoadScenario(
      kRoot + "/scenarios/er3_table2.json",
      {"ensemble.seeds=" + std::to_string(seeds), "duration=" + std::to_string(duration)},
      RegisteredStudyCatalog());
  double wall = 0, cpu = 0;
  for (auto _ : state) {
    BatchOptions opt;
    opt.jobs = jobs;
    opt.quiet = true;
    ResultTree files;  // in memory: the time is the runs', not the disk's
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ProcessCpuSeconds();
    StudyResult r = RunStudy(s, opt, files);
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu = ProcessCpuSeconds() - c0;
    state.SetIterationTime(wall);
    if (r.any_failed) state.SkipWithError("a replicate failed");
  }
  state.counters["runs"] = seeds;
  state.counters["per_run_s"] = wall / seeds;
  state.counters["cpu_per_run_s"] = cpu / seeds;  // every thread: does not count waiting
  state.counters["runs_per_s"] = seeds / wall;
  if (jobs == 1) JobsOneSeconds()[name] = wall;
  if (jobs == 2 && JobsOneSeconds().count(name))
    state.counters["efficiency"] = JobsOneSeconds()[name] / (2 * wall);
  if (name == "mc") state.counters["projected_1000_runs_s"] = wall / seeds * 1000;
  double load[1] = {0};
  if (getloadavg(load, 1) == 1) state.counters["load1"] = load[0];
}

void BM_Table2Ensemble32(benchmark::State& state) { Ensemble(state, "table2", 32, 20.0); }
void BM_MonteCarlo10s(benchmark::State& state) { Ensemble(state, "mc", MonteCarloRuns(), 10.0); }

// Each ensemble with --jobs 1 then 2 (in that order: the efficiency counter of jobs 2 divides by
// the jobs-1 time), one iteration of wall time.
void JobsOneAndTwo(benchmark::internal::Benchmark* b) {
  b->ArgName("jobs")->Arg(1)->Arg(2)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
}

BENCHMARK(BM_Table2Ensemble32)->Apply(JobsOneAndTwo);
BENCHMARK(BM_MonteCarlo10s)->Apply(JobsOneAndTwo);

}  // namespace
}  // namespace armbench

BENCHMARK_MAIN();
