// SPDX-License-Identifier: MIT
// A shared library of observer and controller kinds built against include/armbench/plugin.h,
// opened once at load (dlopen). Every check of the library itself happens here, before any of
// its kinds is used: a file that is not a shared library, no entry point, another ABI version,
// a malformed description. Each is one InputError line naming the file.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "armbench/plugin.h"

namespace armbench {

struct PluginLibrary {
  std::string path;     // canonical absolute path, as opened (scenario.json records it)
  std::string version;  // the library's own version string
  const armbench_plugin* description = nullptr;  // static storage inside the library
  // Empty for a library on disk: each kind's create makes its objects. A library built in
  // process (the Python module's adapter, python/) sets this instead, because a kind's create
  // is told nothing but the setup and so cannot know which of several runtime-made kinds it
  // is: called with the kind (an armbench_observer_kind or armbench_controller_kind of
  // `description`) and the setup, with create's contract. Everything else crosses the ABI.
  std::function<void*(const void* kind, const armbench_setup* setup)> create;
};

// Opens the library at `path` (relative paths are taken as given, from the working
// directory). The library is never closed: its kinds and code stay valid for the process's life
// (dlopen counts a second open of the same file as the same library). `origin` prefixes every
// error ("--plugin ./libx.so", "scenarios/x.json: plugins[0]").
std::shared_ptr<const PluginLibrary> OpenPluginLibrary(const std::string& path,
                                                       const std::string& origin);

}  // namespace armbench
