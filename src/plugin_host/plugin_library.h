// A shared library of observer and controller kinds built against include/armbench/plugin.h,
// opened once at load (dlopen). Every check of the library itself happens here, before any of
// its kinds is used: a file that is not a shared library, no entry point, another ABI version,
// a malformed description. Each is one InputError line naming the file.
#pragma once

#include <memory>
#include <string>

#include "armbench/plugin.h"

namespace armbench {

struct PluginLibrary {
  std::string path;     // canonical absolute path, as opened (scenario.json records it)
  std::string version;  // the library's own version string
  const armbench_plugin* description = nullptr;  // static storage inside the library
};

// Opens the library at `path` (relative paths are taken as given, from the working
// directory). The library is never closed: its kinds and code stay valid for the process's life
// (dlopen counts a second open of the same file as the same library). `origin` prefixes every
// error ("--plugin ./libx.so", "scenarios/x.json: plugins[0]").
std::shared_ptr<const PluginLibrary> OpenPluginLibrary(const std::string& path,
                                                       const std::string& origin);

}  // namespace armbench
