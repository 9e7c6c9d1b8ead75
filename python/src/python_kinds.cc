// SPDX-License-Identifier: MIT
#include "python_kinds.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "nominal_dynamics_py.h"

namespace py = pybind11;

namespace armbench::python {
namespace {

// One declared parameter with the storage its armbench_param_spec points into.
struct ParamStore {
  std::string name, meaning, default_string;
  std::vector<std::string> choices;
  std::vector<const char*> choice_ptrs;  // NULL-terminated, into `choices`
  armbench_param_spec spec{};
};

// One Python class as a kind.
struct KindStore {
  py::object cls;
  bool observer = true;
  std::string kind, summary, origin;  // origin: "python class module.Name"
  std::vector<ParamStore> params;
  std::vector<armbench_param_spec> specs;
};

struct Library {
  std::vector<std::unique_ptr<KindStore>> kinds;
  std::vector<armbench_observer_kind> observers;
  std::vector<armbench_controller_kind> controllers;
  std::vector<const KindStore*> observer_stores, controller_stores;  // parallel to the above
  armbench_plugin description{};
  // The Python objects are released holding the GIL, whichever thread drops the catalog.
  ~Library() {
    py::gil_scoped_acquire gil;
    kinds.clear();
  }
};

// One plugin object: the Python instance, its bound methods and why it stopped.
struct Instance {
  const KindStore* kind = nullptr;
  int n = 0;
  py::object object, setup, update;
  std::shared_ptr<bool> dynamics_alive;
  std::string error;  // read by the engine right after the failing update; lives with us
};

int RuleOf(const std::string& rule, const std::string& where) {
  static const char* const kRules[] = {
      "any",           "positive",     "non_negative",    "open_unit",
      "unit_interval", "positive_int", "non_negative_int"};
  for (int i = 0; i < 7; ++i)
    if (rule == kRules[i]) return i;
  throw InputError(where +
                   ": rule: expected one of any, positive, non_negative, open_unit, "
                   "unit_interval, positive_int, non_negative_int, got '" +
                   rule + "'");
}

int ParamKindOf(const std::string& kind, const std::string& where) {
  if (kind == "number") return ARMBENCH_PARAM_NUMBER;
  if (kind == "vector") return ARMBENCH_PARAM_VECTOR;
  if (kind == "bool") return ARMBENCH_PARAM_BOOL;
  if (kind == "string") return ARMBENCH_PARAM_STRING;
  throw InputError(where + ": kind: expected number, vector, bool or string, got '" + kind + "'");
}

std::string Str(const py::handle& h) { return py::str(h).cast<std::string>(); }

// armbench.Param (python/armbench/plugin.py) -> ParamStore.
void ReadParam(const py::handle& p, const std::string& where, ParamStore& out) {
  out.name = Str(p.attr("name"));
  const std::string here = where + ": params: " + out.name;
  armbench_param_spec& s = out.spec;
  s.kind = ParamKindOf(Str(p.attr("kind")), here);
  s.rule = RuleOf(Str(p.attr("rule")), here);
  out.meaning = Str(p.attr("meaning"));
  const py::object def = p.attr("default");
  s.required = def.is_none() ? 1 : 0;
  try {
    if (!def.is_none() && s.kind == ARMBENCH_PARAM_STRING) out.default_string = Str(def);
    if (!def.is_none() && s.kind != ARMBENCH_PARAM_STRING) s.default_number = def.cast<double>();
    const py::object max = p.attr("max");
    if (!max.is_none()) s.has_max = 1, s.max = max.cast<double>();
  } catch (const py::cast_error&) {
    throw InputError(here + ": default and max must be numbers for a " + Str(p.attr("kind")) +
                     " parameter");
  }
  const py::object choices = p.attr("choices");
  if (!choices.is_none())
    for (const py::handle& c : choices) out.choices.push_back(Str(c));
}

// Points every spec at its strings once they no longer move.
void LinkSpecs(KindStore& k) {
  for (ParamStore& p : k.params) {
    p.spec.name = p.name.c_str();
    p.spec.meaning = p.meaning.c_str();
    p.spec.default_string = p.default_string.c_str();
    p.choice_ptrs.clear();
    for (const std::string& c : p.choices) p.choice_ptrs.push_back(c.c_str());
    p.choice_ptrs.push_back(nullptr);
    p.spec.choices = p.choices.empty() ? nullptr : p.choice_ptrs.data();
    k.specs.push_back(p.spec);
  }
}

std::unique_ptr<KindStore> ReadClass(const py::handle& cls) {
  auto k = std::make_unique<KindStore>();
  k->cls = py::reinterpret_borrow<py::object>(cls);
  k->origin = "python class " + Str(cls.attr("__module__")) + "." + Str(cls.attr("__qualname__"));
  const std::string family = Str(cls.attr("family"));
  if (family != "observer" && family != "controller")
    throw InputError(k->origin + ": subclass armbench.Observer or armbench.Controller");
  k->observer = family == "observer";
  if (cls.attr("kind").is_none())
    throw InputError(k->origin + ": kind: set the class attribute kind = \"my_name\"");
  k->kind = Str(cls.attr("kind"));
  k->summary = Str(cls.attr("summary"));
  for (const py::handle& p : cls.attr("params")) {
    k->params.emplace_back();
    ReadParam(p, k->origin, k->params.back());
  }
  LinkSpecs(*k);
  return k;
}

// "TypeError: message (at file.py:12)", one line.
std::string Describe(py::error_already_set& e) {
  std::string what = Str(e.type().attr("__name__"));
  std::string message = Str(e.value());
  message = message.substr(0, message.find('\n'));
  if (!message.empty()) what += ": " + message;
  try {
    const py::list frames = py::module_::import("traceback").attr("extract_tb")(e.trace());
    if (!frames.empty()) {
      const py::handle last = frames[frames.size() - 1];
      what += " (at " + Str(last.attr("filename")) + ":" + Str(last.attr("lineno")) + ")";
    }
  } catch (py::error_already_set&) {
  }
  return what;
}

const char* Fail(Instance& o, const std::string& why) {
  o.error = o.kind->origin + ": " + why;
  return o.error.c_str();
}

std::string ShapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// One returned vector -> `out` (n doubles). Empty on success, else why not.
std::string CopyOut(const py::handle& value, const char* field, int n, double* out) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  Array a;
  try {
    a = Array::ensure(value);
  } catch (py::error_already_set&) {
  }
  if (!a)
    return std::string("update returned ") + field + " of type " +
           Str(value.get_type().attr("__name__")) + ", expected an array of " + std::to_string(n) +
           " numbers";
  if (a.ndim() != 1 || a.shape(0) != n)
    return std::string("update returned ") + field + " of shape " + ShapeText(a) + ", expected (" +
           std::to_string(n) + ",)";
  const double* v = a.data();
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i]))
      return std::string("update returned a non-finite ") + field + "[" + std::to_string(i) +
             "] = " + std::to_string(v[i]);
    out[i] = v[i];
  }
  return "";
}

py::array_t<double> Vector(const double* v, int n) { return py::array_t<double>(n, v); }

py::dict ParamDict(const KindStore& k, const armbench_setup* s) {
  py::dict d;
  for (int i = 0; i < s->param_count; ++i) {
    const armbench_param_spec& p = k.specs[i];
    const armbench_param_value& v = s->params[i];
    if (p.kind == ARMBENCH_PARAM_NUMBER) d[p.name] = v.number;
    if (p.kind == ARMBENCH_PARAM_BOOL) d[p.name] = v.number != 0;
    if (p.kind == ARMBENCH_PARAM_VECTOR) d[p.name] = Vector(v.vector, s->n);
    if (p.kind == ARMBENCH_PARAM_STRING) d[p.name] = std::string(v.string);
  }
  return d;
}

void* Create(const KindStore& k, const armbench_setup* s) {
  py::gil_scoped_acquire gil;
  try {
    auto o = std::make_unique<Instance>();
    o->kind = &k;
    o->n = s->n;
    o->dynamics_alive = std::make_shared<bool>(true);
    std::vector<std::string> names(s->joint_names, s->joint_names + s->n);
    const py::object setup_class = py::module_::import("armbench.plugin").attr("Setup");
    o->setup = setup_class(s->n, s->dt, names, Vector(s->tau_max, s->n), ParamDict(k, s),
                           MakeDynamics(s->dynamics, s->n, o->dynamics_alive));
    o->object = k.cls();
    o->update = o->object.attr("update");
    return o.release();
  } catch (py::error_already_set& e) {
    std::snprintf(s->error, s->error_size, "%s: %s", k.origin.c_str(), Describe(e).c_str());
  } catch (const std::exception& e) {
    std::snprintf(s->error, s->error_size, "%s: %s", k.origin.c_str(), e.what());
  }
  return nullptr;
}

void Destroy(void* self) {
  py::gil_scoped_acquire gil;
  auto* o = static_cast<Instance*>(self);
  *o->dynamics_alive = false;  // a kept reference to setup.dynamics now raises, never crashes
  delete o;
}

// reset cannot fail through the ABI: a Python error is kept and returned by the first update.
void Reset(void* self, const double* q_meas0) {
  py::gil_scoped_acquire gil;
  auto& o = *static_cast<Instance*>(self);
  o.error.clear();
  try {
    o.object.attr("reset")(o.setup, Vector(q_meas0, o.n));
  } catch (py::error_already_set& e) {
    Fail(o, "reset raised " + Describe(e));
  }
}

const char* ObserverUpdate(void* self, const armbench_observer_input* in, double* tau_hat,
                           double* qd_hat) {
  auto& o = *static_cast<Instance*>(self);
  if (!o.error.empty()) return o.error.c_str();
  py::gil_scoped_acquire gil;
  try {
    const py::object r = o.update(in->t, Vector(in->q_meas, o.n), Vector(in->tau_applied, o.n));
    if (!py::isinstance<py::tuple>(r) || py::len(r) != 2)
      return Fail(o, "update must return a tuple (tau_hat, qd_hat), got " +
                         Str(r.get_type().attr("__name__")));
    const py::tuple t = r;
    std::string why = CopyOut(t[0], "tau_hat", o.n, tau_hat);
    if (why.empty()) why = CopyOut(t[1], "qd_hat", o.n, qd_hat);
    if (!why.empty()) return Fail(o, why);
  } catch (py::error_already_set& e) {
    return Fail(o, "update raised " + Describe(e));
  }
  return nullptr;
}

const char* ControllerUpdate(void* self, const armbench_control_input* in, double* tau) {
  auto& o = *static_cast<Instance*>(self);
  if (!o.error.empty()) return o.error.c_str();
  py::gil_scoped_acquire gil;
  try {
    const py::object r = o.update(in->t, Vector(in->q_meas, o.n), Vector(in->q_ref, o.n),
                                  Vector(in->qd_ref, o.n), Vector(in->qdd_ref, o.n));
    const std::string why = CopyOut(r, "tau", o.n, tau);
    if (!why.empty()) return Fail(o, why);
  } catch (py::error_already_set& e) {
    return Fail(o, "update raised " + Describe(e));
  }
  return nullptr;
}

template <class Kind>
Kind KindOfStore(const KindStore& k) {
  Kind d{};
  d.kind = k.kind.c_str();
  d.summary = k.summary.c_str();
  d.params = k.specs.data();
  d.param_count = static_cast<int>(k.specs.size());
  d.create = nullptr;  // the library's create (below) knows which class to instantiate
  d.destroy = &Destroy;
  d.reset = &Reset;
  return d;
}

}  // namespace

std::shared_ptr<const PluginLibrary> PythonLibrary(const py::list& classes) {
  auto lib = std::make_shared<Library>();
  for (const py::handle& cls : classes) lib->kinds.push_back(ReadClass(cls));
  for (const auto& k : lib->kinds) {
    if (k->observer) {
      armbench_observer_kind d = KindOfStore<armbench_observer_kind>(*k);
      d.update = &ObserverUpdate;
      lib->observers.push_back(d);
      lib->observer_stores.push_back(k.get());
    } else {
      armbench_controller_kind d = KindOfStore<armbench_controller_kind>(*k);
      d.update = &ControllerUpdate;
      lib->controllers.push_back(d);
      lib->controller_stores.push_back(k.get());
    }
  }
  lib->description.abi_version = ARMBENCH_PLUGIN_ABI_VERSION;
  lib->description.version = "python";
  lib->description.observers = lib->observers.data();
  lib->description.observer_count = static_cast<int>(lib->observers.size());
  lib->description.controllers = lib->controllers.data();
  lib->description.controller_count = static_cast<int>(lib->controllers.size());

  auto plugin = std::make_shared<PluginLibrary>();
  plugin->path = "python:";  // where `armbench list` and clash messages say a kind came from
  for (const auto& k : lib->kinds) plugin->path += " " + k->origin;
  plugin->version = "python";
  plugin->description = &lib->description;
  const Library* raw = lib.get();
  plugin->create = [raw, lib](const void* kind, const armbench_setup* s) -> void* {
    for (size_t i = 0; i < raw->observers.size(); ++i)
      if (kind == &raw->observers[i]) return Create(*raw->observer_stores[i], s);
    for (size_t i = 0; i < raw->controllers.size(); ++i)
      if (kind == &raw->controllers[i]) return Create(*raw->controller_stores[i], s);
    return nullptr;
  };
  return plugin;
}

}  // namespace armbench::python
