// SPDX-License-Identifier: MIT
#include "runner/runner.h"

#include <cmath>
#include <cstring>

#include "core/error.h"
#include "disturbances/obstacle_model.h"
#include "model/friction.h"
#include "plugin_host/catalog.h"
#include "runner/control_trampoline.h"
#include "runner/encoder_model.h"
#include "runner/initial_perturbation.h"
#include "runner/reusable_data.h"

namespace armbench {
namespace {

// The scenario's model cache; a Scenario built by hand (tests) gets one of its own.
std::shared_ptr<ModelCache> ModelsOf(const Scenario& s) {
  return s.models ? s.models : std::make_shared<ModelCache>();
}

// The entry of an EvaluatorCache a plugin's nominal model uses.
EvaluatorCache::key_type EvaluatorKey(const NominalConfig& c, const Scenario& s) {
  return {c.model.empty() ? s.model : c.model, c.mass_scale, c.armature_scale};
}

}  // namespace

std::unique_ptr<NominalDynamics> BuildNominal(const NominalConfig& c, const Scenario& s) {
  EvaluatorCache private_cache;
  return BuildNominal(c, s, private_cache);
}

std::unique_ptr<NominalDynamics> BuildNominal(const NominalConfig& c, const Scenario& s,
                                              EvaluatorCache& cache) {
  const auto key = EvaluatorKey(c, s);
  const std::string& path = std::get<0>(key);
  std::shared_ptr<RigidBodyEvaluator>& rigid_body = cache[key];
  if (!rigid_body) {
    ModelVariant variant;
    variant.mass_scale = c.mass_scale;
    variant.armature_scale = c.armature_scale;
    variant.dynamics_only = true;
    std::shared_ptr<const mjModel> model =
        ModelsOf(s)->Get(path, s.file + ": nominal model", variant);
    rigid_body = std::make_shared<RigidBodyEvaluator>(model, PreferredBackend(model.get()));
  }
  FrictionParams f = (c.friction ? *c.friction : s.friction).Scaled(c.friction_scale);
  return std::make_unique<NominalDynamics>(rigid_body, std::move(f));
}

namespace {

PluginSetup MakeSetup(const PreparedRun& run, const NominalConfig& nominal,
                      EvaluatorCache& evaluators) {
  PluginSetup setup;
  setup.n = run.layout.n;
  setup.dt = run.scenario.timestep * run.scenario.control_period_steps;
  setup.layout = run.layout;
  setup.nominal = BuildNominal(nominal, run.scenario, evaluators);
  return setup;
}

// Builds a plugin, turning load-time errors of its factory into the scenario's error line.
template <class Info>
auto MakePlugin(const Info* info, PluginSetup setup, const PluginConfig& c, const Scenario& s,
                const std::string& path) {
  ParamValues v = ParseParams(info->params(), c.params, s.n, s.file, path);
  try {
    return info->make(std::move(setup), v);
  } catch (const InputError& e) {
    throw InputError(s.file + ": " + path + ": " + e.what());
  }
}

}  // namespace

namespace {

bool HasObstacles(const Scenario& s) {
  for (const auto& d : s.disturbances)
    if (d.kind == DisturbanceKind::kObstacle) return true;
  return false;
}

}  // namespace

namespace {

// `evaluators`: the rigid-body evaluators to reuse and add to (a worker's, across its runs, or
// this run's own).
PreparedRun Prepare(const Scenario& s, EvaluatorCache& evaluators) {
  PreparedRun run;
  run.scenario = s;
  run.scenario.models = ModelsOf(s);
  ModelCache& models = *run.scenario.models;
  if (HasObstacles(s)) {  // the MJCF with the obstacles' geoms, compiled for this run
    MjModelPtr m = LoadPlantModel(s);
    run.layout = ResolveArm(m.get(), s.file + ": model");
    m->opt.timestep = s.timestep;
    m->opt.integrator = s.integrator == "implicit" ? mjINT_IMPLICIT : mjINT_EULER;
    if (s.torque_limit == "ignore")
      for (int a = 0; a < m->nu; ++a) m->actuator_ctrllimited[a] = m->actuator_forcelimited[a] = 0;
    run.model = std::shared_ptr<const mjModel>(std::move(m));
  } else {
    // The layout as the MJCF declares it (tau_max even when the limits are ignored).
    run.layout = ResolveArm(models.Get(s.model, s.file + ": model").get(), s.file + ": model");
    ModelVariant plant;
    plant.timestep = s.timestep;
    plant.integrator = s.integrator == "implicit" ? mjINT_IMPLICIT : mjINT_EULER;
    plant.ignore_limits = s.torque_limit == "ignore";
    plant.skip_impossible_contacts = true;  // results bit for bit the same (contact_free.h)
    run.model = models.Get(s.model, s.file + ": model", plant);
  }
  const ReferenceInfo* rinfo = FindReference(s.reference.kind);
  ARMBENCH_DEMAND(rinfo);
  run.reference =
      rinfo->make(MakeReferenceSetup(run.model.get(), run.layout, s.timestep * s.control_period_steps),
                  ParseParams(rinfo->params(), s.reference.params, s.n, s.file, "reference"));
  if (!s.disturbances.empty()) {
    run.disturbances = DisturbanceSet::Build(s, run.model.get());
    Eigen::VectorXd q0 = s.q0, qd(s.n), qdd(s.n);
    if (s.start_on_reference) run.reference->Evaluate(0, q0, qd, qdd);
    CheckObstaclesClear(s, run.model.get(), q0);
  }
  const std::shared_ptr<const PluginCatalog> plugins =
      s.plugins ? s.plugins : PluginCatalog::Builtins();
  const ControllerInfo* cinfo = plugins->FindController(s.controller.kind);
  ARMBENCH_DEMAND(cinfo);
  run.controller = MakePlugin(cinfo, MakeSetup(run, s.controller.nominal, evaluators), s.controller,
                              s, "controller");
  std::vector<std::string> ids;
  for (size_t i = 0; i < s.observers.size(); ++i) {
    const ObserverInfo* oinfo = plugins->FindObserver(s.observers[i].kind);
    ARMBENCH_DEMAND(oinfo);
    run.observers.push_back(MakePlugin(oinfo, MakeSetup(run, s.observers[i].nominal, evaluators),
                                       s.observers[i], s, "observers[" + std::to_string(i) + "]"));
    ids.push_back(s.observers[i].id);
  }
  EvaluatorCache used;  // this run's, in the cache's order
  const auto use = [&](const NominalConfig& c) {
    used[EvaluatorKey(c, s)] = evaluators[EvaluatorKey(c, s)];
  };
  use(s.controller.nominal);
  for (const auto& o : s.observers) use(o.nominal);
  for (auto& [key, evaluator] : used) run.evaluators.push_back(evaluator);
  run.record_layout =
      RecordLayout::Make(s.n, ids, run.controller->SignalNames(), !s.disturbances.empty());
  run.steps = s.steps;
  return run;
}

}  // namespace

PreparedRun PrepareRun(const Scenario& s) {
  EvaluatorCache own;
  return Prepare(s, own);
}

PreparedRun PrepareRun(const Scenario& s, EvaluatorCache& evaluators) {
  return Prepare(s, evaluators);
}

namespace {

// Past these an observer's estimate is no estimate of the arm's torque or velocity: the
// observer has diverged (RunContext stops updating it and writes NaN into its columns from that
// row on; metrics.json's observers.<id>.diverged_at_s). 100 times the drive's torque limit
// (1e6 N m on a joint without one) and 1000 rad/s, orders of magnitude past any estimate of
// the studies (tens of N m, a few rad/s) and far below where doubles overflow.
constexpr double kDivergedTorqueFactor = 100;
constexpr double kDivergedTorqueWithoutLimit = 1e6;
constexpr double kDivergedVelocity = 1e3;

// Per-run state driven by the control trampoline. Everything is sized in the constructor.
class RunContext final : public ControlHook {
 public:
  RunContext(PreparedRun& run, mjData* d, Record& record, bool keep_record)
      : run_(run),
        s_(run.scenario),
        d_(d),
        record_(record),
        keep_record_(keep_record),
        L_(record.layout),
        n_(run.layout.n),
        encoder_(s_.noise_std, s_.resolution, s_.seed) {
    q_meas_.setZero(n_);
    q_ref_.setZero(n_);
    qd_ref_.setZero(n_);
    qdd_ref_.setZero(n_);
    tau_cmd_.setZero(n_);
    tau_applied_.setZero(n_);
    friction_.setZero(n_);
    qd_.setZero(n_);
    ext_applied_.setZero(n_);
    ext_.setZero(n_);
    for (int w = 0; w < mjNWARNING; ++w) warnings_[w] = d->warning[w].number;
    if (!keep_record_) scratch_.assign(L_.cols, 0.0);
    diverged_.assign(run.observers.size(), false);
    observer_of_column_.assign(L_.cols, -1);
    for (size_t i = 0; i < run.observers.size(); ++i)
      for (int c : {L_.tau_hat[i], L_.qd_hat[i], external_ ? L_.tau_ext_hat[i] : -1})
        for (int j = 0; c >= 0 && j < n_; ++j) observer_of_column_[c + j] = static_cast<int>(i);
    torque_bound_.resize(n_);
    for (int j = 0; j < n_; ++j)
      torque_bound_[j] = std::isfinite(run.layout.tau_max[j])
                             ? kDivergedTorqueFactor * run.layout.tau_max[j]
                             : kDivergedTorqueWithoutLimit;
  }

  void Start() {
    encoder_.Measure(d_->qpos, q_meas_);
    run_.controller->Reset(q_meas_);
    for (auto& o : run_.observers) o->Reset(q_meas_);
  }

  void BeginStep(long k) {
    step_ = k;
    row_ = keep_record_ ? record_.Row(k) : scratch_.data();
  }
  // The row of the current step (complete after EndStep).
  const double* Row() const { return row_; }

  // Called by MuJoCo inside every mj_forward; ticks once per control period, counted in steps.
  void OnControl(const mjModel* m, mjData* d) override {
    if (step_ != last_seen_step_) {
      last_seen_step_ = step_;
      double* row = row_;
      // Time of step k as k h (MuJoCo's d->time accumulates rounding over a long run).
      const double t = step_ * s_.timestep;
      row[L_.t] = t;
      std::memcpy(row + L_.q, d->qpos, n_ * sizeof(double));
      std::memcpy(row + L_.qd, d->qvel, n_ * sizeof(double));
      if (step_ % s_.control_period_steps == 0) Tick(t);
    }
    // Sample-and-hold command and the plant's friction, eq. (2), re-applied at every call so an
    // extra mj_forward between steps sees exactly the same inputs.
    for (int j = 0; j < n_; ++j) d->ctrl[run_.layout.actuator_of_joint[j]] = tau_cmd_[j];
    for (int j = 0; j < n_; ++j) qd_[j] = d->qvel[j];
    FrictionTorque(s_.friction, qd_, friction_);
    for (int j = 0; j < n_; ++j) d->qfrc_applied[j] = -friction_[j];
    if (external_) run_.disturbances.Apply(step_ * s_.timestep, m, d, ext_applied_.data());
  }

  // After mj_step: record the torque actually applied over the step and check for divergence.
  // Returns false (with `why`) when the run failed.
  bool EndStep(std::string* why) {
    if (failure_) {  // a plugin's Update() said it cannot go on: stop at this step
      *why = FailedPlugin() + ": " + failure_;
      return false;
    }
    double* row = row_;
    if (external_) RecordExternalTorque(row);  // before tau_applied_ moves on to this step
    for (int j = 0; j < n_; ++j) tau_applied_[j] = d_->qfrc_actuator[j];
    std::memcpy(row + L_.q_meas, q_meas_.data(), n_ * sizeof(double));
    std::memcpy(row + L_.tau, tau_applied_.data(), n_ * sizeof(double));
    std::memcpy(row + L_.ref, q_ref_.data(), n_ * sizeof(double));
    std::memcpy(row + L_.tau_cmd, tau_cmd_.data(), n_ * sizeof(double));
    for (int j = 0; j < n_; ++j) row[L_.e + j] = row[L_.q + j] - q_ref_[j];
    for (size_t i = 0; i < run_.observers.size(); ++i) {
      std::memcpy(row + L_.tau_hat[i], run_.observers[i]->TauHat().data(), n_ * sizeof(double));
      std::memcpy(row + L_.qd_hat[i], run_.observers[i]->QdHat().data(), n_ * sizeof(double));
    }
    for (size_t k = 0; k < L_.signal.size(); ++k)
      std::memcpy(row + L_.signal[k], run_.controller->Signal(static_cast<int>(k)).data(),
                  n_ * sizeof(double));
    MarkDivergedObservers(row);
    for (int w = 0; w < mjNWARNING; ++w) {
      if (d_->warning[w].number != warnings_[w]) {
        *why = std::string("MuJoCo warning: ") + mju_warningText(w, d_->warning[w].lastinfo) +
               " (MuJoCo resets a diverged state; the run is stopped instead)";
        return false;
      }
    }
    for (int c = 0; c < L_.cols; ++c) {
      if (!std::isfinite(row[c]) && observer_of_column_[c] < 0) {
        *why = "non-finite value in " + L_.names[c];
        return false;
      }
    }
    for (int j = 0; j < n_; ++j) {
      if (!std::isfinite(d_->qpos[j]) || !std::isfinite(d_->qvel[j])) {
        *why = "non-finite plant state";
        return false;
      }
    }
    return true;
  }

 private:
  // Ground truth tau_ext over this step (applied part + contact part of qfrc_constraint) and
  // each observer's external-torque estimate: its residual, or tau_hat minus the torque applied
  // over the last period (tau_applied_ still holds it), the same lag as the Table 2 scoring.
  void RecordExternalTorque(double* row) {
    ext_ = ext_applied_;
    const bool contact = run_.disturbances.AddContactTorque(run_.model.get(), d_, ext_.data());
    std::memcpy(row + L_.tau_ext, ext_.data(), n_ * sizeof(double));
    row[L_.contact] = contact ? 1.0 : 0.0;
    for (size_t i = 0; i < run_.observers.size(); ++i) {
      const Observer& o = *run_.observers[i];
      double* out = row + L_.tau_ext_hat[i];
      if (const Eigen::VectorXd* r = o.ExternalTorqueResidual())
        std::memcpy(out, r->data(), n_ * sizeof(double));
      else
        for (int j = 0; j < n_; ++j) out[j] = o.TauHat()[j] - tau_applied_[j];
    }
  }

  // An observer whose estimate is not finite or past the bound has diverged: from this row on
  // its columns are NaN (metrics, tables and pages then show "diverged at t", never a number),
  // it is no longer updated, and the run and the other observers go on.
  void MarkDivergedObservers(double* row) {
    for (size_t i = 0; i < run_.observers.size(); ++i) {
      if (!diverged_[i]) {
        const double* tau_hat = row + L_.tau_hat[i];
        const double* qd_hat = row + L_.qd_hat[i];
        bool ok = true;
        for (int j = 0; j < n_; ++j)
          ok = ok && std::fabs(tau_hat[j]) <= torque_bound_[j] &&
               std::fabs(qd_hat[j]) <= kDivergedVelocity;
        if (external_)
          for (int j = 0; j < n_; ++j) ok = ok && std::isfinite(row[L_.tau_ext_hat[i] + j]);
        diverged_[i] = !ok;
      }
      if (!diverged_[i]) continue;
      for (int c : {L_.tau_hat[i], L_.qd_hat[i], external_ ? L_.tau_ext_hat[i] : -1})
        for (int j = 0; c >= 0 && j < n_; ++j) row[c + j] = std::nan("");
    }
  }

  void Tick(double t) {
    encoder_.Measure(d_->qpos, q_meas_);
    run_.reference->Evaluate(t, q_ref_, qd_ref_, qdd_ref_);
    ControlInput cin;
    cin.t = t;
    cin.q_meas = &q_meas_;
    cin.q_ref = &q_ref_;
    cin.qd_ref = &qd_ref_;
    cin.qdd_ref = &qdd_ref_;
    ObserverInput oin;
    oin.t = t;
    oin.q_meas = &q_meas_;
    oin.tau_applied = &tau_applied_;  // what the drive delivered over the last period
    for (size_t i = 0; i < run_.observers.size(); ++i) {
      if (diverged_[i]) continue;  // its state is meaningless (and may be Inf or NaN)
      const UpdateStatus status = run_.observers[i]->Update(oin);
      if (!status.ok() && !failure_)
        failure_ = status.why(), failed_observer_ = static_cast<int>(i);
    }
    const UpdateStatus status = run_.controller->Update(cin, tau_cmd_);
    if (!status.ok() && !failure_) failure_ = status.why(), failed_observer_ = -1;
  }

  // The plugin that failed this step, as the message names it ("controller sofpd_s",
  // "observer stsmo"); only called on the failure path.
  std::string FailedPlugin() const {
    if (failed_observer_ < 0) return "controller " + s_.controller.kind;
    return "observer " + s_.observers[failed_observer_].id;
  }

  PreparedRun& run_;
  const Scenario& s_;
  mjData* d_;
  Record& record_;
  const bool keep_record_;
  std::vector<double> scratch_;  // the one row of a run that keeps no record
  double* row_ = nullptr;        // the current step's row
  const RecordLayout& L_;
  const int n_;
  EncoderModel encoder_;
  long step_ = 0, last_seen_step_ = -1;
  Eigen::VectorXd q_meas_, q_ref_, qd_ref_, qdd_ref_, tau_cmd_, tau_applied_, friction_, qd_;
  const bool external_ = L_.tau_ext >= 0;  // the run has disturbances
  Eigen::VectorXd ext_applied_, ext_;      // applied part / total of the ground truth tau_ext
  int warnings_[mjNWARNING];
  std::vector<bool> diverged_;           // per observer
  std::vector<int> observer_of_column_;  // the observer a record column belongs to, or -1
  Eigen::VectorXd torque_bound_;         // |tau_hat_j| beyond it = diverged [N m]
  const char* failure_ = nullptr;        // UpdateStatus::why() of the first plugin that failed
  int failed_observer_ = -1;             // its observer index; -1 = the controller
};

}  // namespace

namespace {

// `reused`: the worker's plant mjData; null: a fresh one for this run.
RunOutput Execute(PreparedRun& run, const ExecuteOptions& options, ReusableData* reused) {
  const Scenario& s = run.scenario;
  const mjModel* m = run.model.get();
  MjDataPtr own;
  if (!reused) own.reset(mj_makeData(m));
  mjData* d = reused ? reused->Reset(run.model) : own.get();
  if (s.start_on_reference) {
    Eigen::VectorXd q(s.n), qd(s.n), qdd(s.n);
    run.reference->Evaluate(0, q, qd, qdd);
    for (int j = 0; j < s.n; ++j) d->qpos[j] = q[j], d->qvel[j] = qd[j];
  } else {
    for (int j = 0; j < s.n; ++j) d->qpos[j] = s.q0[j], d->qvel[j] = s.qd0[j];
  }
  PerturbInitialAngles(s, d->qpos);  // initial.perturbation; nothing at its default 0
  RunOutput out;
  out.record.layout = run.record_layout;
  if (options.keep_record) {
    CheckRecordFits(s, run.record_layout.cols);  // InputError before the first step
    out.record.rows = run.steps;
    out.record.data.assign(static_cast<size_t>(run.steps) * run.record_layout.cols, 0.0);
  }

  RunContext ctx(run, d, out.record, options.keep_record);
  ActiveControlScope scope(&ctx);
  ctx.Start();
  std::string why;
  for (long k = 0; k < run.steps; ++k) {
    ctx.BeginStep(k);
    mj_step(m, d);
    if (!ctx.EndStep(&why)) {
      char t[32];
      std::snprintf(t, sizeof(t), "%.3f", k * s.timestep);
      throw RunFailed(s.file + ": run failed at t = " + t + " s: " + why);
    }
    for (RowAccumulator* a : options.accumulators) a->Add(k, ctx.Row());
    if (options.between_steps) options.between_steps(m, d);
  }
  return out;
}

}  // namespace

RunOutput ExecuteRun(PreparedRun& run, const ExecuteOptions& options) {
  return Execute(run, options, nullptr);
}

RunOutput ExecuteRun(PreparedRun& run, const ExecuteOptions& options, ReusableData& data) {
  return Execute(run, options, &data);
}

RunOutput ExecuteRun(PreparedRun& run, const BetweenSteps& between_steps) {
  ExecuteOptions options;
  options.between_steps = between_steps;
  return ExecuteRun(run, options);
}

}  // namespace armbench
