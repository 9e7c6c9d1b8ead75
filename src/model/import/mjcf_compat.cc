// SPDX-License-Identifier: MIT
#include "model/import/mjcf_compat.h"

#include <cstring>
#include <filesystem>

namespace armbench {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

struct NewerAttribute {
  const char* tag;
  const char* attr;
  const char* why;  // what removing it means
};

// Attributes MuJoCo 2.2.2's schema rejects ("unrecognized attribute") that robot models of
// later MuJoCo versions use. The motors armbench writes carry the torque limit themselves.
constexpr NewerAttribute kNewer[] = {
    {"joint", "actuatorfrcrange", "the limit moves to the joint's motor"},
    {"joint", "actuatorfrclimited", "the limit moves to the joint's motor"},
    {"joint", "actuatorgravcomp", "no gravity compensation through actuators"},
    {"body", "gravcomp", "no gravity compensation: the controller carries the arm"},
    {"camera", "resolution", "camera intrinsics are not used"},
    {"camera", "focal", "camera intrinsics are not used"},
    {"camera", "focalpixel", "camera intrinsics are not used"},
    {"camera", "principal", "camera intrinsics are not used"},
    {"camera", "principalpixel", "camera intrinsics are not used"},
    {"camera", "sensorsize", "camera intrinsics are not used"},
};

std::string Where(const XMLElement* e) {
  const char* n = e->Attribute("name");
  const char* c = e->Attribute("class");
  std::string s = std::string(e->Name());
  if (n) s += std::string(" '") + n + "'";
  bool in_default = false;
  for (const tinyxml2::XMLNode* p = e->Parent(); p && p->ToElement(); p = p->Parent())
    if (std::strcmp(p->ToElement()->Name(), "default") == 0) {
      in_default = true;
      if (!c) c = p->ToElement()->Attribute("class");
      break;
    }
  if (in_default) s += std::string(" default of class '") + (c ? c : "main") + "'";
  return s;
}

void StripNewer(XMLElement* e, std::vector<std::string>* changes) {
  for (const NewerAttribute& a : kNewer)
    if (std::strcmp(e->Name(), a.tag) == 0 && e->Attribute(a.attr)) {
      changes->push_back(Where(e) + ": removed " + a.attr + "=\"" + e->Attribute(a.attr) +
                         "\" (not in MuJoCo 2.2; " + a.why + ")");
      e->DeleteAttribute(a.attr);
    }
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    StripNewer(c, changes);
}

std::string Rebased(const std::string& path, const fs::path& in_dir, const fs::path& out_dir) {
  return (in_dir / path).lexically_normal().lexically_relative(out_dir).generic_string();
}

}  // namespace

void TranslateForMujoco22(XMLElement* root, std::vector<std::string>* changes) {
  for (XMLElement* o = root->FirstChildElement("option"); o; o = o->NextSiblingElement("option"))
    if (const char* integ = o->Attribute("integrator");
        integ && !std::strcmp(integ, "implicitfast")) {
      o->SetAttribute("integrator", "implicit");
      changes->push_back(
          "option: integrator implicitfast -> implicit (MuJoCo 2.2 has no implicitfast; the "
          "scenario's integrator is what a run uses)");
    }
  for (XMLElement* c = root->FirstChildElement("compiler"); c;
       c = c->NextSiblingElement("compiler"))
    if (const char* dir = c->Attribute("assetdir")) {
      const std::string d = dir;
      for (const char* attr : {"meshdir", "texturedir"})
        if (!c->Attribute(attr)) c->SetAttribute(attr, d.c_str());
      c->DeleteAttribute("assetdir");
      changes->push_back("compiler: assetdir=\"" + d +
                         "\" -> meshdir and texturedir (MuJoCo 2.2 has no assetdir)");
    }
  // MuJoCo versions after 2.2 infer `limited` from `range` by default (autolimits="true"); 2.2
  // refuses a range without `limited` unless the compiler says so. Saying it changes nothing for
  // a joint that states `limited`.
  bool autolimits_given = false;
  for (XMLElement* c = root->FirstChildElement("compiler"); c;
       c = c->NextSiblingElement("compiler"))
    autolimits_given = autolimits_given || c->Attribute("autolimits");
  if (!autolimits_given) {
    XMLElement* compiler = root->FirstChildElement("compiler");
    if (!compiler) {
      compiler = root->GetDocument()->NewElement("compiler");
      root->InsertFirstChild(compiler);
    }
    compiler->SetAttribute("autolimits", "true");
    changes->push_back(
        "compiler: autolimits=\"true\" added (the default of later MuJoCo versions, which "
        "infer limited from range; MuJoCo 2.2 refuses a range without it)");
  }
  StripNewer(root, changes);
}

void RebaseAssetPaths(XMLElement* root, const std::string& in_dir_s, const std::string& out_dir_s,
                      std::vector<std::string>* changes) {
  const fs::path in_dir = fs::path(in_dir_s).lexically_normal();
  const fs::path out_dir = fs::path(out_dir_s).lexically_normal();
  if (in_dir == out_dir) return;
  bool has_files = false;
  for (const char* section : {"asset"})
    for (XMLElement* s = root->FirstChildElement(section); s; s = s->NextSiblingElement(section))
      for (XMLElement* a = s->FirstChildElement(); a; a = a->NextSiblingElement())
        if (a->Attribute("file") && !fs::path(a->Attribute("file")).is_absolute()) has_files = true;
  XMLElement* compiler = root->FirstChildElement("compiler");
  if (!compiler && has_files) {
    compiler = root->GetDocument()->NewElement("compiler");
    root->InsertFirstChild(compiler);
  }
  for (const char* attr : {"meshdir", "texturedir"}) {
    if (!compiler) break;
    const char* old = compiler->Attribute(attr);
    if (old && fs::path(old).is_absolute()) continue;
    if (!old && !has_files) continue;
    const std::string before = old ? old : "";
    std::string after = Rebased(before.empty() ? "." : before, in_dir, out_dir);
    if (!after.empty() && after.back() != '/') after += '/';
    compiler->SetAttribute(attr, after.c_str());
    changes->push_back(std::string("compiler: ") + attr + " \"" + before + "\" -> \"" + after +
                       "\" (assets stay where they are; the path is now relative to the output)");
  }
  for (XMLElement* inc = root->FirstChildElement("include"); inc;
       inc = inc->NextSiblingElement("include"))
    if (const char* f = inc->Attribute("file"); f && !fs::path(f).is_absolute()) {
      const std::string after = Rebased(f, in_dir, out_dir);
      changes->push_back(std::string("include \"") + f + "\" -> \"" + after +
                         "\" (kept as is: an included file is not converted)");
      inc->SetAttribute("file", after.c_str());
    }
}

}  // namespace armbench
