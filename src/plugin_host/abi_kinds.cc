// SPDX-License-Identifier: MIT
#include "plugin_host/abi_kinds.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

namespace armbench {
namespace {

// armbench_param_spec -> ParamSpec: the same validation, messages and `armbench list` lines.
std::vector<ParamSpec> SpecsOf(const armbench_param_spec* specs, int count) {
  std::vector<ParamSpec> out;
  for (int i = 0; i < count; ++i) {
    const armbench_param_spec& p = specs[i];
    ParamSpec s;
    s.name = p.name;
    s.meaning = p.meaning ? p.meaning : "";
    s.rule = static_cast<ParamRule>(p.rule);
    switch (p.kind) {
      case ARMBENCH_PARAM_NUMBER:
        s.kind = ParamKind::kNumber;
        break;
      case ARMBENCH_PARAM_VECTOR:
        s.kind = ParamKind::kVector;
        break;
      case ARMBENCH_PARAM_BOOL:
        s.kind = ParamKind::kBool;
        break;
      default:
        s.kind = ParamKind::kString;
        break;
    }
    if (!p.required) {
      if (s.kind == ParamKind::kBool)
        s.default_value = p.default_number != 0;
      else if (s.kind == ParamKind::kString)
        s.default_value = p.default_string ? p.default_string : "";
      else
        s.default_value = p.default_number;
    }
    if (p.has_max) s.max = p.max;
    if (p.choices)
      for (const char* const* c = p.choices; *c; ++c) s.choices.push_back(*c);
    out.push_back(std::move(s));
  }
  return out;
}

// The host side of armbench_dynamics: the plugin's NominalDynamics behind C function pointers.
// Every call maps the plugin's arrays without copying; nothing allocates.
struct NominalBridge {
  std::unique_ptr<NominalDynamics> nominal;
  Eigen::MatrixXd M;  // FreeAcceleration's M output, copied to the plugin's array

  static NominalBridge& Of(armbench_nominal* self) {
    return *reinterpret_cast<NominalBridge*>(self);
  }
  int n() const { return nominal->n(); }
  Eigen::Map<const Eigen::VectorXd> In(const double* v) const { return {v, n()}; }
  Eigen::Map<Eigen::VectorXd> Out(double* v) const { return {v, n()}; }

  armbench_dynamics Api() {
    armbench_dynamics d;
    d.self = reinterpret_cast<armbench_nominal*>(this);
    d.mass_matrix = [](armbench_nominal* s, const double* q, double* M) {
      NominalBridge& b = Of(s);
      b.nominal->MassMatrix(b.In(q), Eigen::Map<Eigen::MatrixXd>(M, b.n(), b.n()));
    };
    d.solve_mass = [](armbench_nominal* s, const double* q, const double* y, double* x) {
      NominalBridge& b = Of(s);
      b.nominal->SolveMass(b.In(q), b.In(y), b.Out(x));
    };
    d.bias = [](armbench_nominal* s, const double* q, const double* qd, double* out) {
      NominalBridge& b = Of(s);
      b.nominal->Bias(b.In(q), b.In(qd), b.Out(out));
    };
    d.gravity = [](armbench_nominal* s, const double* q, double* out) {
      NominalBridge& b = Of(s);
      b.nominal->Gravity(b.In(q), b.Out(out));
    };
    d.friction = [](armbench_nominal* s, const double* qd, double* out) {
      NominalBridge& b = Of(s);
      b.nominal->Friction(b.In(qd), b.Out(out));
    };
    d.free_acceleration = [](armbench_nominal* s, const double* q, const double* qd, double* acc,
                             double* M) {
      NominalBridge& b = Of(s);
      b.nominal->FreeAcceleration(b.In(q), b.In(qd), b.Out(acc), M ? &b.M : nullptr);
      if (M) Eigen::Map<Eigen::MatrixXd>(M, b.n(), b.n()) = b.M;
    };
    return d;
  }
};

// One plugin object of either family: its setup (layout, parameter values, dynamics) and its
// create / destroy calls.
template <class Kind>
class PluginObject {
 public:
  PluginObject(std::shared_ptr<const PluginLibrary> library, const Kind* kind, PluginSetup setup,
               const ParamValues& values)
      : library_(std::move(library)), kind_(kind), layout_(std::move(setup.layout)) {
    bridge_.nominal = std::move(setup.nominal);
    ARMBENCH_DEMAND(bridge_.nominal && bridge_.nominal->n() == setup.n);
    bridge_.M.setZero(setup.n, setup.n);
    std::vector<const char*> names;
    for (const std::string& name : layout_.joint_names) names.push_back(name.c_str());
    std::vector<armbench_param_value> params;
    for (int i = 0; i < kind->param_count; ++i) {
      const armbench_param_spec& p = kind->params[i];
      armbench_param_value v{0, nullptr, nullptr};
      if (p.kind == ARMBENCH_PARAM_NUMBER) v.number = values.Number(p.name);
      if (p.kind == ARMBENCH_PARAM_BOOL) v.number = values.Bool(p.name) ? 1 : 0;
      if (p.kind == ARMBENCH_PARAM_VECTOR) v.vector = values.Vector(p.name).data();
      if (p.kind == ARMBENCH_PARAM_STRING) v.string = values.String(p.name).c_str();
      params.push_back(v);
    }
    char error[512] = "";
    armbench_setup s;
    s.n = setup.n;
    s.dt = setup.dt;
    s.joint_names = names.data();
    s.tau_max = layout_.tau_max.data();
    s.params = params.data();
    s.param_count = kind->param_count;
    s.dynamics = bridge_.Api();
    s.error = error;
    s.error_size = sizeof(error);
    self_ = library_->create ? library_->create(kind, &s) : kind->create(&s);
    if (!self_) {
      error[sizeof(error) - 1] = '\0';
      throw InputError(std::string(kind->kind) + " (plugin " + library_->path +
                       "): " + (error[0] ? error : "create() failed without saying why"));
    }
  }
  ~PluginObject() { kind_->destroy(self_); }
  PluginObject(const PluginObject&) = delete;
  PluginObject& operator=(const PluginObject&) = delete;

  void* self() const { return self_; }
  const Kind* kind() const { return kind_; }

 private:
  std::shared_ptr<const PluginLibrary> library_;
  const Kind* kind_;
  ArmLayout layout_;
  NominalBridge bridge_;
  void* self_ = nullptr;
};

bool AllFinite(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

class AbiObserver final : public Observer {
 public:
  AbiObserver(std::shared_ptr<const PluginLibrary> library, const armbench_observer_kind* kind,
              PluginSetup setup, const ParamValues& values)
      : tau_hat_(Eigen::VectorXd::Zero(setup.n)),
        qd_hat_(Eigen::VectorXd::Zero(setup.n)),
        object_(std::move(library), kind, std::move(setup), values) {}
  void Reset(const Eigen::VectorXd& q_meas0) override {
    tau_hat_.setZero();
    qd_hat_.setZero();
    object_.kind()->reset(object_.self(), q_meas0.data());
  }
  UpdateStatus Update(const ObserverInput& in) override {
    const armbench_observer_input c{in.t, in.q_meas->data(), in.tau_applied->data()};
    const char* why = object_.kind()->update(object_.self(), &c, tau_hat_.data(), qd_hat_.data());
    if (why) return UpdateStatus::Failed(why);
    if (!AllFinite(tau_hat_) || !AllFinite(qd_hat_))
      return UpdateStatus::Failed("non-finite tau_hat or qd_hat from the plugin");
    return UpdateStatus::Ok();
  }
  const Eigen::VectorXd& TauHat() const override { return tau_hat_; }
  const Eigen::VectorXd& QdHat() const override { return qd_hat_; }

 private:
  Eigen::VectorXd tau_hat_, qd_hat_;  // before object_: sized from setup before it moves
  PluginObject<armbench_observer_kind> object_;
};

class AbiController final : public Controller {
 public:
  AbiController(std::shared_ptr<const PluginLibrary> library, const armbench_controller_kind* kind,
                PluginSetup setup, const ParamValues& values)
      : object_(std::move(library), kind, std::move(setup), values) {}
  void Reset(const Eigen::VectorXd& q_meas0) override {
    object_.kind()->reset(object_.self(), q_meas0.data());
  }
  UpdateStatus Update(const ControlInput& in, Eigen::Ref<Eigen::VectorXd> tau) override {
    const armbench_control_input c{in.t, in.q_meas->data(), in.q_ref->data(), in.qd_ref->data(),
                                   in.qdd_ref->data()};
    const char* why = object_.kind()->update(object_.self(), &c, tau.data());
    if (why) return UpdateStatus::Failed(why);
    for (Eigen::Index i = 0; i < tau.size(); ++i)
      if (!std::isfinite(tau[i])) return UpdateStatus::Failed("non-finite torque from the plugin");
    return UpdateStatus::Ok();
  }

 private:
  PluginObject<armbench_controller_kind> object_;
};

}  // namespace

ObserverInfo ObserverKindInfo(std::shared_ptr<const PluginLibrary> library,
                              const armbench_observer_kind* kind) {
  std::vector<ParamSpec> specs = SpecsOf(kind->params, kind->param_count);
  return {
      kind->kind, kind->summary ? kind->summary : "", [specs] { return specs; },
      [library, kind](PluginSetup setup, const ParamValues& values) -> std::unique_ptr<Observer> {
        return std::make_unique<AbiObserver>(library, kind, std::move(setup), values);
      }};
}

ControllerInfo ControllerKindInfo(std::shared_ptr<const PluginLibrary> library,
                                  const armbench_controller_kind* kind) {
  std::vector<ParamSpec> specs = SpecsOf(kind->params, kind->param_count);
  return {
      kind->kind, kind->summary ? kind->summary : "", [specs] { return specs; },
      [library, kind](PluginSetup setup, const ParamValues& values) -> std::unique_ptr<Controller> {
        return std::make_unique<AbiController>(library, kind, std::move(setup), values);
      }};
}

}  // namespace armbench
