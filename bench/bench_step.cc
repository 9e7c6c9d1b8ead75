// SPDX-License-Identifier: MIT
// Speed of the engine against MuJoCo itself, on the same model (cf. MuJoCo's
// sample/testspeed.cc): (a) a bare mj_step loop, (b) the full runner step (plant friction,
// sensors, controller, observers, logging) of the committed scenarios, reported as time per
// step and as the ratio b/a; (c) one update of each observer on the ER3, alone and as a share
// of the full er3_table2 step, and the built-in `linear` against its port to the plugin C ABI
// (examples/plugins/c_linear_observer/c_linear.c loaded from its shared library: C function
// pointers for the update and every nominal-dynamics call, a finiteness check of the outputs).
// Times are the thread's CPU time (CLOCK_THREAD_CPUTIME_ID), not wall time: on a shared machine
// wall time counts the other processes' turns on the core; on a quiet one the two agree. Run
// with repetitions and read the medians; tools/callgrind_step.sh gives the same ratios in
// instructions, which do not depend on the load at all.
//   build/bench/bench_step --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include "build_info.h"

#include <time.h>

#include <map>

#include "model/model_cache.h"
#include "model/rigid_body_evaluator.h"
#include "plugin_host/catalog.h"
#include "runner/runner.h"
#include "scenario/scenario.h"
#include "studies/study.h"

namespace armbench {
namespace {

const std::string kRoot = ARMBENCH_SOURCE_DIR;

std::string ModelPath(const std::string& name) { return kRoot + "/models/" + name + ".xml"; }

// CPU time of the calling thread [ns].
double CpuNs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e9 + ts.tv_nsec;
}

// Nanoseconds per bare mj_step on a model at rest from its reference pose (best of 5 x 20000).
double BareStepNs(const std::string& model) {
  static std::map<std::string, double> cache;
  if (cache.count(model)) return cache[model];
  MjModelPtr m = LoadMjcf(ModelPath(model), "bench");
  MjDataPtr d(mj_makeData(m.get()));
  double best = 1e300;
  for (int rep = 0; rep < 5; ++rep) {
    mj_resetData(m.get(), d.get());
    const double t0 = CpuNs();
    for (int k = 0; k < 20000; ++k) mj_step(m.get(), d.get());
    best = std::min(best, (CpuNs() - t0) / 20000);
  }
  return cache[model] = best;
}

// Nanoseconds of one mj_makeData on a model (best of 5). ExecuteRun makes the run's mjData
// (MuJoCo zero-fills its whole arena), so the bare side of BM_RunnerStep's ratio pays for one
// too, spread over the same number of steps: both sides count the same things.
double MakeDataNs(const std::string& model) {
  static std::map<std::string, double> cache;
  if (cache.count(model)) return cache[model];
  MjModelPtr m = LoadMjcf(ModelPath(model), "bench");
  double best = 1e300;
  for (int rep = 0; rep < 5; ++rep) {
    const double t0 = CpuNs();
    MjDataPtr d(mj_makeData(m.get()));
    best = std::min(best, CpuNs() - t0);
  }
  return cache[model] = best;
}

// Nanoseconds per full runner step of er3_table2 (three observers), measured once.
double FullStepNs() {
  static double ns = 0;
  if (ns > 0) return ns;
  PreparedRun run = PrepareRun(
      LoadScenario(kRoot + "/scenarios/er3_table2.json", {"duration=5"}, RegisteredStudyCatalog()));
  const double t0 = CpuNs();
  ExecuteRun(run);
  return ns = (CpuNs() - t0) / run.steps;
}

void BM_BareMjStep(benchmark::State& state, const std::string& model) {
  MjModelPtr m = LoadMjcf(ModelPath(model), "bench");
  MjDataPtr d(mj_makeData(m.get()));
  long steps = 0;
  for (auto _ : state) {
    mj_step(m.get(), d.get());
    ++steps;
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_BareMjStep, er3, std::string("er3"));
BENCHMARK_CAPTURE(BM_BareMjStep, arm3, std::string("arm3"));

// One iteration = one whole run of `steps` steps (prepare excluded), its mjData included; the
// ratio is against a bare run of as many steps that makes its own mjData (bare_run_ns_per_step).
void BM_RunnerStep(benchmark::State& state, const std::string& scenario, const std::string& model,
                   const std::vector<std::string>& sets) {
  const double bare = BareStepNs(model);
  Scenario s =
      LoadScenario(kRoot + "/scenarios/" + scenario + ".json", sets, RegisteredStudyCatalog());
  double total_ns = 0;
  long steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    PreparedRun run = PrepareRun(s);
    state.ResumeTiming();
    const double t0 = CpuNs();
    RunOutput out = ExecuteRun(run);
    total_ns += CpuNs() - t0;
    steps += run.steps;
    benchmark::DoNotOptimize(out.record.data.data());
  }
  // The bare run of the same length: its own mj_makeData plus its steps.
  const double bare_run = bare + MakeDataNs(model) * state.iterations() / steps;
  state.counters["ns_per_step"] = total_ns / steps;
  state.counters["bare_ns_per_step"] = bare;
  state.counters["bare_run_ns_per_step"] = bare_run;
  state.counters["ratio_vs_bare"] = total_ns / steps / bare_run;
}
// er3_table2 without its variants (one run, 2 s), arm3: the SOFPD+S run of simulation 1.
// PD+ alone drops the observers, so it also sets report to "none": the observer_table2 study
// rejects a run without its linear and stsmo observers at load time.
BENCHMARK_CAPTURE(BM_RunnerStep, er3_table2, std::string("er3_table2"), std::string("er3"),
                  std::vector<std::string>{"duration=2"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RunnerStep, er3_pd_only, std::string("er3_table2"), std::string("er3"),
                  std::vector<std::string>{"duration=2", "observers=[]", "report=none"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RunnerStep, arm3_sofpd_s, std::string("arm3_sim1"), std::string("arm3"),
                  std::vector<std::string>{"duration=2", "variants=[{\"name\":\"x\",\"set\":{}}]"})
    ->Unit(benchmark::kMillisecond);

// One observer update on the ER3 along a moving measurement.
void BM_ObserverUpdate(benchmark::State& state, const std::string& kind) {
  Scenario s =
      LoadScenario(kRoot + "/scenarios/er3_table2.json", {"duration=2"}, RegisteredStudyCatalog());
  PluginSetup setup;
  setup.n = s.n;
  setup.dt = s.timestep;
  MjModelPtr m = LoadMjcf(s.model, "bench");
  setup.layout = ResolveArm(m.get(), "bench");
  setup.nominal = BuildNominal(NominalConfig{}, s);
  const auto catalog =
      PluginCatalog::WithLibraries(PluginCatalog::Builtins(), {ARMBENCH_BENCH_C_LINEAR}, {"bench"});
  const ObserverInfo* info = catalog->FindObserver(kind);
  auto obs = info->make(std::move(setup),
                        ParseParams(info->params(), nlohmann::json::object(), s.n, "bench", kind));
  Eigen::VectorXd q = Eigen::VectorXd::Constant(s.n, 0.3),
                  tau = Eigen::VectorXd::Constant(s.n, 5.0);
  obs->Reset(q);
  ObserverInput in;
  in.q_meas = &q;
  in.tau_applied = &tau;
  long k = 0;
  const double t0 = CpuNs();
  for (auto _ : state) {
    in.t = k * 1e-3;
    q.array() = 0.3 + 0.2 * std::sin(in.t);
    obs->Update(in);
    benchmark::DoNotOptimize(obs->TauHat().data());
    ++k;
  }
  const double ns = (CpuNs() - t0) / k;
  state.counters["ns_per_update"] = ns;
  state.counters["share_of_er3_table2_step"] = ns / FullStepNs();
  state.counters["ratio_vs_bare_step"] = ns / BareStepNs("er3");
}
BENCHMARK_CAPTURE(BM_ObserverUpdate, stsmo, std::string("stsmo"));
BENCHMARK_CAPTURE(BM_ObserverUpdate, linear, std::string("linear"));
BENCHMARK_CAPTURE(BM_ObserverUpdate, momentum, std::string("momentum"));
BENCHMARK_CAPTURE(BM_ObserverUpdate, c_linear_plugin, std::string("c_linear"));

// One full rigid-body evaluation of the ER3 at a new state (placement, M, factorisation, bias,
// M^-1 y: what a third-order observer needs per tick) by each backend, MuJoCo's stages and the
// serial-chain recursions (model/serial_chain_dynamics.h).
void BM_RigidBodyEvaluation(benchmark::State& state, RigidBodyBackend backend) {
  MjModelPtr full = LoadMjcf(ModelPath("er3"), "bench");
  StripToDynamics(full.get());
  RigidBodyEvaluator e(std::shared_ptr<const mjModel>(std::move(full)), backend);
  const int n = e.n();
  std::vector<double> q(n), qd(n, 0.4), y(n, 1.0), x(n);
  long k = 0;
  const double t0 = CpuNs();
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) q[i] = 0.3 + 1e-3 * ((k + i) % 97);
    e.AtPosition(q.data());
    e.EnsureFactor();
    e.AtVelocity(qd.data());
    e.EnsureBias();
    e.SolveM(y.data(), x.data());
    benchmark::DoNotOptimize(x.data());
    ++k;
  }
  const double ns = (CpuNs() - t0) / k;
  state.counters["ns_per_evaluation"] = ns;
  state.counters["ratio_vs_bare_step"] = ns / BareStepNs("er3");
}
BENCHMARK_CAPTURE(BM_RigidBodyEvaluation, mujoco, RigidBodyBackend::kMujoco);
BENCHMARK_CAPTURE(BM_RigidBodyEvaluation, serial_chain, RigidBodyBackend::kSerialChain);

}  // namespace
}  // namespace armbench

BENCHMARK_MAIN();
