// SPDX-License-Identifier: MIT
// Throughput of ensembles (docs/speed.md, "Throughput"): wall time of
//   (a) the 32-seed Table 2 (er3_table2, 20 s each, metrics only), and
//   (b) a Monte Carlo of er3_table2 at 10 s each, metrics only: ARMBENCH_MC_RUNS runs (default
//       100; 1000 is the target's figure (docs/speed.md), ~1 min per --jobs value on 2 cores),
// each with --jobs 1 and --jobs 2, as `armbench run` does them (RunStudy, no files written; the
// fixed mmap threshold of src/main.cc).
// Counters: per_run_s (wall / runs), cpu_per_run_s (process CPU, all threads / runs: nearly
// load-independent), sys_per_run_s (its system part) and faults_per_run (minor page faults),
// runs_per_s, efficiency (jobs 2 only: T(jobs 1) /
// (2 T(jobs 2)), from the jobs-1 case of the same benchmark run), projected_1000_runs_s
// (Monte Carlo) and load1, the 1-minute load average when the case ended: wall time counts
// other processes' turns on the cores, so quote it with the figures.
// The stepping bound, measured in the same case, around the ensemble: step_s, the thread CPU
// time per step of ExecuteRun on the ensemble's first replicate (as bench_step's BM_RunnerStep,
// but as the members run: no record kept, on a worker's warm mjData and evaluators; no
// accumulators; the median of 3 runs before and 3 after the ensemble), bound_s = runs x steps x
// step_s / jobs, ratio = wall / bound_s (the target: <= 1.1 for the 1000-run Monte Carlo at
// --jobs 2) and cpu_ratio = CPU per run / (steps x step_s), its load-independent version (what
// a member costs beyond its steps; the wall ratio adds the machine's other processes).
//   build/bench/bench_ensemble            (ARMBENCH_MC_RUNS=1000 for the full Monte Carlo)
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "build_info.h"
#include "runner/ensemble.h"
#include "runner/result_tree.h"
#include "runner/reusable_data.h"
#include "runner/runner.h"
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

// The whole process, every thread: CPU seconds (user + system), system CPU seconds alone, and
// minor page faults (memory the kernel maps and zeroes on first touch).
struct ProcessUsage {
  double cpu_s, sys_s, faults;
};
ProcessUsage Usage() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double sys = ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec;
  return {ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + sys, sys,
          static_cast<double>(ru.ru_minflt)};
}

// Runner-step samples taken before and after each ensemble.
constexpr int kStepRuns = 3;

// CPU seconds of the calling thread.
double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// CPU seconds per runner step of the ensemble's first replicate, one sample per run: PrepareRun
// outside the timing, ExecuteRun inside, keeping no record, as the members do. The runs use one
// worker's scratch (runner/reusable_data.h), warmed by a first run left out: the step on memory
// already mapped, as the members after a worker's first have it. (BM_RunnerStep's fresh mjData,
// evaluator and record cost the kernel ~1.5k page faults per 10 s run here, ~10% of its CPU.)
void SampleRunnerStep(const Scenario& member, WorkerScratch& worker, std::vector<double>& samples) {
  ExecuteOptions metrics_only;
  metrics_only.keep_record = false;
  for (int i = 0; i < kStepRuns; ++i) {
    PreparedRun run = PrepareRun(member, worker.evaluators);
    const double t0 = ThreadCpuSeconds();
    ExecuteRun(run, metrics_only, worker.plant);
    samples.push_back((ThreadCpuSeconds() - t0) / run.steps);
  }
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Wall seconds of one ensemble; the jobs-1 time by case name, for the efficiency.
std::map<std::string, double>& JobsOneSeconds() {
  static std::map<std::string, double> t;
  return t;
}

void Ensemble(benchmark::State& state, const std::string& name, int seeds, double duration) {
  // As `armbench run` has it (src/main.cc): the fixed mmap threshold, so each large allocation
  // of a run (MuJoCo's data) is mapped and unmapped as it is there.
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
  const int jobs = static_cast<int>(state.range(0));
  const Scenario s = LoadScenario(
      kRoot + "/scenarios/er3_table2.json",
      {"ensemble.seeds=" + std::to_string(seeds), "duration=" + std::to_string(duration)},
      RegisteredStudyCatalog());
  // The step is sampled before and after the ensemble (the machine's load drifts while it runs).
  const Scenario member = ReplicateScenario(s, ExpandReplicates(s).front());
  WorkerScratch worker;
  std::vector<double> step_samples, warm_up;
  SampleRunnerStep(member, worker, warm_up);  // maps the worker's memory: not sampled
  SampleRunnerStep(member, worker, step_samples);
  double wall = 0, cpu = 0, sys = 0, faults = 0;
  for (auto _ : state) {
    BatchOptions opt;
    opt.jobs = jobs;
    opt.quiet = true;
    ResultTree files;  // in memory: the time is the runs', not the disk's
    const auto t0 = std::chrono::steady_clock::now();
    const ProcessUsage u0 = Usage();
    StudyResult r = RunStudy(s, opt, files);
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const ProcessUsage u1 = Usage();
    cpu = u1.cpu_s - u0.cpu_s;
    sys = u1.sys_s - u0.sys_s;
    faults = u1.faults - u0.faults;
    state.SetIterationTime(wall);
    if (r.any_failed) state.SkipWithError("a replicate failed");
  }
  SampleRunnerStep(member, worker, step_samples);
  const double step_s = Median(step_samples);
  state.counters["runs"] = seeds;
  state.counters["per_run_s"] = wall / seeds;
  state.counters["cpu_per_run_s"] = cpu / seeds;  // every thread: does not count waiting
  state.counters["sys_per_run_s"] = sys / seeds;
  state.counters["faults_per_run"] = faults / seeds;
  state.counters["runs_per_s"] = seeds / wall;
  if (jobs == 1) JobsOneSeconds()[name] = wall;
  if (jobs == 2 && JobsOneSeconds().count(name))
    state.counters["efficiency"] = JobsOneSeconds()[name] / (2 * wall);
  if (name == "mc") state.counters["projected_1000_runs_s"] = wall / seeds * 1000;
  const double steps_per_run = static_cast<double>(s.steps);
  const double bound = seeds * steps_per_run * step_s / jobs;
  state.counters["step_s"] = step_s;
  state.counters["bound_s"] = bound;
  state.counters["ratio"] = wall / bound;
  state.counters["cpu_ratio"] = cpu / seeds / (steps_per_run * step_s);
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
