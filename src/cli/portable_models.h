// SPDX-License-Identifier: MIT
// Results that travel: a result directory carries a copy of every model file it used, and its
// scenario.json files name those copies by paths relative to themselves, so the directory can
// be moved to another machine and rerun (`armbench run DIR/scenario.json`) exactly.
#pragma once

#include <string>

#include "runner/result_tree.h"

namespace armbench {

// Adds a copy of each model named by a scenario.json anywhere in `tree` (one result
// directory) as models/<file name> and rewrites those scenario.json files to refer to the
// copies. A model that refers to other files (include, meshes, textures, asset
// directories) is not copied: its scenario.json keeps the absolute path and a note on stderr
// says that the result reruns only where that path exists. Throws InputError when a model
// cannot be read.
void MakeModelsPortable(ResultTree& tree);

}  // namespace armbench
