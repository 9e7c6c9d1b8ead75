// SPDX-License-Identifier: MIT
#include "scenario/scenario.h"

#include <mujoco/mujoco.h>

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "build_info.h"
#include "core/error.h"
#include "core/suggest.h"
#include "model/arm_envelope.h"
#include "model/arm_model.h"
#include "references/reference.h"
#include "scenario/field_archives.h"
#include "scenario/json_path.h"
#include "scenario/json_text.h"
#include "scenario/model_files.h"
#include "scenario/names.h"
#include "scenario/reference_check.h"
#include "scenario/schema.h"

namespace armbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// What armbench writes into scenario.json's provenance (ResolvedScenarioJson); nothing else is
// accepted.
const std::vector<std::string> kProvenanceFields = {"armbench_version", "mujoco_version",
                                                    "model_sha256", "plugins"};

// The object at doc[key], or an empty object when absent. Anything else is an error.
json Section(const json& doc, const std::string& key, const std::string& file,
             const std::string& path) {
  if (!doc.contains(key) || doc.at(key).is_null()) return json::object();
  const json& v = doc.at(key);
  if (!v.is_object()) throw InputError(file, path, "expected an object, got " + v.dump());
  return v;
}

std::string ResolvePath(const std::string& file, const std::string& rel) {
  fs::path p(rel);
  if (p.is_relative()) p = fs::path(file).parent_path() / p;
  return fs::absolute(p).lexically_normal().string();
}

// The catalog a scenario names kinds from: the loader's (built-ins + --plugin libraries) plus
// the libraries of its own `plugins` field (paths relative to the scenario file).
std::shared_ptr<const PluginCatalog> ScenarioPlugins(const json& doc, const std::string& file,
                                                     const StudyCatalog& studies) {
  std::shared_ptr<const PluginCatalog> base =
      studies.plugins ? studies.plugins : PluginCatalog::Builtins();
  if (!doc.contains("plugins")) return base;
  const json& list = doc.at("plugins");
  if (!list.is_array())
    throw InputError(file, "plugins",
                     "expected an array of plugin library paths, got " + list.dump().substr(0, 60));
  std::vector<std::string> paths, origins;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string p = "plugins[" + std::to_string(i) + "]";
    if (!list[i].is_string() || list[i].get<std::string>().empty())
      throw InputError(file, p,
                       "expected a path to a shared library, got " + list[i].dump().substr(0, 60));
    paths.push_back(ResolvePath(file, list[i].get<std::string>()));
    origins.push_back(file + ": " + p);
  }
  return PluginCatalog::WithLibraries(base, paths, origins);
}

// Validates the object of schema section `section` (at document path `path`) and copies its
// fields into `object` (a struct with a Serialize list).
template <class T>
void ParseSection(T* object, const std::string& section, const json& obj, int n,
                  const std::string& file, const std::string& path,
                  const std::vector<std::string>& ignore_keys = {}) {
  ReadSection(object, section,
              ParseParams(SchemaFor(section).fields, obj, n, file, path, ignore_keys));
}

NominalConfig ParseNominal(const json& owner, int n, const std::string& file,
                           const std::string& path, ModelCache& models) {
  NominalConfig c;
  json obj = Section(owner, "nominal", file, path + ".nominal");
  ParseSection(&c, "nominal", obj, n, file, path + ".nominal", {"friction"});
  if (!c.model.empty()) c.model = ResolvePath(file, c.model);
  if (obj.contains("friction"))
    ParseSection(&c, "nominal.friction", Section(obj, "friction", file, path + ".nominal.friction"),
                 n, file, path + ".nominal.friction");
  if (!c.model.empty()) {  // the nominal model must be loadable and the same shape as the plant
    const std::string origin = file + ": " + path + ".nominal.model";
    ArmLayout L = ResolveArm(models.Get(c.model, origin).get(), origin);
    if (L.n != n)
      throw InputError(file, path + ".nominal.model",
                       "expected a model with " + std::to_string(n) +
                           " joints like the plant, got " + std::to_string(L.n));
  }
  return c;
}

// Validates the plugin's own parameters (all fields but the ones the engine owns).
template <class Info>
PluginConfig ParsePlugin(const json& obj, const Info* info, int n, const std::string& file,
                         const std::string& path, const std::vector<std::string>& engine_keys,
                         ModelCache& models) {
  PluginConfig c;
  c.kind = info->name;
  ParamValues v = ParseParams(info->params(), obj, n, file, path, engine_keys);
  c.params = v.Resolved();
  c.nominal = ParseNominal(obj, n, file, path, models);
  return c;
}

std::string KindField(const json& obj, const std::string& file, const std::string& path) {
  if (!obj.contains("kind")) throw InputError(file, path + ".kind", "required field is missing");
  if (!obj.at("kind").is_string())
    throw InputError(file, path + ".kind", "expected a string, got " + obj.at("kind").dump());
  return obj.at("kind").get<std::string>();
}

void CheckVariants(const json& doc, const std::string& file) {
  const json& vs = doc.at("variants");
  if (!vs.is_array() || vs.empty())
    throw InputError(file, "variants", "expected a non-empty array of {name, set}");
  if (vs.size() > kMaxRuns)
    throw InputError(file, "variants",
                     "expected at most " + std::to_string(kMaxRuns) + " variants, got " +
                         std::to_string(vs.size()));
  std::set<std::string> names;
  for (size_t i = 0; i < vs.size(); ++i) {
    const std::string p = "variants[" + std::to_string(i) + "]";
    const json& v = vs[i];
    if (!v.is_object())
      throw InputError(file, p, "expected an object {name, set}, got " + v.dump());
    for (auto it = v.begin(); it != v.end(); ++it)
      if (it.key() != "name" && it.key() != "set")
        throw InputError(
            file, p + "." + it.key(),
            "unknown field; " + ExpectedOneOf(it.key(), std::vector<std::string>{"name", "set"}));
    if (!v.contains("name") || !v["name"].is_string())
      throw InputError(file, p + ".name", "expected a string (the run's directory name)");
    const std::string name = v["name"];
    CheckName(name, file, p + ".name");
    if (!names.insert(name).second)
      throw InputError(file, p + ".name", "duplicate variant name \"" + name + "\"");
    if (!v.contains("set") || !v["set"].is_object())
      throw InputError(file, p + ".set", "expected an object {PATH: JSON value}");
  }
}

}  // namespace

std::string SweepValueLabel(const json& axis, size_t k) {
  if (axis.contains("labels")) return axis["labels"][k].get<std::string>();
  const json& v = axis["values"][k];
  return SafeName(v.is_string() ? v.get<std::string>() : v.dump());
}

namespace {

void CheckSweep(const json& doc, const std::string& file) {
  const json& sw = doc.at("sweep");
  if (!sw.is_object()) throw InputError(file, "sweep", "expected an object {axes: [...]}");
  for (auto it = sw.begin(); it != sw.end(); ++it)
    if (it.key() != "axes")
      throw InputError(
          file, "sweep." + it.key(),
          "unknown field; " + ExpectedOneOf(it.key(), std::vector<std::string>{"axes"}));
  if (!sw.contains("axes") || !sw["axes"].is_array() || sw["axes"].empty())
    throw InputError(file, "sweep.axes", "expected a non-empty array of {name, paths, values}");
  std::set<std::string> axis_names;
  size_t combinations = 1;
  for (size_t i = 0; i < sw["axes"].size(); ++i) {
    const std::string p = "sweep.axes[" + std::to_string(i) + "]";
    const json& a = sw["axes"][i];
    if (!a.is_object()) throw InputError(file, p, "expected an object {name, paths, values}");
    for (auto it = a.begin(); it != a.end(); ++it)
      if (it.key() != "name" && it.key() != "paths" && it.key() != "values" && it.key() != "labels")
        throw InputError(
            file, p + "." + it.key(),
            "unknown field; " + ExpectedOneOf(it.key(), std::vector<std::string>{
                                                            "name", "paths", "values", "labels"}));
    if (!a.contains("name") || !a["name"].is_string())
      throw InputError(file, p + ".name", "expected a string");
    CheckName(a["name"].get<std::string>(), file, p + ".name");
    if (!axis_names.insert(a["name"].get<std::string>()).second)
      throw InputError(file, p + ".name",
                       "duplicate axis name \"" + a["name"].get<std::string>() + "\"");
    if (!a.contains("paths") || !a["paths"].is_array() || a["paths"].empty())
      throw InputError(file, p + ".paths", "expected a non-empty array of field paths");
    for (const auto& path : a["paths"])
      if (!path.is_string())
        throw InputError(file, p + ".paths", "expected strings, got " + path.dump());
    if (!a.contains("values") || !a["values"].is_array() || a["values"].empty())
      throw InputError(file, p + ".values", "expected a non-empty array");
    const size_t np = a["paths"].size();
    // Bounded before anything is expanded: the product of the axis sizes.
    if (a["values"].size() > kMaxRuns / combinations)
      throw InputError(file, p + ".values",
                       "expected at most " + std::to_string(kMaxRuns) +
                           " sweep combinations in all (product of the axis sizes)");
    combinations *= a["values"].size();
    if (a.contains("labels")) {
      const json& l = a["labels"];
      if (!l.is_array() || l.size() != a["values"].size())
        throw InputError(file, p + ".labels",
                         "expected an array of " + std::to_string(a["values"].size()) +
                             " names (one per value)");
      for (size_t k = 0; k < l.size(); ++k) {
        if (!l[k].is_string())
          throw InputError(file, p + ".labels[" + std::to_string(k) + "]", "expected a string");
        CheckName(l[k].get<std::string>(), file, p + ".labels[" + std::to_string(k) + "]");
      }
    }
    std::set<std::string> labels;
    std::set<json> values;
    for (size_t k = 0; k < a["values"].size(); ++k) {
      const std::string pk = p + ".values[" + std::to_string(k) + "]";
      if (!values.insert(a["values"][k]).second)
        throw InputError(file, pk, "duplicate value " + a["values"][k].dump() + " on this axis");
      const std::string label = SweepValueLabel(a, k);
      if (!a.contains("labels")) CheckName(label, file, pk + " (its label)");
      if (!labels.insert(label).second)
        throw InputError(file, a.contains("labels") ? p + ".labels[" + std::to_string(k) + "]" : pk,
                         "duplicate label \"" + label + "\" on this axis");
    }
    for (size_t k = 0; k < a["values"].size(); ++k)
      if (np > 1 && (!a["values"][k].is_array() || a["values"][k].size() != np))
        throw InputError(file, p + ".values[" + std::to_string(k) + "]",
                         "expected an array of " + std::to_string(np) +
                             " values (one per path), got " + a["values"][k].dump());
  }
}

// Every per-joint field (a vector or a table of rows) given with another length than the arm's
// n joints, as "path (K values)": collected over the whole document so that a scenario written
// for another arm is reported in one message, not one field per attempt.
void CollectWrongLengths(const std::vector<ParamSpec>& specs, const json& object, int n,
                         const std::string& path, std::vector<std::string>* out) {
  if (!object.is_object()) return;
  for (const ParamSpec& spec : specs) {
    if (spec.kind != ParamKind::kVector && spec.kind != ParamKind::kTable) continue;
    if (!object.contains(spec.name) || !object.at(spec.name).is_array()) continue;
    const size_t k = object.at(spec.name).size();
    if (static_cast<int>(k) == n) continue;
    out->push_back((path.empty() ? "" : path + ".") + spec.name + " (" + std::to_string(k) +
                   (spec.kind == ParamKind::kTable ? " rows)" : " values)"));
  }
}

std::vector<std::string> WrongLengthFields(const json& doc, int n,
                                           const std::vector<SchemaSection>& schema,
                                           const PluginCatalog& plugins) {
  std::vector<std::string> out;
  auto section = [&](const std::string& path) -> json {
    json node = doc;
    size_t start = 0;
    while (start <= path.size()) {
      const size_t dot = path.find('.', start);
      const std::string key =
          path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (!node.is_object() || !node.contains(key)) return json();
      node = node.at(key);
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    return node;
  };
  for (const SchemaSection& sec : schema)  // every section at a fixed path of the document
    if (!sec.path.empty() && sec.path.find("[]") == std::string::npos)
      CollectWrongLengths(sec.fields, section(sec.path), n, sec.path, &out);
  const json ref = section("reference");
  if (ref.is_object() && ref.contains("kind") && ref.at("kind").is_string())
    if (const ReferenceInfo* info = FindReference(ref.at("kind").get<std::string>()))
      CollectWrongLengths(info->params(), ref, n, "reference", &out);
  const json ctl = section("controller");
  if (ctl.is_object() && ctl.contains("kind") && ctl.at("kind").is_string())
    if (const ControllerInfo* info = plugins.FindController(ctl.at("kind").get<std::string>()))
      CollectWrongLengths(info->params(), ctl, n, "controller", &out);
  const json obs = section("observers");
  for (size_t i = 0; obs.is_array() && i < obs.size(); ++i)
    if (obs[i].is_object() && obs[i].contains("kind") && obs[i].at("kind").is_string())
      if (const ObserverInfo* info = plugins.FindObserver(obs[i].at("kind").get<std::string>()))
        CollectWrongLengths(info->params(), obs[i], n, "observers[" + std::to_string(i) + "]",
                            &out);
  return out;
}

}  // namespace

namespace {

bool ParseVideoSize(const std::string& text, int* width, int* height) {
  // Digits only, at most 5 each: no sign, no overflow (std::sscanf("%d") has undefined
  // behaviour on overflow).
  const size_t x = text.find('x');
  auto number = [](const std::string& d, int* out) {
    if (d.empty() || d.size() > 5 || d.find_first_not_of("0123456789") != std::string::npos)
      return false;
    *out = std::stoi(d);
    return *out >= 1 && *out <= 16384;
  };
  return x != std::string::npos && number(text.substr(0, x), width) &&
         number(text.substr(x + 1), height);
}

}  // namespace

namespace {

// timestep and control period (timestep x control_period_steps) [s], at most ten times the
// studies' 1 ms (docs/scenario.md, "Bounds").
constexpr double kMaxPeriod = 0.01;

void CheckPeriods(const Scenario& s, const std::string& file) {
  // Both studies sample at 1 kHz and integrate at 1 ms; their observers and controllers are
  // discretised for that period (the linear observer's explicit Euler is unstable past 3.4 ms
  // at the paper's gains). 10 ms (100 Hz), ten times the papers' period and the slowest rate of
  // an industrial joint loop, is the largest period whose results the studies can mean.
  char buf[240];
  if (!(s.timestep <= kMaxPeriod)) {
    std::snprintf(buf, sizeof(buf),
                  "expected a physics step <= %g s (the studies use 1 ms; past 10 ms their "
                  "discretisations mean nothing), got %.6g",
                  kMaxPeriod, s.timestep);
    throw InputError(file, "timestep", buf);
  }
  const double period = s.timestep * s.control_period_steps;
  if (!(period <= kMaxPeriod)) {
    std::snprintf(buf, sizeof(buf),
                  "expected a control period (timestep x control_period_steps) <= %g s (the "
                  "studies sample at 1 kHz; past 10 ms their discretisations mean nothing), got "
                  "%.6g s",
                  kMaxPeriod, period);
    throw InputError(file, "control_period_steps", buf);
  }
}

}  // namespace

void CheckRecordFits(const Scenario& s, long columns) {
  const double bytes = static_cast<double>(s.steps) * columns * sizeof(double);
  if (bytes <= kMaxRecordBytes) return;
  char buf[200];
  std::snprintf(buf, sizeof(buf),
                "expected a run whose record fits in %.0f GiB (steps x columns x 8 bytes), got %ld "
                "steps x %ld columns = %.1f GiB; shorten the run or raise timestep",
                kMaxRecordBytes / (1u << 30), s.steps, columns, bytes / (1u << 30));
  throw InputError(s.file, "duration", buf);
}

namespace {

// The top-level fields: `name` (default: the file's), `provenance` (armbench's own fields
// only), the model path and the plugin libraries.
void ParseTopLevel(const json& doc, const std::string& file, const SchemaSection& top,
                   Scenario& s) {
  std::vector<std::string> subsections = top.subsections;
  subsections.push_back("provenance");  // written by armbench into scenario.json; ignored here
  ParamValues tv = ParseParams(top.fields, doc, 0, file, "", subsections);
  ReadSection(&s, "", tv);
  if (doc.contains("name"))
    CheckName(s.name, file, "name", kMaxScenarioNameLength);
  else  // the file name, mapped into the name alphabet
    s.name = SafeName(fs::path(file).stem().string()).substr(0, kMaxScenarioNameLength);
  if (doc.contains("provenance") && !doc.at("provenance").is_object())
    throw InputError(file, "provenance",
                     "expected an object (written by armbench into scenario.json; its content is "
                     "informational and ignored on load), got " +
                         doc.at("provenance").dump().substr(0, 60));
  if (doc.contains("provenance"))  // its fields are informational, but only armbench's own
    for (auto it = doc.at("provenance").begin(); it != doc.at("provenance").end(); ++it)
      if (std::find(kProvenanceFields.begin(), kProvenanceFields.end(), it.key()) ==
          kProvenanceFields.end())
        throw InputError(file, "provenance." + it.key(),
                         "unknown field; " + ExpectedOneOf(it.key(), kProvenanceFields));
  s.model = ResolvePath(file, s.model);
  s.plugins = ScenarioPlugins(doc, file, *s.studies);
}

// duration / timestep (as the runner rounds it: lround) within [2, kMaxSteps] steps.
void CheckDuration(const std::string& file, Scenario& s) {
  const double steps = s.duration / s.timestep;
  char buf[160];
  if (!(steps <= kMaxSteps)) {
    std::snprintf(buf, sizeof(buf), "expected at most %.0f steps (duration / timestep), got %.3g",
                  kMaxSteps, steps);
    throw InputError(file, "duration", buf);
  }
  if (steps < 1.5) {
    std::snprintf(buf, sizeof(buf),
                  "expected a run of at least 2 steps (duration >= 2 x timestep = %.17g s), got "
                  "%.3g steps",
                  2 * s.timestep, steps);
    throw InputError(file, "duration", buf);
  }
  s.steps = std::lround(steps);
}

// Two or more per-joint fields sized for another arm: all in one message (one alone gets its
// field's own message from its section).
void CheckJointCounts(const json& doc, const std::string& file,
                      const std::vector<SchemaSection>& schema, const Scenario& s) {
  const std::vector<std::string> wrong = WrongLengthFields(doc, s.n, schema, *s.plugins);
  if (wrong.size() <= 1) return;
  std::string list;
  for (const std::string& w : wrong) list += (list.empty() ? "" : ", ") + w;
  throw InputError(
      file, "",
      "expected one value (or row) per joint of the model's " + std::to_string(s.n) +
          " (or one scalar where a scalar is allowed); sized for another arm: " + list +
          "; a reference can size itself to the arm (docs/models.md, 'Studies sized to the "
          "arm'; scenarios/ur5e_table2.json runs on any arm)");
}

// What the section parsers share: the document, the scenario parsed so far and the plant.
struct ParseState {
  const json& doc;
  const std::string& file;
  Scenario& s;
  int n;
  const mjModel* plant;
  ArmLayout layout;
  ArmEnvelope envelope;
};

// A section of plain fields, through the visitor: its object validated against the section's
// ParamSpec list (its subsections are sections of their own) and copied into the Scenario.
ParamValues ParseFieldSection(const SchemaSection& sec, ParseState& p) {
  const json found = ObjectAt(p.doc, sec.path, p.file);
  ParamValues v = ParseParams(sec.fields, found.is_null() ? json::object() : found, p.n, p.file,
                              sec.path, sec.subsections);
  ReadSection(&p.s, sec.path, v);
  return v;
}

// The keys of a plugin section the engine owns (its declared fields and subsections: kind, id,
// nominal); every other key is the plugin's, checked against the kind's ParamSpec list.
std::vector<std::string> EngineKeys(const SchemaSection& sec) {
  std::vector<std::string> keys = sec.subsections;
  for (const ParamSpec& f : sec.fields) keys.push_back(f.name);
  return keys;
}

void ParseReferenceSection(const SchemaSection& sec, ParseState& p) {
  const Scenario& s = p.s;
  json r = Section(p.doc, "reference", p.file, "reference");
  const std::string kind = KindField(r, p.file, "reference");
  const ReferenceInfo* info = FindReference(kind);
  if (!info)
    throw InputError(p.file, "reference.kind",
                     "unknown reference '" + kind + "'; " + ExpectedOneOf(kind, ReferenceNames()));
  ParamValues rv = ParseParams(info->params(), r, p.n, p.file, "reference", EngineKeys(sec));
  const double control_period = s.timestep * s.control_period_steps;
  std::unique_ptr<Reference> reference;
  try {
    reference = info->make(ReferenceSetup{p.n, control_period, p.envelope}, rv);
  } catch (const InputError& e) {
    throw InputError(p.file + ": " + e.what());
  }
  const double duration = s.steps * s.timestep;
  CheckReferenceOnPlant(*reference, p.plant, p.layout.joint_names, duration, control_period,
                        p.file);
  if (s.torque_limit == "clamp")  // under "ignore" the limits are only recorded
    CheckReferenceTorque(*reference, p.plant, p.layout, s.friction, duration, control_period,
                         p.file);
  p.s.reference = {kind, rv.Resolved()};
}

void ParseControllerSection(const SchemaSection& sec, ParseState& p) {
  json c = Section(p.doc, "controller", p.file, "controller");
  const std::string kind = KindField(c, p.file, "controller");
  const ControllerInfo* info = p.s.plugins->FindController(kind);
  if (!info)
    throw InputError(p.file, "controller.kind",
                     "unknown controller '" + kind + "'; " +
                         ExpectedOneOf(kind, p.s.plugins->ControllerNames()));
  p.s.controller = ParsePlugin(c, info, p.n, p.file, "controller", EngineKeys(sec), *p.s.models);
  p.s.controller.id = kind;
}

void ParseObserversSection(const SchemaSection& sec, ParseState& p) {
  if (!p.doc.contains("observers")) return;
  const json& obs = p.doc.at("observers");
  const std::string& file = p.file;
  if (!obs.is_array())
    throw InputError(file, "observers", "expected an array of observers, got " + obs.dump());
  if (obs.size() > kMaxObservers)
    throw InputError(file, "observers",
                     "expected at most " + std::to_string(kMaxObservers) + " observers, got " +
                         std::to_string(obs.size()));
  const std::vector<ParamSpec> id_spec = {*std::find_if(
      sec.fields.begin(), sec.fields.end(), [](const ParamSpec& f) { return f.name == "id"; })};
  std::set<std::string> ids;
  for (size_t i = 0; i < obs.size(); ++i) {
    const std::string at = "observers[" + std::to_string(i) + "]";
    if (!obs[i].is_object()) throw InputError(file, at, "expected an object, got " + obs[i].dump());
    const std::string kind = KindField(obs[i], file, at);
    const ObserverInfo* info = p.s.plugins->FindObserver(kind);
    if (!info)
      throw InputError(
          file, at + ".kind",
          "unknown observer '" + kind + "'; " + ExpectedOneOf(kind, p.s.plugins->ObserverNames()));
    PluginConfig oc = ParsePlugin(obs[i], info, p.n, file, at, EngineKeys(sec), *p.s.models);
    ParamValues idv =
        ParseParams(id_spec, json::object({{"id", obs[i].value("id", json(""))}}), p.n, file, at);
    oc.id = idv.String("id").empty() ? kind : idv.String("id");
    CheckName(oc.id, file, at + ".id");
    if (!ids.insert(oc.id).second)
      throw InputError(file, at + ".id",
                       "duplicate observer id \"" + oc.id + "\"; give each observer its own id");
    p.s.observers.push_back(std::move(oc));
  }
}

void ParseVariantsSection(const SchemaSection&, ParseState& p) {
  if (!p.doc.contains("variants")) return;
  CheckVariants(p.doc, p.file);
  p.s.variants = p.doc.at("variants");
}

void ParseSweepSection(const SchemaSection&, ParseState& p) {
  if (!p.doc.contains("sweep")) return;
  CheckSweep(p.doc, p.file);
  p.s.sweep = p.doc.at("sweep");
  if (!p.s.variants.is_null())
    throw InputError(p.file, "sweep", "expected either variants or sweep, not both");
}

void ParseDisturbancesSection(const SchemaSection&, ParseState& p) {
  p.s.disturbances =
      ParseDisturbances(p.doc, p.file, p.plant, p.s.steps * p.s.timestep, p.s.metrics_from);
}

void Skip(const SchemaSection&, ParseState&) {}

// The sections parsed by code of their own; every other section is a section of plain fields
// (ParseFieldSection, then its check below) or a study's (StudySection::parse).
using SectionParser = void (*)(const SchemaSection&, ParseState&);
SectionParser OwnParser(const std::string& path) {
  static const std::map<std::string, SectionParser> parsers = {
      {"reference", &ParseReferenceSection},
      {"controller", &ParseControllerSection},
      {"observers[]", &ParseObserversSection},
      {"nominal", &Skip},  // inside each plugin section (ParsePlugin)
      {"nominal.friction", &Skip},
      {"variants[]", &ParseVariantsSection},
      {"sweep", &ParseSweepSection},
      {"sweep.axes[]", &Skip},  // by CheckSweep
      {"disturbances[]", &ParseDisturbancesSection},
  };
  const auto it = parsers.find(path);
  return it == parsers.end() ? nullptr : it->second;
}

// initial.range_fraction gives q(0); initial.perturbation is round-off sized.
void CheckInitial(const ParamValues&, ParseState& p) {
  Scenario& s = p.s;
  if (s.q0_range_fraction) {
    const Eigen::VectorXd& f = *s.q0_range_fraction;
    for (int j = 0; j < p.n; ++j)
      if (!(f[j] >= -1 && f[j] <= 1))
        throw InputError(
            p.file, "initial.range_fraction[" + std::to_string(j) + "]",
            "expected a fraction of the half-range in [-1, 1], got " + json(f[j]).dump());
    s.q0 = p.envelope.centre + f.cwiseProduct(p.envelope.half_range);
  }
  if (s.initial_perturbation > kMaxInitialPerturbation)
    throw InputError(p.file, "initial.perturbation",
                     "expected a number >= 0 and <= 1e-06 (a round-off-sized offset [rad]), got " +
                         json(s.initial_perturbation).dump());
}

// The default window (from 0.5 s) starts at 0 in a run too short for it; a window the user
// asked for must hold at least two steps. scenario.json records the value used.
void CheckMetricsWindow(const ParamValues&, ParseState& p) {
  Scenario& s = p.s;
  const bool window_fits = s.metrics_from / s.timestep < static_cast<double>(s.steps) - 1.5;
  const json given = ObjectAt(p.doc, "metrics", p.file);
  if (!window_fits && !(given.is_object() && given.contains("from"))) s.metrics_from = 0;
  if (!(s.metrics_from / s.timestep < static_cast<double>(s.steps) - 1.5)) {  // NaN-safe
    char buf[160];
    std::snprintf(buf, sizeof(buf),
                  "expected the start of the metrics window before the last step (< %.6g s, "
                  "duration - timestep), got %.6g",
                  (s.steps - 1) * s.timestep, s.metrics_from);
    throw InputError(p.file, "metrics.from", buf);
  }
}

// video.size is WIDTHxHEIGHT, recorded as parsed.
void CheckVideoSize(const ParamValues&, ParseState& p) {
  VideoConfig& v = p.s.video;
  if (!ParseVideoSize(v.size, &v.width, &v.height))
    throw InputError(p.file, "video.size",
                     "expected WIDTHxHEIGHT like 640x480, each 1..16384, got " +
                         json(v.size).dump().substr(0, 40));
  v.size = std::to_string(v.width) + "x" + std::to_string(v.height);
}

// At most 100000 seeds; replicate 1's seed defaults to the scenario's.
void CheckEnsemble(const ParamValues& v, ParseState& p) {
  Scenario& s = p.s;
  s.ensemble = p.doc.contains("ensemble") && !p.doc.at("ensemble").is_null();
  if (s.seeds > 100000) throw InputError(p.file, "ensemble.seeds", "expected at most 100000 seeds");
  if (!v.Has("first_seed")) s.first_seed = s.seed;
}

using SectionCheck = void (*)(const ParamValues&, ParseState&);
SectionCheck CheckAfter(const std::string& path) {
  static const std::map<std::string, SectionCheck> checks = {
      {"initial", &CheckInitial},
      {"metrics", &CheckMetricsWindow},
      {"video", &CheckVideoSize},
      {"ensemble", &CheckEnsemble},
  };
  const auto it = checks.find(path);
  return it == checks.end() ? nullptr : it->second;
}

// Every section after the top level, in the schema's (document) order.
void ParseSections(const std::vector<SchemaSection>& schema, ParseState& p) {
  for (size_t i = 1; i < schema.size(); ++i) {
    const SchemaSection& sec = schema[i];
    if (const StudySection* study = p.s.studies->FindSection(sec.path)) {
      study->parse(p.doc, p.file, p.s);
    } else if (const SectionParser own = OwnParser(sec.path)) {
      own(sec, p);
    } else {
      const ParamValues v = ParseFieldSection(sec, p);
      if (const SectionCheck check = CheckAfter(sec.path)) check(v, p);
    }
  }
}

}  // namespace

Scenario ParseScenario(const json& doc, const std::string& file,
                       std::shared_ptr<const StudyCatalog> studies,
                       std::shared_ptr<ModelCache> models) {
  ARMBENCH_DEMAND(studies && "a scenario is loaded against a study catalog");
  if (!doc.is_object()) throw InputError(file, "", "expected a JSON object at the top level");
  Scenario s;
  s.models = models ? std::move(models) : ProcessModelCache();
  s.studies = std::move(studies);
  s.file = file;
  s.raw = doc;
  // Every section, with the `report` choices and the study sections of the catalog.
  const std::vector<SchemaSection> schema = ScenarioSchema(s.studies);
  ParseTopLevel(doc, file, schema.front(), s);
  CheckDuration(file, s);
  CheckPeriods(s, file);
  const mjModel* plant = s.models->Get(s.model, file + ": model").get();
  const ArmLayout layout =  // the model as the document names it (a string: validated)
      ResolveArm(plant, file + ": model '" + doc.at("model").get<std::string>() + "'");
  s.n = layout.n;
  CheckJointCounts(doc, file, schema, s);
  ParseState state{doc, file, s, layout.n, plant, layout, RangeEnvelope(plant, layout)};
  ParseSections(schema, state);
  s.studies->CheckAccepts(s, file);  // the study's own rule (src/studies/)
  // The record's size is not a property of the scenario: a run keeps its record only for a
  // written series, a clip or a study that reads it, and ExecuteRun checks it then
  // (CheckRecordFits); a metrics-only run of any duration within kMaxSteps is accepted.
  return s;
}

namespace {

struct Override {
  std::string text;  // as given: "controller.kp=[12,6,6]"
  std::string path;
  json value;
};

// An override of the runs' structure itself (variants[1].set..., sweep.axes...), applied to the
// document only; every other override also applies to every run.
bool ShapesRuns(const std::string& path) {
  for (const char* key : {"variants", "sweep"}) {
    const size_t n = std::strlen(key);
    if (path.compare(0, n, key) == 0 && (path.size() == n || path[n] == '.' || path[n] == '['))
      return true;
  }
  return false;
}

// The command line wins: an override also applies after each variant's own `set`. Where that
// changes what the variant set (it set the same field), the variant's recorded set becomes
// the effective one (so the parent's scenario.json reruns exactly) and one note per override
// names the variants. In a sweep such an override would make the axis meaningless: bad input.
void ApplyOverridesToRuns(json& doc, const std::vector<Override>& wins, const std::string& file) {
  if (wins.empty()) return;
  json base = doc;
  base.erase("variants");
  base.erase("sweep");
  std::vector<std::string> shadowed(wins.size());
  if (doc.contains("variants") && doc["variants"].is_array() &&
      doc["variants"].size() <= kMaxRuns) {
    for (size_t i = 0; i < doc["variants"].size(); ++i) {
      json& v = doc["variants"][i];
      if (!v.is_object() || !v.contains("set") || !v["set"].is_object() || !v.contains("name") ||
          !v["name"].is_string())
        continue;  // ParseScenario reports it
      const std::string where = "variants[" + std::to_string(i) + "].set";
      json run = base;
      for (auto it = v["set"].begin(); it != v["set"].end(); ++it)
        SetJsonPath(run, it.key(), it.value(), file + ": " + where + "." + it.key());
      bool changed = false;
      for (size_t o = 0; o < wins.size(); ++o) {
        json after = run;
        SetJsonPath(after, wins[o].path, wins[o].value,
                    "--set " + wins[o].text + " (in variant " + v["name"].get<std::string>() + ")");
        if (after == run) continue;
        shadowed[o] += (shadowed[o].empty() ? "" : ", ") + v["name"].get<std::string>();
        run = std::move(after);
        changed = true;
      }
      if (changed) v["set"] = MergePatch(base, run);
    }
  }
  if (doc.contains("sweep") && doc["sweep"].is_object() && doc["sweep"].contains("axes") &&
      doc["sweep"]["axes"].is_array()) {
    const json& axes = doc["sweep"]["axes"];
    for (size_t a = 0; a < axes.size(); ++a) {
      const json& axis = axes[a];
      if (!axis.is_object() || !axis.contains("paths") || !axis["paths"].is_array() ||
          !axis.contains("values") || !axis["values"].is_array() ||
          axis["values"].size() > kMaxRuns)
        continue;  // ParseScenario reports it
      const json& paths = axis["paths"];
      for (const json& value : axis["values"]) {
        json run = base;
        for (size_t p = 0; p < paths.size(); ++p) {
          if (!paths[p].is_string()) break;
          const json& x =
              paths.size() > 1 && value.is_array() && p < value.size() ? value[p] : value;
          SetJsonPath(run, paths[p].get<std::string>(), x,
                      file + ": sweep.axes[" + std::to_string(a) + "].paths");
        }
        for (const auto& o : wins) {
          json after = run;
          SetJsonPath(after, o.path, o.value, "--set " + o.text);
          if (after != run)
            throw InputError("--set " + o.text + ": sets what sweep axis " +
                             axis.value("name", json("")).dump() + " (sweep.axes[" +
                             std::to_string(a) +
                             "]) varies, which would make the axis meaningless; change the axis "
                             "instead, e.g. --set 'sweep.axes[" +
                             std::to_string(a) + "].values=[...]'");
        }
      }
    }
  }
  for (size_t o = 0; o < wins.size(); ++o)
    if (!shadowed[o].empty())
      std::fprintf(stderr,
                   "armbench: note: --set %s also replaces what variant%s %s set%s there (the "
                   "command line wins over a variant's set; each run's scenario.json records "
                   "what ran)\n",
                   wins[o].text.c_str(), shadowed[o].find(',') == std::string::npos ? "" : "s",
                   shadowed[o].c_str(), shadowed[o].find(',') == std::string::npos ? "s" : "");
}

json ReadScenarioFile(const std::string& file) {
  struct stat st;
  if (stat(file.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw InputError(file, "", "expected a scenario file, got a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(file, "", std::string("cannot open scenario file: ") + std::strerror(errno));
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof(buf)) || in.gcount() > 0) {
    text.append(buf, static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxScenarioFileBytes)
      throw InputError(file, "",
                       "expected a scenario file of at most " +
                           std::to_string(kMaxScenarioFileBytes >> 20) + " MiB");
  }
  return ParseJsonStrict(text, file);
}

// A scenario that names a `base` holds only its differences from it: the base file (a plain
// file name, read from the same directory, itself possibly derived) is read first and the
// derived document merged into it by the one override rule (MergeJson: objects key by key, null
// removes, anything else replaces), so `"base": "er3_table2.json"` + a patch is the same
// document a --set of each difference would give. The result has no `base`: every run's
// scenario.json is the full scenario.
json WithBase(json doc, const std::string& file, int depth = 0) {
  if (!doc.is_object() || !doc.contains("base")) return doc;
  constexpr int kMaxBaseDepth = 8;
  const json& name = doc["base"];
  const std::string expected =
      "expected the file name of a scenario in the same directory, e.g. \"er3_table2.json\"";
  if (!name.is_string()) throw InputError(file, "base", expected + ", got " + name.dump());
  const std::string base_name = name.get<std::string>();
  if (base_name.empty() || base_name.find('/') != std::string::npos || base_name == "." ||
      base_name == "..")
    throw InputError(file, "base", expected + ", got \"" + base_name + "\"");
  if (depth >= kMaxBaseDepth)
    throw InputError(file, "base",
                     "expected at most " + std::to_string(kMaxBaseDepth) +
                         " levels of base scenarios (is there a cycle?)");
  const std::string base_file = (fs::path(file).parent_path() / base_name).string();
  std::error_code ec;  // a name the system cannot look up (e.g. too long) is bad input too
  if (!fs::is_regular_file(base_file, ec))
    throw InputError(file, "base",
                     "no scenario file \"" + base_name + "\" next to this one" +
                         (ec ? " (" + ec.message() + ")" : ""));
  json merged = WithBase(ReadScenarioFile(base_file), base_file, depth + 1);
  doc.erase("base");
  MergeJson(merged, doc);
  return merged;
}

Scenario LoadScenarioOrThrow(const std::string& file, const std::vector<std::string>& overrides,
                             const std::shared_ptr<const StudyCatalog>& studies) {
  json doc = WithBase(ReadScenarioFile(file), file);
  if (overrides.empty()) return ParseScenario(doc, file, studies);
  json base = doc;
  std::vector<Override> wins;
  for (const std::string& o : overrides) {
    auto [path, value] = ParseAssignment(o, "--set " + o);
    SetJsonPath(doc, path, value, "--set " + o);
    // An append ("observers[+]=...") happens once, to the document the variants start from;
    // applied again after each variant's own set it would append a second copy.
    if (ShapesRuns(path) || path.find("[+]") != std::string::npos) continue;
    // A later --set of the same path supersedes an earlier one (it is not a variant's doing).
    wins.erase(std::remove_if(wins.begin(), wins.end(),
                              [&path = path](const Override& w) { return w.path == path; }),
               wins.end());
    wins.push_back({o, path, value});
  }
  ApplyOverridesToRuns(doc, wins, file);
  try {
    return ParseScenario(doc, file, studies);
  } catch (const InputError& e) {
    // Blame the override when the file alone is fine.
    try {
      ParseScenario(base, file, studies);
    } catch (const InputError&) {
      throw e;
    }
    std::string what = e.what();
    if (what.rfind(file + ": ", 0) == 0) what = what.substr(file.size() + 2);
    std::string all;
    for (const auto& o : overrides) all += (all.empty() ? "" : " ") + std::string("--set ") + o;
    throw InputError(all + ": " + what);
  }
}

}  // namespace

Scenario LoadScenario(const std::string& file, const std::vector<std::string>& overrides,
                      std::shared_ptr<const StudyCatalog> studies) {
  try {
    Scenario s = LoadScenarioOrThrow(file, overrides, studies);
    WarnIfModelsChanged(s);
    WarnIfPluginsChanged(s);
    return s;
  } catch (const json::exception& e) {
    // A JSON value the validator did not expect (e.g. a string that cannot be written back):
    // still bad input, never an internal error.
    std::string what = e.what();
    for (char& c : what)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    throw InputError(file, "", "unreadable input: " + what);
  }
}

namespace {

// The sections written by code of their own, the counterparts of OwnParser: the plugin sections
// (the plugin's parameters as ParseParams resolved them, plus the engine's fields), the lists.
// Every other section is written by WriteArchive over the Scenario's field list (a study's
// section by its StudySection::write).
json NominalJson(NominalConfig c) {
  json n = json::object();
  WriteFields(&c, &n, "nominal");
  return n;
}

void WriteReference(const Scenario& s, json& j) {
  j["reference"] = s.reference.params;
  j["reference"]["kind"] = s.reference.kind;
}

void WriteController(const Scenario& s, json& j) {
  j["controller"] = s.controller.params;
  j["controller"]["kind"] = s.controller.kind;
  j["controller"]["nominal"] = NominalJson(s.controller.nominal);
}

void WriteObservers(const Scenario& s, json& j) {
  j["observers"] = json::array();
  for (const auto& o : s.observers) {
    json oj = o.params;
    oj["kind"] = o.kind;
    oj["id"] = o.id;
    oj["nominal"] = NominalJson(o.nominal);
    j["observers"].push_back(oj);
  }
}

void WriteVariants(const Scenario& s, json& j) {
  if (!s.variants.is_null()) j["variants"] = s.variants;
}

void WriteSweep(const Scenario& s, json& j) {
  if (!s.sweep.is_null()) j["sweep"] = s.sweep;
}

void WriteDisturbances(const Scenario& s, json& j) {
  if (!s.disturbances.empty()) j["disturbances"] = DisturbancesJson(s.disturbances);
}

using SectionWriter = void (*)(const Scenario&, json&);
SectionWriter OwnWriter(const std::string& path) {
  static const std::map<std::string, SectionWriter> writers = {
      {"reference", &WriteReference},   {"controller", &WriteController},
      {"observers[]", &WriteObservers}, {"variants[]", &WriteVariants},
      {"sweep", &WriteSweep},           {"disturbances[]", &WriteDisturbances},
  };
  const auto it = writers.find(path);
  return it == writers.end() ? nullptr : it->second;
}

}  // namespace

json ResolvedScenarioJson(const Scenario& s) {
  json j = json::object();
  Scenario fields = s;       // the archives visit members through non-const pointers
  WriteFields(&fields, &j);  // the sections of plain fields and the study sections
  for (const SchemaSection& section : ScenarioSchema(nullptr))  // the rest, in document order
    if (const SectionWriter write = OwnWriter(section.path)) write(s, j);
  if (!s.ensemble) j.erase("ensemble");  // written only where the document asked for one
  // Every library loaded for it (--plugin or `plugins`), absolute: the result reruns alone.
  j.erase("plugins");
  if (s.plugins && !s.plugins->libraries().empty()) {
    j["plugins"] = json::array();
    for (const auto& lib : s.plugins->libraries()) j["plugins"].push_back(lib->path);
  }
  j["provenance"] = {{kProvenanceFields[0], ARMBENCH_VERSION},
                     {kProvenanceFields[1], mj_versionString()},
                     {kProvenanceFields[2], ModelHashes(s)}};
  if (s.plugins && !s.plugins->libraries().empty())
    j["provenance"][kProvenanceFields[3]] = PluginHashes(s);
  return j;
}

}  // namespace armbench
