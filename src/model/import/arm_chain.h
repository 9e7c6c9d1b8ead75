// SPDX-License-Identifier: MIT
// The serial arm inside an MJCF kinematic tree (XML, before compiling): the hinge joints from
// the base along the one jointed path, up to where the tree branches (a gripper's fingers) or
// a slide joint appears (a prismatic gripper). What lies beyond is the end effector, to be
// welded. Structures armbench cannot drive (a floating base, ball joints on the arm, two
// arm-sized branches) are refusals, every one found.
#pragma once

#include <tinyxml2.h>

#include <set>
#include <string>
#include <vector>

#include "model/import/mjcf_defaults.h"

namespace armbench {

struct ArmChain {
  std::vector<tinyxml2::XMLElement*> arm_joints;     // hinge joints of the arm, base to tip
  std::vector<tinyxml2::XMLElement*> welded_joints;  // every other joint (end effector)
  std::set<const tinyxml2::XMLElement*> end_effector_bodies;  // bodies carrying welded joints'
                                                              // subtrees (mass kept)
  std::vector<std::string> refusals;                          // one line each; empty = usable
};

// `worldbody` of the model; joint types resolved through `defaults`.
ArmChain FindArmChain(tinyxml2::XMLElement* worldbody, const MjcfDefaults& defaults);

// "hinge", "slide", "ball" or "free" (a <freejoint> is "free").
std::string JointType(const tinyxml2::XMLElement* joint, const MjcfDefaults& defaults);

// The joint elements of a body (joint and freejoint), in document order.
std::vector<tinyxml2::XMLElement*> BodyJoints(tinyxml2::XMLElement* body);

// A readable name: the `name` attribute, else "<unnamed TAG>".
std::string ElementName(const tinyxml2::XMLElement* e);

}  // namespace armbench
