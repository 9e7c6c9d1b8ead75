// SPDX-License-Identifier: MIT
#include "model/import/arm_chain.h"

#include <algorithm>
#include <cstring>

namespace armbench {
namespace {

using tinyxml2::XMLElement;

std::vector<XMLElement*> ChildBodies(XMLElement* body) {
  std::vector<XMLElement*> out;
  for (XMLElement* c = body->FirstChildElement("body"); c; c = c->NextSiblingElement("body"))
    out.push_back(c);
  return out;
}

// Joints of the subtree of `body` (itself included), in document order.
void SubtreeJoints(XMLElement* body, std::vector<XMLElement*>* out) {
  for (XMLElement* j : BodyJoints(body)) out->push_back(j);
  for (XMLElement* c : ChildBodies(body)) SubtreeJoints(c, out);
}

void SubtreeBodies(const XMLElement* body, std::set<const XMLElement*>* out) {
  out->insert(body);
  for (const XMLElement* c = body->FirstChildElement("body"); c; c = c->NextSiblingElement("body"))
    SubtreeBodies(c, out);
}

}  // namespace

std::string ElementName(const XMLElement* e) {
  const char* n = e->Attribute("name");
  return n ? std::string("'") + n + "'" : std::string("<unnamed ") + e->Name() + ">";
}

std::vector<XMLElement*> BodyJoints(XMLElement* body) {
  std::vector<XMLElement*> out;
  for (XMLElement* c = body->FirstChildElement(); c; c = c->NextSiblingElement())
    if (std::strcmp(c->Name(), "joint") == 0 || std::strcmp(c->Name(), "freejoint") == 0)
      out.push_back(c);
  return out;
}

std::string JointType(const XMLElement* joint, const MjcfDefaults& defaults) {
  if (std::strcmp(joint->Name(), "freejoint") == 0) return "free";
  const char* t = defaults.Attribute(joint, "type");
  return t ? t : "hinge";
}

ArmChain FindArmChain(XMLElement* worldbody, const MjcfDefaults& defaults) {
  ArmChain chain;
  // Jointed subtrees hanging from the world: each free one is a floating body; more than one
  // with joints is a branched tree at the base.
  XMLElement* body = worldbody;
  bool ended = false;  // the arm has ended; everything further is end effector
  while (body) {
    if (body != worldbody) {
      for (XMLElement* j : BodyJoints(body)) {
        const std::string type = JointType(j, defaults);
        if (ended) {
          chain.welded_joints.push_back(j);
        } else if (type == "free") {
          chain.refusals.push_back("floating base: body " + ElementName(body) +
                                   " has a free joint; armbench drives an arm fixed to the world "
                                   "(remove the free joint to mount it)");
        } else if (type == "ball") {
          chain.refusals.push_back("ball joint " + ElementName(j) + " in body " +
                                   ElementName(body) +
                                   " on the arm; armbench drives hinge joints only");
        } else if (type == "slide") {
          ended = true;  // a prismatic gripper (or a linear axis): the arm ends before it
          chain.welded_joints.push_back(j);
        } else {
          chain.arm_joints.push_back(j);
        }
      }
      if (ended) {
        SubtreeBodies(body, &chain.end_effector_bodies);
        for (XMLElement* c : ChildBodies(body)) SubtreeJoints(c, &chain.welded_joints);
        break;
      }
    }
    std::vector<XMLElement*> jointed;
    for (XMLElement* c : ChildBodies(body)) {
      std::vector<XMLElement*> js;
      SubtreeJoints(c, &js);
      if (!js.empty()) jointed.push_back(c);
    }
    if (jointed.size() == 1) {
      body = jointed[0];
      continue;
    }
    if (jointed.size() > 1) {
      // A branch: the end effector's fingers, unless it comes before the arm (two arms, a
      // robot with a mobile base and loose objects) or a branch is as long as the arm.
      std::string names;
      size_t longest = 0;
      for (XMLElement* c : jointed) {
        std::vector<XMLElement*> js;
        SubtreeJoints(c, &js);
        longest = std::max(longest, js.size());
        names += (names.empty() ? "" : ", ") + ElementName(c) + " (" + std::to_string(js.size()) +
                 " joints)";
      }
      const std::string where = body == worldbody ? "the world" : "body " + ElementName(body);
      if (chain.arm_joints.empty() || longest >= chain.arm_joints.size()) {
        chain.refusals.push_back("branched tree: " + where + " carries " +
                                 std::to_string(jointed.size()) + " jointed branches (" + names +
                                 "); armbench drives one serial chain (remove all but the arm)");
      } else {
        for (XMLElement* c : jointed) {
          SubtreeJoints(c, &chain.welded_joints);
          SubtreeBodies(c, &chain.end_effector_bodies);
        }
      }
    }
    break;
  }
  if (chain.arm_joints.empty() && chain.refusals.empty())
    chain.refusals.push_back(
        "no hinge joint found on a path from the world; expected a serial arm");
  return chain;
}

}  // namespace armbench
