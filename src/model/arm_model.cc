#include "model/arm_model.h"

#include <sys/stat.h>

#include <cmath>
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

ArmLayout ResolveArm(const mjModel* m, const std::string& origin) {
  auto fail = [&](const std::string& what) { throw InputError(origin + ": " + what); };
  if (m->njnt < 1) fail("model has no joints; expected n hinge joints");
  if (m->nq != m->njnt || m->nv != m->njnt)
    fail("expected only hinge joints (nq == nv == njnt), got nq=" + std::to_string(m->nq) +
         " nv=" + std::to_string(m->nv) + " njnt=" + std::to_string(m->njnt));
  ArmLayout L;
  L.n = m->njnt;
  L.actuator_of_joint.assign(L.n, -1);
  L.tau_max = Eigen::VectorXd::Constant(L.n, std::numeric_limits<double>::infinity());
  for (int j = 0; j < L.n; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE)
      fail("joint " + std::to_string(j) + " is not a hinge; expected hinge joints only");
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    L.joint_names.push_back(name ? name : "joint" + std::to_string(j + 1));
  }
  if (m->nu != L.n)
    fail("expected one motor actuator per joint (" + std::to_string(L.n) + "), got " +
         std::to_string(m->nu) + " actuators");
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT)
      fail("actuator " + std::to_string(a) + " does not act on a joint");
    if (m->actuator_dyntype[a] != mjDYN_NONE || m->actuator_gaintype[a] != mjGAIN_FIXED ||
        m->actuator_biastype[a] != mjBIAS_NONE || m->actuator_gainprm[a * mjNGAIN] != 1.0)
      fail("actuator " + std::to_string(a) +
           " is not a plain motor (gain 1, no bias, no dynamics)");
    if (m->actuator_gear[a * 6] != 1.0)
      fail("actuator " + std::to_string(a) + " has gear != 1; express torques at the joint");
    int j = m->actuator_trnid[a * 2];
    if (L.actuator_of_joint[j] != -1) fail("joint " + L.joint_names[j] + " has two actuators");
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
