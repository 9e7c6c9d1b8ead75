// SPDX-License-Identifier: MIT
#include "plugin_host/plugin_library.h"

#include <dlfcn.h>

#include <filesystem>
#include <set>

#include "core/error.h"

namespace armbench {
namespace {

namespace fs = std::filesystem;

// A kind name is a scenario value and a column prefix: letters, digits and _ . -
bool IsKindName(const char* name) {
  if (!name || !*name) return false;
  for (const char* c = name; *c; ++c) {
    const bool ok = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') ||
                    (*c >= '0' && *c <= '9') || *c == '_' || *c == '.' || *c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string CheckParams(const armbench_param_spec* params, int count) {
  if (count < 0 || (count > 0 && !params)) return "param_count without params";
  std::set<std::string> names;
  for (int i = 0; i < count; ++i) {
    const armbench_param_spec& p = params[i];
    const std::string where = "params[" + std::to_string(i) + "]";
    if (!IsKindName(p.name)) return where + ": name is not a name (letters, digits, _ . -)";
    if (!names.insert(p.name).second) return where + ": duplicate parameter '" + p.name + "'";
    if (p.kind < ARMBENCH_PARAM_NUMBER || p.kind > ARMBENCH_PARAM_STRING)
      return where + " (" + p.name + "): unknown kind " + std::to_string(p.kind);
    if (p.rule < ARMBENCH_RULE_ANY || p.rule > ARMBENCH_RULE_NON_NEGATIVE_INT)
      return where + " (" + p.name + "): unknown rule " + std::to_string(p.rule);
  }
  return "";
}

template <class Kind>
std::string CheckKinds(const Kind* kinds, int count, const char* family) {
  if (count < 0 || (count > 0 && !kinds)) return std::string(family) + ": count without array";
  for (int i = 0; i < count; ++i) {
    const Kind& k = kinds[i];
    const std::string where = std::string(family) + "[" + std::to_string(i) + "]";
    if (!IsKindName(k.kind)) return where + ": kind is not a name (letters, digits, _ . -)";
    const std::string named = where + " (" + k.kind + ")";
    if (!k.create || !k.destroy || !k.reset || !k.update)
      return named + ": create, destroy, reset and update must all be set";
    const std::string params = CheckParams(k.params, k.param_count);
    if (!params.empty()) return named + ": " + params;
  }
  return "";
}

}  // namespace

std::shared_ptr<const PluginLibrary> OpenPluginLibrary(const std::string& path,
                                                       const std::string& origin) {
  auto bad = [&](const std::string& what) { return InputError(origin + ": " + what); };
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw bad("no such file '" + path + "'");
  // Canonical: the same file named two ways (relative, through a link) is one library.
  const std::string absolute = fs::canonical(path, ec).string();
  // RTLD_LOCAL: two plugins may define the same internal symbols; RTLD_NOW: a missing symbol
  // is bad input now, not a crash in the middle of a run.
  void* handle = dlopen(absolute.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw bad("not a loadable shared library (" + std::string(why ? why : "dlopen failed") + ")");
  }
  auto entry =
      reinterpret_cast<armbench_plugin_entry_fn>(dlsym(handle, ARMBENCH_PLUGIN_ENTRY_NAME));
  if (!entry)
    throw bad("no entry point " + std::string(ARMBENCH_PLUGIN_ENTRY_NAME) +
              "() (a library built against include/armbench/plugin.h exports it)");
  const armbench_plugin* d = entry();
  if (!d) throw bad(std::string(ARMBENCH_PLUGIN_ENTRY_NAME) + "() returned NULL");
  if (d->abi_version != ARMBENCH_PLUGIN_ABI_VERSION)
    throw bad("built for plugin ABI version " + std::to_string(d->abi_version) +
              ", this armbench loads version " + std::to_string(ARMBENCH_PLUGIN_ABI_VERSION) +
              "; rebuild the plugin against this armbench's include/armbench/plugin.h");
  std::string problem = CheckKinds(d->observers, d->observer_count, "observers");
  if (problem.empty()) problem = CheckKinds(d->controllers, d->controller_count, "controllers");
  if (problem.empty() && d->observer_count + d->controller_count == 0)
    problem = "declares no observer and no controller";
  if (!problem.empty()) throw bad(problem);
  auto lib = std::make_shared<PluginLibrary>();
  lib->path = absolute;
  lib->version = d->version ? d->version : "";
  lib->description = d;
  return lib;
}

}  // namespace armbench
