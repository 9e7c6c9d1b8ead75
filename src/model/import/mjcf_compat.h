// SPDX-License-Identifier: MIT
// The parts of an MJCF document MuJoCo 2.2.2 cannot read, made readable, and asset paths made
// to resolve from another directory. Each function appends one line per change to `changes`.
#pragma once

#include <tinyxml2.h>

#include <string>
#include <vector>

namespace armbench {

// integrator="implicitfast" -> "implicit"; compiler assetdir -> meshdir and texturedir;
// attributes newer than 2.2.2 removed wherever they appear (defaults included): joint
// actuatorfrcrange/actuatorfrclimited/actuatorgravcomp, body gravcomp, camera
// resolution/focal/focalpixel/principal/principalpixel/sensorsize.
void TranslateForMujoco22(tinyxml2::XMLElement* root, std::vector<std::string>* changes);

// Rewrites compiler meshdir/texturedir and include file paths written relative to `in_dir` so
// they resolve from `out_dir` (both absolute). Absolute paths are left alone.
void RebaseAssetPaths(tinyxml2::XMLElement* root, const std::string& in_dir,
                      const std::string& out_dir, std::vector<std::string>* changes);

}  // namespace armbench
