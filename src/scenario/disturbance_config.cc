#include "scenario/disturbance_config.h"

#include <mujoco/mujoco.h>

#include <cstdio>

#include "core/error.h"
#include "plugins/params.h"
#include "scenario/disturbance_schema.h"

namespace armbench {
namespace {

using json = nlohmann::json;

std::string Fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.6g", v);
  return b;
}

// A fixed-length array of finite numbers (optionally each > 0).
std::vector<double> Numbers(const json& v, size_t min_len, size_t max_len, bool positive,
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
    std::string names;
    for (int j = 0; j < m->njnt; ++j)
      names += (j ? ", " : "") + [&] {
        const char* s = mj_id2name(m, mjOBJ_JOINT, j);
        return std::string(s ? s : "?");
      }();
    throw InputError(file, path,
                     "unknown joint '" + name + "' in the plant model; expected one of: " + names);
  }
  return m->jnt_dofadr[id];
}

// Fields each kind uses; any other field given is an error (never dropped silently).
const std::vector<std::string>& FieldsOf(DisturbanceKind k) {
  static const std::vector<std::string> joint = {"kind",     "shape",     "joint",    "start",
                                                 "duration", "amplitude", "frequency"};
  static const std::vector<std::string> wrench = {"kind",  "shape",    "body",      "site",
                                                  "start", "duration", "amplitude", "frequency",
                                                  "force", "torque"};
  static const std::vector<std::string> impacts = {
      "kind", "count", "seed", "joints", "amplitude", "duration", "from", "to", "amplitude_min"};
  static const std::vector<std::string> obstacle = {"kind", "name",   "geom",  "pos",
                                                    "size", "solref", "solimp"};
  switch (k) {
    case DisturbanceKind::kJointTorque:
      return joint;
    case DisturbanceKind::kWrench:
      return wrench;
    case DisturbanceKind::kImpacts:
      return impacts;
    case DisturbanceKind::kObstacle:
      return obstacle;
  }
  return joint;
}

DisturbanceKind KindOf(const std::string& s) {
  if (s == "wrench") return DisturbanceKind::kWrench;
  if (s == "impacts") return DisturbanceKind::kImpacts;
  if (s == "obstacle") return DisturbanceKind::kObstacle;
  return DisturbanceKind::kJointTorque;
}

PulseShape ShapeOf(const std::string& s) {
  if (s == "ramp") return PulseShape::kRamp;
  if (s == "pulse") return PulseShape::kPulse;
  if (s == "half_sine") return PulseShape::kHalfSine;
  if (s == "sinusoid") return PulseShape::kSinusoid;
  return PulseShape::kStep;
}

DisturbanceConfig ParseOne(const json& e, const std::string& file, const std::string& path,
                           const mjModel* m, double duration, double metrics_from, json* out) {
  const SchemaSection section = DisturbancesSchema();
  ParamValues v = ParseParams(section.fields, e, m->nv, file, path);
  DisturbanceConfig c;
  c.path = path;
  c.kind = KindOf(v.String("kind"));
  const std::vector<std::string>& allowed = FieldsOf(c.kind);
  for (auto it = e.begin(); it != e.end(); ++it)
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(file, path + "." + it.key(),
                       "not a field of kind " + v.String("kind") + "; expected one of: " + list);
    }
  c.profile.shape = ShapeOf(v.String("shape"));
  c.profile.start = v.Number("start");
  c.profile.duration = v.Number("duration");
  c.profile.amplitude = v.Number("amplitude");
  c.profile.frequency = v.Number("frequency");
  json r = json::object();
  for (const auto& a : allowed)
    if (v.Resolved().contains(a)) r[a] = v.Resolved()[a];
  const bool scheduled =
      c.kind == DisturbanceKind::kJointTorque || c.kind == DisturbanceKind::kWrench;
  if (scheduled) {
    if (!(c.profile.start < duration))
      throw InputError(file, path + ".start",
                       "expected an onset before the end of the run (< " + Fmt(duration) +
                           " s), got " + Fmt(c.profile.start));
    const PulseShape s = c.profile.shape;
    if ((s == PulseShape::kRamp || s == PulseShape::kPulse || s == PulseShape::kHalfSine) &&
        !(c.profile.duration > 0))
      throw InputError(file, path + ".duration",
                       "expected a number > 0 for shape " + v.String("shape") + ", got " +
                           Fmt(c.profile.duration));
  }
  switch (c.kind) {
    case DisturbanceKind::kJointTorque:
      c.joint = v.String("joint");
      JointIndex(m, c.joint, file, path + ".joint");
      break;
    case DisturbanceKind::kWrench: {
      c.body = v.String("body");
      c.site = v.String("site");
      if (c.body.empty() == c.site.empty())
        throw InputError(file, path, "expected exactly one of body or site for a wrench");
      if (!c.body.empty() && mj_name2id(m, mjOBJ_BODY, c.body.c_str()) <= 0)
        throw InputError(file, path + ".body",
                         "unknown body '" + c.body + "' (a moving body of the plant model)");
      if (!c.site.empty() && mj_name2id(m, mjOBJ_SITE, c.site.c_str()) < 0)
        throw InputError(file, path + ".site", "unknown site '" + c.site + "' in the plant model");
      for (const char* key : {"force", "torque"}) {
        if (!e.contains(key)) continue;
        std::vector<double> x = Numbers(e.at(key), 3, 3, false, file, path + "." + key);
        std::copy(x.begin(), x.end(),
                  std::string(key) == "force" ? c.force.begin() : c.torque.begin());
      }
      break;
    }
    case DisturbanceKind::kImpacts: {
      c.count = static_cast<int>(v.Number("count"));
      c.has_seed = v.Has("seed");
      if (c.has_seed) c.seed = static_cast<std::uint64_t>(v.Number("seed"));
      c.amplitude_min = v.Number("amplitude_min");
      if (!(c.profile.amplitude >= c.amplitude_min))
        throw InputError(file, path + ".amplitude",
                         "expected the largest |peak| >= amplitude_min (" + Fmt(c.amplitude_min) +
                             "), got " + Fmt(c.profile.amplitude));
      if (c.count > 0 && !(c.profile.duration > 0))
        throw InputError(
            file, path + ".duration",
            "expected the width of each impact, a number > 0, got " + Fmt(c.profile.duration));
      c.from = v.Has("from") ? v.Number("from") : metrics_from;
      c.to = v.Has("to") ? v.Number("to") : duration;
      r["from"] = c.from;
      r["to"] = c.to;
      if (!(c.to <= duration))
        throw InputError(file, path + ".to",
                         "expected the end of the impacts' window within the run (<= " +
                             Fmt(duration) + " s), got " + Fmt(c.to));
      if (c.count > 0 && !(c.profile.duration < (c.to - c.from) / c.count))
        throw InputError(file, path + ".count",
                         "expected each impact to fit its slot of [from, to]: (to - from) / count "
                         "= " +
                             Fmt((c.to - c.from) / c.count) + " s must exceed duration " +
                             Fmt(c.profile.duration) + " s");
      if (e.contains("joints")) {
        const json& js = e.at("joints");
        if (!js.is_array() || js.empty())
          throw InputError(file, path + ".joints",
                           "expected a non-empty array of joint names, got " + js.dump());
        for (size_t i = 0; i < js.size(); ++i) {
          const std::string p = path + ".joints[" + std::to_string(i) + "]";
          if (!js[i].is_string())
            throw InputError(file, p, "expected a joint name, got " + js[i].dump());
          c.joints.push_back(JointIndex(m, js[i].get<std::string>(), file, p));
        }
      } else {
        for (int j = 0; j < m->nv; ++j) c.joints.push_back(j);
      }
      break;
    }
    case DisturbanceKind::kObstacle: {
      ObstacleConfig& o = c.obstacle;
      o.name = v.String("name");
      o.geom = v.String("geom");
      if (o.name.empty() || o.name.find_first_of("\"<>&' ") != std::string::npos)
        throw InputError(file, path + ".name",
                         "expected a geom name without quotes, <, >, & or spaces");
      if (mj_name2id(m, mjOBJ_GEOM, o.name.c_str()) >= 0)
        throw InputError(file, path + ".name",
                         "the plant model already has a geom '" + o.name + "'");
      if (!e.contains("pos"))
        throw InputError(file, path + ".pos", "expected [x, y, z] (required)");
      if (!e.contains("size"))
        throw InputError(file, path + ".size", "expected the geom size (required)");
      o.pos = Numbers(e.at("pos"), 3, 3, false, file, path + ".pos");
      const size_t nsize = o.geom == "box" ? 3 : o.geom == "sphere" ? 1 : 2;
      o.size = Numbers(e.at("size"), nsize, nsize, true, file, path + ".size");
      o.solref = e.contains("solref") ? Numbers(e.at("solref"), 2, 2, false, file, path + ".solref")
                                      : std::vector<double>{0.02, 1};
      o.solimp = e.contains("solimp") ? Numbers(e.at("solimp"), 5, 5, false, file, path + ".solimp")
                                      : std::vector<double>{0.9, 0.95, 0.001, 0.5, 2};
      r["pos"] = o.pos;
      r["size"] = o.size;
      r["solref"] = o.solref;
      r["solimp"] = o.solimp;
      break;
    }
  }
  *out = r;
  return c;
}

}  // namespace

std::vector<DisturbanceConfig> ParseDisturbances(const json& doc, const std::string& file,
                                                 const mjModel_* m, double duration,
                                                 double metrics_from, json* resolved) {
  *resolved = json::array();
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
    json r;
    out.push_back(ParseOne(list[i], file, path, m, duration, metrics_from, &r));
    resolved->push_back(r);
  }
  return out;
}

DetectionConfig ParseDetection(const json& doc, const std::string& file, int n, json* resolved) {
  DetectionConfig c;
  json section = json::object();
  if (doc.contains("detection") && !doc.at("detection").is_null()) {
    section = doc.at("detection");
    if (!section.is_object())
      throw InputError(file, "detection",
                       "expected an object, got " + section.dump().substr(0, 60));
  }
  ParamValues v = ParseParams(DetectionSchema().fields, section, n, file, "detection");
  if (v.Has("threshold")) c.threshold = v.Vector("threshold");
  c.quantile = v.Number("quantile");
  c.guard = v.Number("guard");
  *resolved = v.Resolved();
  return c;
}

}  // namespace armbench
