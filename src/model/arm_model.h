// SPDX-License-Identifier: MIT
// Loading an MJCF arm and resolving, once at load time, which joint drives which actuator.
// armbench accepts any model made of n hinge joints (nq == nv == n) driven by n motor
// actuators, one per joint; anything else is rejected with a message naming the file.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace armbench {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Loads an MJCF file. Errors name `origin` (the scenario file and field that named the model).
// Throws InputError.
MjModelPtr LoadMjcf(const std::string& path, const std::string& origin);
// Loads an MJCF model from an XML string (tests, inline models). Throws InputError.
MjModelPtr LoadMjcfString(const std::string& xml);

// Joint i (0-based, in model order) <-> dof i <-> actuator actuator_of_joint[i].
struct ArmLayout {
  int n = 0;
  std::vector<std::string> joint_names;
  std::vector<int> actuator_of_joint;  // actuator id driving joint i (gear must be 1)
  Eigen::VectorXd tau_max;             // |tau_i| limit from ctrlrange/forcerange; +inf if none
};

// Checks the model has the armbench shape and resolves the layout. Throws InputError naming
// `origin` and every reason the model is refused (ArmRefusals), on one line.
ArmLayout ResolveArm(const mjModel* m, const std::string& origin);

// Every reason armbench would refuse the model, one entry each (empty: usable). Joints and
// actuators are named by 1-based index and name, as in every model message.
std::vector<std::string> ArmRefusals(const mjModel* m);

// "joint 3 'elbow'" / "joint 3 (unnamed)": joint j (0-based) as model messages name it.
std::string JointLabel(const mjModel* m, int j);
// "actuator 2 'shoulder'" / "actuator 2 (unnamed)".
std::string ActuatorLabel(const mjModel* m, int a);

// Scales every body's mass and rotational inertia by `scale` (model mismatch studies).
// Armature (reflected motor inertia) is not a link property and is left unchanged.
void ScaleLinkMasses(mjModel* m, double scale);

}  // namespace armbench
