// SPDX-License-Identifier: MIT
#include "model/arm_model.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "core/mujoco_hooks.h"

namespace armbench {

MjModelPtr LoadMjcf(const std::string& path, const std::string& origin) {
  InstallMujocoHooks();
  // mj_loadXML would block forever on a FIFO and fail obscurely on a directory.
  struct stat st;
  if (stat(path.c_str(), &st) != 0)
    throw InputError(origin + ": cannot load model '" + path + "': no such file");
  if (!S_ISREG(st.st_mode))
    throw InputError(origin + ": cannot load model '" + path +
                     "': expected a regular file (not a directory, FIFO or device)");
  char err[1024] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
  } catch (const MuJoCoError& e) {
    throw InputError(origin + ": cannot load model '" + path + "': " + e.what());
  }
  if (!m) {
    std::string why = err;
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    for (char& c : why)
      if (c == '\n') c = ' ';
    throw InputError(origin + ": cannot load model '" + path + "': " + why);
  }
  return MjModelPtr(m);
}

MjModelPtr LoadMjcfString(const std::string& xml) {
  InstallMujocoHooks();
  char err[1024] = "";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "inline.xml", static_cast<int>(xml.size()));
  int idx = mj_findFileVFS(&vfs, "inline.xml");
  if (idx < 0 || !vfs.filedata[idx]) throw InputError("<inline model>: cannot allocate VFS file");
  std::memcpy(vfs.filedata[idx], xml.data(), xml.size());
  mjModel* m = mj_loadXML("inline.xml", &vfs, err, sizeof(err));
  mj_deleteVFS(&vfs);
  if (!m) throw InputError(std::string("<inline model>: ") + err);
  return MjModelPtr(m);
}

std::string JointLabel(const mjModel* m, int j) {
  const char* name = mj_id2name(m, mjOBJ_JOINT, j);
  return "joint " + std::to_string(j + 1) + (name ? std::string(" '") + name + "'" : " (unnamed)");
}

std::string ActuatorLabel(const mjModel* m, int a) {
  const char* name = mj_id2name(m, mjOBJ_ACTUATOR, a);
  return "actuator " + std::to_string(a + 1) +
         (name ? std::string(" '") + name + "'" : " (unnamed)");
}

namespace {

const char* JointTypeName(int type) {
  switch (type) {
    case mjJNT_FREE:
      return "a free joint (floating base)";
    case mjJNT_BALL:
      return "a ball joint";
    case mjJNT_SLIDE:
      return "a slide joint";
    default:
      return "a hinge";
  }
}

// What a non-motor actuator is, in the words of its MJCF form.
std::string ActuatorForm(const mjModel* m, int a) {
  if (m->actuator_dyntype[a] != mjDYN_NONE) return "an actuator with activation dynamics";
  if (m->actuator_biastype[a] == mjBIAS_AFFINE)
    return "a servo (gain/bias: gainprm/biasprm, as <position> or <general biastype=\"affine\">)";
  if (m->actuator_gaintype[a] != mjGAIN_FIXED) return "an actuator with a non-fixed gain";
  return "a motor of gain " + std::to_string(m->actuator_gainprm[a * mjNGAIN]);
}

}  // namespace

std::vector<std::string> ArmRefusals(const mjModel* m) {
  std::vector<std::string> why;
  if (m->njnt < 1) {
    why.push_back("model has no joints; expected n hinge joints");
    return why;
  }
  bool importable = false;  // a reason 'armbench model import' removes
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] != mjJNT_HINGE) {
      why.push_back(JointLabel(m, j) + " is " + JointTypeName(m->jnt_type[j]) +
                    ", not a hinge; expected hinge joints only");
      importable |= m->jnt_type[j] == mjJNT_SLIDE;
    }
  std::vector<int> actuators_of(m->njnt, 0);
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT) {
      why.push_back(ActuatorLabel(m, a) + " does not act on a joint (tendon, site or body)");
      importable = true;
      continue;
    }
    const int j = m->actuator_trnid[a * 2];
    const std::string on = " on " + JointLabel(m, j);
    ++actuators_of[j];
    if (m->actuator_dyntype[a] != mjDYN_NONE || m->actuator_gaintype[a] != mjGAIN_FIXED ||
        m->actuator_biastype[a] != mjBIAS_NONE || m->actuator_gainprm[a * mjNGAIN] != 1.0) {
      why.push_back(ActuatorLabel(m, a) + on + " is " + ActuatorForm(m, a) +
                    ", not a plain motor (gain 1, no bias, no dynamics)");
      importable = true;
    }
    if (m->actuator_gear[a * 6] != 1.0) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%g", m->actuator_gear[a * 6]);
      why.push_back(ActuatorLabel(m, a) + on + " has gear " + buf +
                    " (gear != 1); express torques at the joint");
      importable = true;
    }
  }
  for (int j = 0; j < m->njnt; ++j)
    if (actuators_of[j] > 1) {
      why.push_back(JointLabel(m, j) + " has " + std::to_string(actuators_of[j]) +
                    " actuators; expected one motor per joint");
      importable = true;
    }
  if (m->nu != m->njnt) {
    std::string missing;
    for (int j = 0; j < m->njnt; ++j)
      if (actuators_of[j] == 0) missing += (missing.empty() ? "" : ", ") + JointLabel(m, j);
    why.push_back("expected one motor actuator per joint (" + std::to_string(m->njnt) + "), got " +
                  std::to_string(m->nu) + " actuators" +
                  (missing.empty() ? "" : " (without one: " + missing + ")"));
    importable = true;
  }
  if (importable)
    why.push_back("'armbench model import FILE.xml -o OUT.xml' writes a torque-driven copy");
  return why;
}

ArmLayout ResolveArm(const mjModel* m, const std::string& origin) {
  const std::vector<std::string> why = ArmRefusals(m);
  if (!why.empty()) {
    std::string line;
    for (const std::string& w : why) line += (line.empty() ? "" : "; ") + w;
    throw InputError(origin + ": " + line);
  }
  ArmLayout L;
  L.n = m->njnt;
  L.actuator_of_joint.assign(L.n, -1);
  L.tau_max = Eigen::VectorXd::Constant(L.n, std::numeric_limits<double>::infinity());
  for (int j = 0; j < L.n; ++j) {
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    L.joint_names.push_back(name ? name : "joint" + std::to_string(j + 1));
  }
  for (int a = 0; a < m->nu; ++a) {
    const int j = m->actuator_trnid[a * 2];
    L.actuator_of_joint[j] = a;
    double lim = std::numeric_limits<double>::infinity();
    if (m->actuator_ctrllimited[a])
      lim = std::min(std::fabs(m->actuator_ctrlrange[2 * a]),
                     std::fabs(m->actuator_ctrlrange[2 * a + 1]));
    if (m->actuator_forcelimited[a])
      lim = std::min(lim, std::min(std::fabs(m->actuator_forcerange[2 * a]),
                                   std::fabs(m->actuator_forcerange[2 * a + 1])));
    L.tau_max[j] = lim;
  }
  return L;
}

void ScaleLinkMasses(mjModel* m, double scale) {
  for (int b = 0; b < m->nbody; ++b) {
    m->body_mass[b] *= scale;
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] *= scale;
  }
  // mj_crb and mj_comPos read body_mass/body_inertia directly; body_subtreemass (statistics
  // only) is left as compiled.
}

}  // namespace armbench
