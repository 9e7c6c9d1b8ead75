// SPDX-License-Identifier: MIT
// `armbench model import`: a torque-driven copy of a robot model (e.g. a MuJoCo Menagerie arm)
// that armbench can run. Through tinyxml2's DOM, never text substitution:
//  - one motor per arm joint (gear 1), torque limit from --torque-limit, else the joint's
//    actuatorfrcrange, else the forcerange of the actuator that drove it; every other actuator
//    and every actuator default removed;
//  - end-effector joints (beyond the arm: fingers, slide joints) welded, their bodies kept so
//    their mass stays; equality constraints, fixed tendons, sensors and keyframe entries that
//    refer to removed joints, tendons or actuators dropped (keyframe qpos kept for the arm);
//  - what MuJoCo 2.2.2 does not know translated (integrator implicitfast -> implicit, compiler
//    assetdir -> meshdir + texturedir) or removed (joint actuatorfrcrange, body gravcomp,
//    camera resolution/focal/..., position-servo kv/dampratio/inheritrange with the servo);
//  - asset and include paths rewritten so they still resolve from the output's directory.
// Every change is one line naming the joint or actuator (name and 1-based index); what cannot
// be converted is refused with one line per reason.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace armbench {

struct ImportOptions {
  std::map<std::string, double> torque_limits;  // joint name -> |tau| limit [N m], overrides
};

struct ImportResult {
  std::vector<std::string> changes;   // one line each, in the order made
  std::vector<std::string> refusals;  // non-empty: nothing usable; xml is empty
  std::string xml;                    // the converted model
};

// Converts `in_path` for writing at `out_path` (asset paths are made relative to its
// directory). Throws InputError when the file cannot be read or is not MJCF XML.
ImportResult ImportMjcf(const std::string& in_path, const std::string& out_path,
                        const ImportOptions& options);

}  // namespace armbench
