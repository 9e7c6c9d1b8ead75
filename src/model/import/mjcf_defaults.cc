// SPDX-License-Identifier: MIT
#include "model/import/mjcf_defaults.h"

#include <cstring>

namespace armbench {
namespace {

using tinyxml2::XMLElement;

void CollectClasses(const XMLElement* d, std::map<std::string, const XMLElement*>* out) {
  const char* name = d->Attribute("class");
  (*out)[name ? name : "main"] = d;
  for (const XMLElement* c = d->FirstChildElement("default"); c;
       c = c->NextSiblingElement("default"))
    CollectClasses(c, out);
}

}  // namespace

bool IsElement(const XMLElement* e, const char* tag) { return std::strcmp(e->Name(), tag) == 0; }

MjcfDefaults::MjcfDefaults(const XMLElement* root) {
  main_ = root->FirstChildElement("default");
  if (main_) CollectClasses(main_, &classes_);
}

bool MjcfDefaults::IsActuatorTag(const char* tag) {
  for (const char* t : {"general", "motor", "position", "velocity", "intvelocity", "damper",
                        "cylinder", "muscle", "adhesion"})
    if (std::strcmp(tag, t) == 0) return true;
  return false;
}

const XMLElement* MjcfDefaults::ClassOf(const XMLElement* e) const {
  const char* cls = e->Attribute("class");
  // childclass of the enclosing bodies applies to everything in the kinematic tree; a body's
  // own childclass applies to the body's joints and geoms too.
  for (const tinyxml2::XMLNode* p = e->Parent(); !cls && p && p->ToElement(); p = p->Parent()) {
    const XMLElement* pe = p->ToElement();
    if (IsElement(pe, "body") || IsElement(pe, "worldbody")) cls = pe->Attribute("childclass");
  }
  if (!cls) return main_;
  auto it = classes_.find(cls);
  return it == classes_.end() ? main_ : it->second;
}

const char* MjcfDefaults::Attribute(const XMLElement* e, const char* attr) const {
  if (const char* own = e->Attribute(attr)) return own;
  const bool actuator = IsActuatorTag(e->Name());
  for (const XMLElement* d = ClassOf(e); d && IsElement(d, "default");
       d = d->Parent()->ToElement()) {
    for (const XMLElement* c = d->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const bool same = actuator ? IsActuatorTag(c->Name()) : IsElement(c, e->Name());
      if (same && c->Attribute(attr)) return c->Attribute(attr);
    }
    if (!d->Parent() || !d->Parent()->ToElement()) break;
  }
  return nullptr;
}

}  // namespace armbench
