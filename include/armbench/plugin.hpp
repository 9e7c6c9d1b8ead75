// SPDX-License-Identifier: MIT
// A thin, header-only C++17 layer over the C ABI of armbench/plugin.h, so that a C++ plugin is
// as short as a built-in: a class with a kind name, a parameter list, a constructor, Reset and
// Update, and one line naming the classes of the library:
//
//   struct MyPd {
//     static constexpr const char* kKind = "my_pd";
//     static constexpr const char* kSummary = "PD with gravity compensation";
//     static std::vector<armbench::sdk::Param> Params() {
//       return {armbench::sdk::Vector("kp", 100, ARMBENCH_RULE_POSITIVE, "P gain [N m/rad]")};
//     }
//     explicit MyPd(const armbench::sdk::Setup& s);        // throw std::invalid_argument on
//     void Reset(const double* q_meas0);                    //   bad input: exit 2, one line
//     const char* Update(const armbench_control_input& in, double* tau);  // nullptr = ok
//   };
//   ARMBENCH_PLUGIN("1.0", armbench::sdk::Observers<>, armbench::sdk::Controllers<MyPd>)
//
// An observer class has Update(const armbench_observer_input&, double* tau_hat, double* qd_hat)
// instead. Update must not allocate or throw (it runs once per control tick).
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "armbench/plugin.h"

namespace armbench {
namespace sdk {

// One declared parameter (owns its strings; the library keeps the list for its whole life).
struct Param {
  std::string name;
  int kind = ARMBENCH_PARAM_NUMBER;
  int rule = ARMBENCH_RULE_ANY;
  bool required = false;
  double default_number = 0;
  std::string default_string;
  std::string meaning;
};

inline Param Number(std::string name, double value, int rule, std::string meaning) {
  return {std::move(name), ARMBENCH_PARAM_NUMBER, rule, false, value, "", std::move(meaning)};
}
// A per-joint vector whose default fills every joint.
inline Param Vector(std::string name, double fill, int rule, std::string meaning) {
  return {std::move(name), ARMBENCH_PARAM_VECTOR, rule, false, fill, "", std::move(meaning)};
}
inline Param Bool(std::string name, bool value, std::string meaning) {
  return {std::move(name),   ARMBENCH_PARAM_BOOL, ARMBENCH_RULE_ANY, false, value ? 1.0 : 0.0, "",
          std::move(meaning)};
}
inline Param String(std::string name, std::string value, std::string meaning) {
  return {std::move(name),  ARMBENCH_PARAM_STRING, ARMBENCH_RULE_ANY, false, 0,
          std::move(value), std::move(meaning)};
}

// The plugin's nominal dynamics (armbench_dynamics), allocation-free.
class Dynamics {
 public:
  explicit Dynamics(const armbench_dynamics& d) : d_(d) {}
  void MassMatrix(const double* q, double* M) const { d_.mass_matrix(d_.self, q, M); }
  void SolveMass(const double* q, const double* y, double* x) const {
    d_.solve_mass(d_.self, q, y, x);
  }
  void Bias(const double* q, const double* qd, double* out) const { d_.bias(d_.self, q, qd, out); }
  void Gravity(const double* q, double* out) const { d_.gravity(d_.self, q, out); }
  void Friction(const double* qd, double* out) const { d_.friction(d_.self, qd, out); }
  void FreeAcceleration(const double* q, const double* qd, double* acc, double* M = nullptr) const {
    d_.free_acceleration(d_.self, q, qd, acc, M);
  }

 private:
  armbench_dynamics d_;
};

// What a constructor gets: sizes, layout, validated parameters by name, dynamics.
class Setup {
 public:
  Setup(const armbench_setup& s, const std::vector<Param>& declared)
      : s_(s), declared_(declared), dynamics_(s.dynamics) {}
  int n() const { return s_.n; }
  double dt() const { return s_.dt; }
  const char* JointName(int i) const { return s_.joint_names[i]; }
  double TauMax(int i) const { return s_.tau_max[i]; }
  const Dynamics& dynamics() const { return dynamics_; }
  double Number(const std::string& name) const { return Value(name).number; }
  bool Bool(const std::string& name) const { return Value(name).number != 0; }
  std::string String(const std::string& name) const { return Value(name).string; }
  std::vector<double> Vector(const std::string& name) const {
    const double* v = Value(name).vector;
    return std::vector<double>(v, v + s_.n);
  }

 private:
  const armbench_param_value& Value(const std::string& name) const {
    for (size_t i = 0; i < declared_.size(); ++i)
      if (declared_[i].name == name) return s_.params[i];
    throw std::invalid_argument("parameter '" + name + "' was not declared in Params()");
  }
  const armbench_setup& s_;
  const std::vector<Param>& declared_;
  Dynamics dynamics_;
};

template <class... T>
struct Observers {};
template <class... T>
struct Controllers {};

namespace detail {

// The declared parameters of T, kept in static storage with their C views.
template <class T>
struct ParamTable {
  std::vector<Param> params = T::Params();
  std::vector<armbench_param_spec> specs;
  ParamTable() {
    for (const Param& p : params) {
      armbench_param_spec s;
      std::memset(&s, 0, sizeof(s));
      s.name = p.name.c_str();
      s.kind = p.kind;
      s.rule = p.rule;
      s.required = p.required ? 1 : 0;
      s.default_number = p.default_number;
      s.default_string = p.default_string.c_str();
      s.meaning = p.meaning.c_str();
      specs.push_back(s);
    }
  }
  static const ParamTable& Get() {
    static const ParamTable table;
    return table;
  }
};

template <class T>
void* Create(const armbench_setup* setup) {
  try {
    return new T(Setup(*setup, ParamTable<T>::Get().params));
  } catch (const std::exception& e) {
    std::snprintf(setup->error, setup->error_size, "%s", e.what());
  } catch (...) {
    std::snprintf(setup->error, setup->error_size, "constructor threw");
  }
  return nullptr;
}

template <class T>
void Destroy(void* self) {
  delete static_cast<T*>(self);
}

template <class T>
void Reset(void* self, const double* q_meas0) {
  static_cast<T*>(self)->Reset(q_meas0);
}

template <class T>
const char* UpdateObserver(void* self, const armbench_observer_input* in, double* tau_hat,
                           double* qd_hat) {
  return static_cast<T*>(self)->Update(*in, tau_hat, qd_hat);
}

template <class T>
const char* UpdateController(void* self, const armbench_control_input* in, double* tau) {
  return static_cast<T*>(self)->Update(*in, tau);
}

template <class T>
armbench_observer_kind ObserverKind() {
  const ParamTable<T>& t = ParamTable<T>::Get();
  return {T::kKind,   T::kSummary, t.specs.data(), static_cast<int>(t.specs.size()),
          &Create<T>, &Destroy<T>, &Reset<T>,      &UpdateObserver<T>};
}

template <class T>
armbench_controller_kind ControllerKind() {
  const ParamTable<T>& t = ParamTable<T>::Get();
  return {T::kKind,   T::kSummary, t.specs.data(), static_cast<int>(t.specs.size()),
          &Create<T>, &Destroy<T>, &Reset<T>,      &UpdateController<T>};
}

template <class O, class C>
struct Library;

template <class... O, class... C>
struct Library<Observers<O...>, Controllers<C...>> {
  static const armbench_plugin* Describe(const char* version) {
    static const std::array<armbench_observer_kind, sizeof...(O)> observers = {
        ObserverKind<O>()...};
    static const std::array<armbench_controller_kind, sizeof...(C)> controllers = {
        ControllerKind<C>()...};
    static const armbench_plugin plugin = {ARMBENCH_PLUGIN_ABI_VERSION,
                                           version,
                                           observers.data(),
                                           static_cast<int>(observers.size()),
                                           controllers.data(),
                                           static_cast<int>(controllers.size())};
    return &plugin;
  }
};

}  // namespace detail
}  // namespace sdk
}  // namespace armbench

// The library's entry point: its version string, then Observers<...> and Controllers<...>.
#define ARMBENCH_PLUGIN(version, observers, controllers)                                 \
  extern "C" ARMBENCH_PLUGIN_EXPORT const armbench_plugin* armbench_plugin_entry(void) { \
    return ::armbench::sdk::detail::Library<observers, controllers>::Describe(version);  \
  }
