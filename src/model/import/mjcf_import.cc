// SPDX-License-Identifier: MIT
#include "model/import/mjcf_import.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include "core/error.h"
#include "model/import/arm_chain.h"
#include "model/import/mjcf_compat.h"
#include "model/import/mjcf_defaults.h"

namespace armbench {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Str(const char* s) { return s ? s : ""; }

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::vector<double> ParseNumbers(const char* text) {
  std::vector<double> out;
  std::istringstream in(Str(text));
  for (double v; in >> v;) out.push_back(v);
  return out;
}

// |tau| limit of a "lo hi" range: the smaller magnitude (as ResolveArm reads ctrlrange).
double RangeLimit(const char* range) {
  const std::vector<double> r = ParseNumbers(range);
  if (r.size() != 2) return kInf;
  return std::min(std::fabs(r[0]), std::fabs(r[1]));
}

std::vector<XMLElement*> Children(XMLElement* root, const char* section) {
  std::vector<XMLElement*> out;
  for (XMLElement* s = root->FirstChildElement(section); s; s = s->NextSiblingElement(section))
    for (XMLElement* c = s->FirstChildElement(); c; c = c->NextSiblingElement()) out.push_back(c);
  return out;
}

void AllDefaults(XMLElement* d, std::vector<XMLElement*>* out) {
  out->push_back(d);
  for (XMLElement* c = d->FirstChildElement("default"); c; c = c->NextSiblingElement("default"))
    AllDefaults(c, out);
}

// One dof layout entry per joint element, in MuJoCo's compile order (bodies depth first).
struct JointSlot {
  const XMLElement* joint;
  int qpos_width, qvel_width;
};

void Layout(XMLElement* body, const MjcfDefaults& defaults, std::vector<JointSlot>* out) {
  for (XMLElement* j : BodyJoints(body)) {
    const std::string t = JointType(j, defaults);
    out->push_back({j,
                    t == "free"   ? 7
                    : t == "ball" ? 4
                                  : 1,
                    t == "free"   ? 6
                    : t == "ball" ? 3
                                  : 1});
  }
  for (XMLElement* c = body->FirstChildElement("body"); c; c = c->NextSiblingElement("body"))
    Layout(c, defaults, out);
}

std::string ActuatorKind(const XMLElement* a, const MjcfDefaults& defaults) {
  const std::string bias = Str(defaults.Attribute(a, "biastype"));
  if (IsElement(a, "position")) return "position servo";
  if (IsElement(a, "velocity")) return "velocity servo";
  if (IsElement(a, "general") && bias == "affine") return "position servo through gainprm/biasprm";
  return Str(a->Name());
}

struct TorqueLimit {
  double value = kInf;
  std::string source;
};

TorqueLimit FindTorqueLimit(XMLElement* joint, const std::string& name,
                            const std::vector<XMLElement*>& actuators, const MjcfDefaults& defaults,
                            const ImportOptions& options) {
  if (auto it = options.torque_limits.find(name); it != options.torque_limits.end())
    return {it->second, "given by --torque-limit"};
  if (Str(defaults.Attribute(joint, "actuatorfrclimited")) != "false")
    if (const char* r = defaults.Attribute(joint, "actuatorfrcrange"); r && RangeLimit(r) < kInf)
      return {RangeLimit(r), std::string("from the joint's actuatorfrcrange ") + r};
  for (size_t a = 0; a < actuators.size(); ++a) {
    const XMLElement* act = actuators[a];
    if (Str(act->Attribute("joint")) != name) continue;
    const std::string label = "actuator " + std::to_string(a + 1) + " " + ElementName(act);
    if (Str(defaults.Attribute(act, "forcelimited")) != "false")
      if (const char* r = defaults.Attribute(act, "forcerange"); r && RangeLimit(r) < kInf)
        return {RangeLimit(r), "from the forcerange " + Str(r) + " of " + label};
    if (IsElement(act, "motor") && Str(defaults.Attribute(act, "ctrllimited")) != "false")
      if (const char* r = defaults.Attribute(act, "ctrlrange"); r && RangeLimit(r) < kInf) {
        const std::vector<double> gear = ParseNumbers(defaults.Attribute(act, "gear"));
        const double g = gear.empty() ? 1.0 : std::fabs(gear[0]);
        return {RangeLimit(r) * g, "from the ctrlrange " + Str(r) + " x gear of " + label};
      }
  }
  return {kInf, "no torque limit in the model: unlimited (give --torque-limit " + name + "=N_m)"};
}

// Names every unnamed arm joint (a motor refers to it); returns the arm joints' names.
std::vector<std::string> NameArmJoints(const ArmChain& chain, std::vector<std::string>& changes) {
  std::vector<std::string> arm_names;
  for (size_t k = 0; k < chain.arm_joints.size(); ++k) {
    XMLElement* j = chain.arm_joints[k];
    if (!j->Attribute("name")) {
      const std::string name = "arm_joint" + std::to_string(k + 1);
      j->SetAttribute("name", name.c_str());
      changes.push_back("joint " + std::to_string(k + 1) + ": unnamed, named '" + name + "'");
    }
    arm_names.push_back(j->Attribute("name"));
  }
  return arm_names;
}

// A --torque-limit for a joint that is not an arm joint is bad input, never ignored.
void CheckTorqueLimitJoints(const ImportOptions& options,
                            const std::vector<std::string>& arm_names) {
  for (const auto& [name, limit] : options.torque_limits) {
    if (std::find(arm_names.begin(), arm_names.end(), name) != arm_names.end()) continue;
    std::string known;
    for (const std::string& n : arm_names) known += (known.empty() ? "" : ", ") + n;
    throw InputError("--torque-limit " + name + "=" + Num(limit) + ": no arm joint named '" + name +
                     "'; arm joints: " + known);
  }
}

// Keyframes, read in the original layout while every joint is still in place: ctrl and act
// dropped, qpos and qvel kept for the arm joints only.
void TrimKeyframes(XMLElement* root, const std::vector<JointSlot>& slots, const ArmChain& chain,
                   std::vector<std::string>& changes) {
  std::vector<bool> keep_slot;
  int nq = 0, nv = 0;
  for (const JointSlot& s : slots) {
    keep_slot.push_back(std::count(chain.arm_joints.begin(), chain.arm_joints.end(), s.joint) > 0);
    nq += s.qpos_width;
    nv += s.qvel_width;
  }
  for (XMLElement* key : Children(root, "keyframe")) {
    const std::string label = "keyframe " + ElementName(key);
    for (const char* attr : {"ctrl", "act"})
      if (key->Attribute(attr)) {
        changes.push_back(label + ": " + attr + " dropped (the actuators were replaced)");
        key->DeleteAttribute(attr);
      }
    for (const bool pos : {true, false}) {
      const char* attr = pos ? "qpos" : "qvel";
      if (!key->Attribute(attr)) continue;
      const std::vector<double> v = ParseNumbers(key->Attribute(attr));
      if (static_cast<int>(v.size()) != (pos ? nq : nv)) {
        changes.push_back(label + ": " + attr + " dropped (" + std::to_string(v.size()) +
                          " values for " + std::to_string(pos ? nq : nv) + " coordinates)");
        key->DeleteAttribute(attr);
        continue;
      }
      std::string kept;
      size_t at = 0;
      for (size_t s = 0; s < slots.size(); ++s) {
        const int w = pos ? slots[s].qpos_width : slots[s].qvel_width;
        if (keep_slot[s]) kept += (kept.empty() ? "" : " ") + Num(v[at]);
        at += w;
      }
      if (slots.size() != chain.arm_joints.size())
        changes.push_back(label + ": " + attr + " kept for the " +
                          std::to_string(chain.arm_joints.size()) +
                          " arm joints, the welded joints' entries dropped");
      key->SetAttribute(attr, kept.c_str());
    }
  }
}

// Welds the end effector: its joints go, its bodies (and mass) stay. Returns the removed
// joints' names.
std::set<std::string> WeldEndEffector(const ArmChain& chain, const MjcfDefaults& defaults,
                                      std::vector<std::string>& changes) {
  std::set<std::string> removed_joints;
  for (XMLElement* j : chain.welded_joints) {
    const std::string type = JointType(j, defaults);
    const XMLElement* body = j->Parent()->ToElement();
    changes.push_back("joint " + ElementName(j) + " (" + type + ", body " + ElementName(body) +
                      "): welded, end effector beyond the arm (body and mass kept)");
    if (j->Attribute("name")) removed_joints.insert(j->Attribute("name"));
    j->Parent()->DeleteChild(j);
  }
  return removed_joints;
}

// Removes every actuator; returns the motor name of each arm joint, the name of the actuator
// that drove it when it had one.
std::vector<std::string> RemoveActuators(const std::vector<XMLElement*>& actuators,
                                         const std::vector<std::string>& arm_names,
                                         const MjcfDefaults& defaults,
                                         std::vector<std::string>& changes) {
  std::vector<std::string> motor_names = arm_names;
  std::vector<bool> named(arm_names.size(), false);
  for (size_t a = 0; a < actuators.size(); ++a) {
    XMLElement* act = actuators[a];
    const std::string label = "actuator " + std::to_string(a + 1) + " " + ElementName(act) + " (" +
                              ActuatorKind(act, defaults) + ")";
    const std::string joint = Str(act->Attribute("joint"));
    const auto it = std::find(arm_names.begin(), arm_names.end(), joint);
    if (it != arm_names.end()) {
      const size_t k = it - arm_names.begin();
      const std::string target = "joint " + std::to_string(k + 1) + " '" + joint + "'";
      if (!named[k] && act->Attribute("name")) {
        motor_names[k] = act->Attribute("name");
        named[k] = true;
        changes.push_back(label + " on " + target + ": replaced by a motor of the same name");
      } else {
        changes.push_back(label + " on " + target + ": removed (one motor per joint)");
      }
    } else {
      const std::string on = !joint.empty() ? "welded joint '" + joint + "'"
                             : act->Attribute("tendon")
                                 ? "tendon '" + Str(act->Attribute("tendon")) + "'"
                                 : "no arm joint";
      changes.push_back(label + " on " + on + ": removed (drives the end effector)");
    }
    act->Parent()->DeleteChild(act);
  }
  return motor_names;
}

// Actuator defaults would set attributes on the new motors: removed.
void RemoveActuatorDefaults(XMLElement* root, std::vector<std::string>& changes) {
  XMLElement* top = root->FirstChildElement("default");
  if (!top) return;
  std::vector<XMLElement*> all;
  AllDefaults(top, &all);
  for (XMLElement* d : all) {
    std::vector<XMLElement*> gone;
    for (XMLElement* c = d->FirstChildElement(); c; c = c->NextSiblingElement())
      if (MjcfDefaults::IsActuatorTag(c->Name())) gone.push_back(c);
    for (XMLElement* c : gone) {
      changes.push_back("default class '" +
                        Str(d->Attribute("class") ? d->Attribute("class") : "main") +
                        "': removed its <" + c->Name() +
                        "> actuator default (the motors set every attribute they need)");
      d->DeleteChild(c);
    }
  }
}

// One motor per arm joint, gear 1, its control range the joint's torque limit.
void AddMotors(tinyxml2::XMLDocument& doc, XMLElement* root,
               const std::vector<std::string>& arm_names,
               const std::vector<std::string>& motor_names, const std::vector<TorqueLimit>& limits,
               std::vector<std::string>& changes) {
  XMLElement* actuator_section = root->FirstChildElement("actuator");
  if (!actuator_section)
    actuator_section = root->InsertEndChild(doc.NewElement("actuator"))->ToElement();
  for (size_t k = 0; k < arm_names.size(); ++k) {
    XMLElement* m = doc.NewElement("motor");
    m->SetAttribute("name", motor_names[k].c_str());
    m->SetAttribute("joint", arm_names[k].c_str());
    m->SetAttribute("gear", "1");
    const double lim = limits[k].value;
    m->SetAttribute("ctrllimited", lim < kInf ? "true" : "false");
    if (lim < kInf) m->SetAttribute("ctrlrange", (Num(-lim) + " " + Num(lim)).c_str());
    actuator_section->InsertEndChild(m);
    char buf[64];
    std::snprintf(buf, sizeof(buf), "|tau| <= %g N m", lim);
    changes.push_back("joint " + std::to_string(k + 1) + " '" + arm_names[k] + "': motor '" +
                      motor_names[k] + "', gear 1, " + (lim < kInf ? buf : "no limit") + " (" +
                      limits[k].source + ")");
  }
}

// Fixed tendons over removed joints; returns the dropped tendons' names.
std::set<std::string> DropTendons(XMLElement* root, const std::set<std::string>& removed_joints,
                                  std::vector<std::string>& changes) {
  std::set<std::string> removed_tendons;
  for (XMLElement* t : Children(root, "tendon")) {
    if (!IsElement(t, "fixed")) continue;
    bool uses_removed = false;
    for (XMLElement* c = t->FirstChildElement("joint"); c; c = c->NextSiblingElement("joint"))
      uses_removed |= removed_joints.count(Str(c->Attribute("joint"))) > 0;
    if (!uses_removed) continue;
    changes.push_back("tendon " + ElementName(t) + " (fixed): dropped, couples welded joints");
    if (t->Attribute("name")) removed_tendons.insert(t->Attribute("name"));
    t->Parent()->DeleteChild(t);
  }
  return removed_tendons;
}

// Equality constraints on removed joints or tendons, or between two end-effector bodies.
void DropEqualities(XMLElement* root, const ArmChain& chain,
                    const std::set<std::string>& removed_joints,
                    const std::set<std::string>& removed_tendons,
                    std::vector<std::string>& changes) {
  std::set<std::string> end_effector_bodies;
  for (const XMLElement* b : chain.end_effector_bodies)
    if (b->Attribute("name")) end_effector_bodies.insert(b->Attribute("name"));
  for (XMLElement* e : Children(root, "equality")) {
    bool drop = false;
    if (IsElement(e, "joint"))
      drop = removed_joints.count(Str(e->Attribute("joint1"))) ||
             removed_joints.count(Str(e->Attribute("joint2")));
    else if (IsElement(e, "tendon"))
      drop = removed_tendons.count(Str(e->Attribute("tendon1"))) ||
             removed_tendons.count(Str(e->Attribute("tendon2")));
    else if (IsElement(e, "connect") || IsElement(e, "weld"))
      drop = end_effector_bodies.count(Str(e->Attribute("body1"))) &&
             end_effector_bodies.count(Str(e->Attribute("body2")));
    if (!drop) continue;
    changes.push_back("equality " + ElementName(e) + " (" + e->Name() +
                      "): dropped, refers to the welded end effector");
    e->Parent()->DeleteChild(e);
  }
}

// Sensors reading a removed joint, tendon or actuator.
void DropSensors(XMLElement* root, const std::set<std::string>& removed_joints,
                 const std::set<std::string>& removed_tendons,
                 const std::vector<std::string>& motor_names, std::vector<std::string>& changes) {
  const std::set<std::string> motors(motor_names.begin(), motor_names.end());
  for (XMLElement* s : Children(root, "sensor")) {
    const char* why = nullptr;
    if (removed_joints.count(Str(s->Attribute("joint"))))
      why = "a welded joint";
    else if (removed_tendons.count(Str(s->Attribute("tendon"))))
      why = "a dropped tendon";
    else if (s->Attribute("actuator") && !motors.count(s->Attribute("actuator")))
      why = "a removed actuator";
    if (!why) continue;
    changes.push_back("sensor " + ElementName(s) + " (" + s->Name() + "): dropped, reads " + why);
    s->Parent()->DeleteChild(s);
  }
}

// The document as text, headed by a comment listing every change.
std::string PrintWithNote(tinyxml2::XMLDocument& doc, const std::string& in_path,
                          const std::vector<std::string>& changes) {
  std::string note = " Written by armbench model import from " +
                     fs::path(in_path).filename().string() +
                     ": a torque-driven copy, one motor per arm joint. Changes:\n";
  for (const std::string& c : changes) note += "  " + c + "\n";
  for (size_t p; (p = note.find("--")) != std::string::npos;) note.replace(p, 2, "- -");
  doc.InsertFirstChild(doc.NewComment(note.c_str()));
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace

ImportResult ImportMjcf(const std::string& in_path, const std::string& out_path,
                        const ImportOptions& options) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(in_path.c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(in_path + ": cannot read as XML: " + Str(doc.ErrorStr()));
  XMLElement* root = doc.RootElement();
  if (!root || !IsElement(root, "mujoco"))
    throw InputError(in_path + ": expected an MJCF model (root element <mujoco>), got <" +
                     Str(root ? root->Name() : "nothing") + ">");
  ImportResult result;
  std::vector<std::string>& changes = result.changes;
  XMLElement* worldbody = root->FirstChildElement("worldbody");
  if (!worldbody) {
    result.refusals.push_back("no <worldbody>: the model has no bodies");
    return result;
  }
  const MjcfDefaults defaults(root);
  ArmChain chain = FindArmChain(worldbody, defaults);
  if (!chain.refusals.empty()) {
    result.refusals = chain.refusals;
    return result;
  }
  std::vector<JointSlot> slots;
  Layout(worldbody, defaults, &slots);

  const std::vector<std::string> arm_names = NameArmJoints(chain, changes);
  CheckTorqueLimitJoints(options, arm_names);
  const std::vector<XMLElement*> actuators = Children(root, "actuator");
  std::vector<TorqueLimit> limits;
  for (size_t k = 0; k < chain.arm_joints.size(); ++k)
    limits.push_back(
        FindTorqueLimit(chain.arm_joints[k], arm_names[k], actuators, defaults, options));

  TrimKeyframes(root, slots, chain, changes);
  const std::set<std::string> removed_joints = WeldEndEffector(chain, defaults, changes);
  // Actuators: all replaced by one motor per arm joint, named after the actuator that drove it.
  const std::vector<std::string> motor_names =
      RemoveActuators(actuators, arm_names, defaults, changes);
  RemoveActuatorDefaults(root, changes);
  AddMotors(doc, root, arm_names, motor_names, limits, changes);
  // Fixed tendons over removed joints, then equality constraints, then sensors.
  const std::set<std::string> removed_tendons = DropTendons(root, removed_joints, changes);
  DropEqualities(root, chain, removed_joints, removed_tendons, changes);
  DropSensors(root, removed_joints, removed_tendons, motor_names, changes);

  TranslateForMujoco22(root, &changes);
  const fs::path in_dir = fs::absolute(in_path).parent_path();
  const fs::path out_dir = fs::absolute(out_path).parent_path();
  RebaseAssetPaths(root, in_dir.string(), out_dir.string(), &changes);
  result.xml = PrintWithNote(doc, in_path, changes);
  return result;
}

}  // namespace armbench
