// SPDX-License-Identifier: MIT
// MJCF default classes as MuJoCo's compiler resolves them, for reading an attribute of an
// element that may come from its class: the element's own value, else its class's (the `class`
// attribute, else the nearest enclosing body's `childclass`, else the top default "main"), else
// each parent class's in turn.
#pragma once

#include <tinyxml2.h>

#include <map>
#include <string>

namespace armbench {

// True when `e` is a <tag> element.
bool IsElement(const tinyxml2::XMLElement* e, const char* tag);

class MjcfDefaults {
 public:
  explicit MjcfDefaults(const tinyxml2::XMLElement* mujoco_root);

  // `attr` of `e` as compiled, or nullptr when neither it nor any class sets it. Actuator
  // shortcuts (motor, position, general, ...) share one default per class, as in MuJoCo.
  const char* Attribute(const tinyxml2::XMLElement* e, const char* attr) const;

  // True for the tag of any actuator element (general, motor, position, velocity, ...).
  static bool IsActuatorTag(const char* tag);

 private:
  const tinyxml2::XMLElement* ClassOf(const tinyxml2::XMLElement* e) const;
  std::map<std::string, const tinyxml2::XMLElement*> classes_;  // class name -> <default>
  const tinyxml2::XMLElement* main_ = nullptr;                  // the top <default>
};

}  // namespace armbench
