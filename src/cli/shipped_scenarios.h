// SPDX-License-Identifier: MIT
// A shipped scenario by name: `armbench run er3_table2` runs scenarios/er3_table2.json of the
// installed tree (<prefix>/share/armbench, found next to the running program) or, in a build
// tree, of the source tree it was built from. An argument that names an existing file, holds a
// '/' or ends in .json is a path and stays as it is.
#pragma once

#include <string>

namespace armbench {

// The scenario file `arg` stands for (arg itself when it is a path or no shipped scenario has
// that name: loading it then reports the missing file as usual).
std::string ShippedScenarioPath(const std::string& arg);

}  // namespace armbench
