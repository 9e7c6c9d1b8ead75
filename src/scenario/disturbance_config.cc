// SPDX-License-Identifier: MIT
#include "scenario/disturbance_config.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdio>

#include "core/error.h"
#include "core/suggest.h"
#include "plugins/params.h"
#include "scenario/field_archives.h"

namespace armbench {
namespace {

using json = nlohmann::json;

std::string NumberText(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.6g", v);
  return b;
}

// A fixed-length array of finite numbers (optionally each > 0).
std::vector<double> CheckedNumbers(const json& v, size_t min_len, size_t max_len, bool positive,
                                   const std::string& file, const std::string& path) {
  const std::string want =
      (min_len == max_len ? std::to_string(min_len)
                          : std::to_string(min_len) + " to " + std::to_string(max_len)) +
      (positive ? " numbers > 0" : " numbers");
  if (!v.is_array() || v.size() < min_len || v.size() > max_len)
    throw InputError(file, path,
                     "expected an array of " + want + ", got " + v.dump().substr(0, 60));
  std::vector<double> out;
  for (size_t i = 0; i < v.size(); ++i) {
    const json& x = v[i];
    if (!x.is_number() || !std::isfinite(x.get<double>()) || (positive && !(x.get<double>() > 0)))
      throw InputError(file, path + "[" + std::to_string(i) + "]",
                       "expected a" + std::string(positive ? " number > 0" : " finite number") +
                           ", got " + x.dump().substr(0, 40));
    out.push_back(x.get<double>());
  }
  return out;
}

int JointIndex(const mjModel* m, const std::string& name, const std::string& file,
               const std::string& path) {
  const int id = name.empty() ? -1 : mj_name2id(m, mjOBJ_JOINT, name.c_str());
  if (id < 0) {
    std::vector<std::string> names;
    for (int j = 0; j < m->njnt; ++j) {
      const char* s = mj_id2name(m, mjOBJ_JOINT, j);
      names.push_back(s ? s : "?");
    }
    throw InputError(
        file, path,
        "unknown joint '" + name + "' in the plant model; " + ExpectedOneOf(name, names));
  }
  return m->jnt_dofadr[id];
}

// The kind's name as the document spells it (the `kind` choices, in enum order).
std::string KindName(DisturbanceKind k) {
  for (const ParamSpec& f : SchemaFor("disturbances[]").fields)
    if (f.name == "kind") return f.choices.at(static_cast<size_t>(k));
  return "";
}

// A scheduled disturbance (joint torque, wrench) starts inside the run; a shaped pulse has a width.
void CheckSchedule(const DisturbanceConfig& c, const ParamValues& v, const std::string& file,
                   const std::string& path, double duration) {
  if (!(c.profile.start < duration))
    throw InputError(file, path + ".start",
                     "expected an onset before the end of the run (< " + NumberText(duration) +
                         " s), got " + NumberText(c.profile.start));
  const PulseShape s = c.profile.shape;
  if ((s == PulseShape::kRamp || s == PulseShape::kPulse || s == PulseShape::kHalfSine) &&
      !(c.profile.duration > 0))
    throw InputError(file, path + ".duration",
                     "expected a number > 0 for shape " + v.String("shape") + ", got " +
                         NumberText(c.profile.duration));
}

// A wrench acts on exactly one named body or site of the plant.
void ParseWrench(const json& e, const std::string& file, const std::string& path, const mjModel* m,
                 DisturbanceConfig& c) {
  if (c.body.empty() == c.site.empty())
    throw InputError(file, path, "expected exactly one of body or site for a wrench");
  if (!c.body.empty() && mj_name2id(m, mjOBJ_BODY, c.body.c_str()) <= 0)
    throw InputError(file, path + ".body",
                     "unknown body '" + c.body + "' (a moving body of the plant model)");
  if (!c.site.empty() && mj_name2id(m, mjOBJ_SITE, c.site.c_str()) < 0)
    throw InputError(file, path + ".site", "unknown site '" + c.site + "' in the plant model");
  if (e.contains("force"))
    c.force = CheckedNumbers(e.at("force"), 3, 3, false, file, path + ".force");
  if (e.contains("torque"))
    c.torque = CheckedNumbers(e.at("torque"), 3, 3, false, file, path + ".torque");
}

// Impacts: a window inside the run (defaults: the metrics window), impacts that fit their slots,
// on the named joints (default: every joint).
void ParseImpacts(const ParamValues& v, const std::string& file, const std::string& path,
                  const mjModel* m, double duration, double metrics_from, DisturbanceConfig& c) {
  if (!(c.profile.amplitude >= c.amplitude_min))
    throw InputError(file, path + ".amplitude",
                     "expected the largest |peak| >= amplitude_min (" +
                         NumberText(c.amplitude_min) + "), got " + NumberText(c.profile.amplitude));
  if (c.count > 0 && !(c.profile.duration > 0))
    throw InputError(
        file, path + ".duration",
        "expected the width of each impact, a number > 0, got " + NumberText(c.profile.duration));
  if (!v.Has("from")) c.from = metrics_from;
  if (!v.Has("to")) c.to = duration;
  if (!(c.to <= duration))
    throw InputError(file, path + ".to",
                     "expected the end of the impacts' window within the run (<= " +
                         NumberText(duration) + " s), got " + NumberText(c.to));
  if (c.count > 0 && !(c.profile.duration < (c.to - c.from) / c.count))
    throw InputError(file, path + ".count",
                     "expected each impact to fit its slot of [from, to]: (to - from) / count "
                     "= " +
                         NumberText((c.to - c.from) / c.count) + " s must exceed duration " +
                         NumberText(c.profile.duration) + " s");
  if (c.joint_names.is_null()) {
    for (int j = 0; j < m->nv; ++j) c.joints.push_back(j);
    return;
  }
  const json& js = c.joint_names;
  if (!js.is_array() || js.empty())
    throw InputError(file, path + ".joints",
                     "expected a non-empty array of joint names, got " + js.dump());
  for (size_t i = 0; i < js.size(); ++i) {
    const std::string p = path + ".joints[" + std::to_string(i) + "]";
    if (!js[i].is_string()) throw InputError(file, p, "expected a joint name, got " + js[i].dump());
    c.joints.push_back(JointIndex(m, js[i].get<std::string>(), file, p));
  }
}

// An obstacle: a new geom (its own name) at a position, of a size that fits its geom type.
void ParseObstacle(const json& e, const std::string& file, const std::string& path,
                   const mjModel* m, ObstacleConfig& o) {
  if (o.name.empty() || o.name.find_first_of("\"<>&' ") != std::string::npos)
    throw InputError(file, path + ".name",
                     "expected a geom name without quotes, <, >, & or spaces");
  if (mj_name2id(m, mjOBJ_GEOM, o.name.c_str()) >= 0)
    throw InputError(file, path + ".name", "the plant model already has a geom '" + o.name + "'");
  if (!e.contains("pos")) throw InputError(file, path + ".pos", "expected [x, y, z] (required)");
  if (!e.contains("size"))
    throw InputError(file, path + ".size", "expected the geom size (required)");
  o.pos = CheckedNumbers(e.at("pos"), 3, 3, false, file, path + ".pos");
  const size_t nsize = o.geom == "box" ? 3 : o.geom == "sphere" ? 1 : 2;
  o.size = CheckedNumbers(e.at("size"), nsize, nsize, true, file, path + ".size");
  o.solref = e.contains("solref")
                 ? CheckedNumbers(e.at("solref"), 2, 2, false, file, path + ".solref")
                 : std::vector<double>{0.02, 1};
  o.solimp = e.contains("solimp")
                 ? CheckedNumbers(e.at("solimp"), 5, 5, false, file, path + ".solimp")
                 : std::vector<double>{0.9, 0.95, 0.001, 0.5, 2};
}

DisturbanceConfig ParseOne(const json& e, const std::string& file, const std::string& path,
                           const mjModel* m, double duration, double metrics_from) {
  ParamValues v = ParseParams(SchemaFor("disturbances[]").fields, e, m->nv, file, path);
  DisturbanceConfig c;
  ReadSection(&c, "disturbances[]", v);
  c.path = path;
  const std::vector<std::string> allowed = FieldNamesOfKind<DisturbanceConfig>(KindName(c.kind));
  for (auto it = e.begin(); it != e.end(); ++it)
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) {
      throw InputError(
          file, path + "." + it.key(),
          "not a field of kind " + v.String("kind") + "; " + ExpectedOneOf(it.key(), allowed));
    }
  switch (c.kind) {
    case DisturbanceKind::kJointTorque:
      CheckSchedule(c, v, file, path, duration);
      JointIndex(m, c.joint, file, path + ".joint");
      break;
    case DisturbanceKind::kWrench:
      CheckSchedule(c, v, file, path, duration);
      ParseWrench(e, file, path, m, c);
      break;
    case DisturbanceKind::kImpacts:
      ParseImpacts(v, file, path, m, duration, metrics_from, c);
      break;
    case DisturbanceKind::kObstacle:
      ParseObstacle(e, file, path, m, c.obstacle);
      break;
  }
  return c;
}

}  // namespace

std::vector<DisturbanceConfig> ParseDisturbances(const json& doc, const std::string& file,
                                                 const mjModel_* m, double duration,
                                                 double metrics_from) {
  std::vector<DisturbanceConfig> out;
  if (!doc.contains("disturbances") || doc.at("disturbances").is_null()) return out;
  const json& list = doc.at("disturbances");
  if (!list.is_array())
    throw InputError(file, "disturbances",
                     "expected an array of disturbances, got " + list.dump().substr(0, 60));
  if (list.size() > 256)
    throw InputError(file, "disturbances", "expected at most 256 disturbances");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = "disturbances[" + std::to_string(i) + "]";
    if (!list[i].is_object())
      throw InputError(file, path, "expected an object, got " + list[i].dump().substr(0, 60));
    out.push_back(ParseOne(list[i], file, path, m, duration, metrics_from));
  }
  return out;
}

json DisturbancesJson(const std::vector<DisturbanceConfig>& list) {
  json out = json::array();
  for (DisturbanceConfig c : list) {  // the archives visit members through non-const pointers
    json entry = json::object();
    WriteFields(&c, &entry, "disturbances[]", KindName(c.kind));
    out.push_back(entry);
  }
  return out;
}

}  // namespace armbench
