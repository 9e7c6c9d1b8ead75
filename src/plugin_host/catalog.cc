// SPDX-License-Identifier: MIT
#include "plugin_host/catalog.h"

#include <utility>

#include "controllers/registry.h"
#include "core/error.h"
#include "observers/registry.h"
#include "plugin_host/abi_kinds.h"
#include "plugins/registry_table.h"

namespace armbench {

std::shared_ptr<const PluginCatalog> PluginCatalog::Builtins() {
  static const std::shared_ptr<const PluginCatalog> builtins = [] {
    auto c = std::make_shared<PluginCatalog>();
    for (const ObserverInfo& info : ObserverRegistry()) c->Add(info, "a built-in");
    for (const ControllerInfo& info : ControllerRegistry()) c->Add(info, "a built-in");
    c->Sort();
    return std::shared_ptr<const PluginCatalog>(std::move(c));
  }();
  return builtins;
}

std::shared_ptr<const PluginCatalog> PluginCatalog::WithLibraries(
    const std::shared_ptr<const PluginCatalog>& base, const std::vector<std::string>& paths,
    const std::vector<std::string>& origins) {
  ARMBENCH_DEMAND(base && paths.size() == origins.size());
  if (paths.empty()) return base;
  auto c = std::make_shared<PluginCatalog>(*base);
  for (size_t i = 0; i < paths.size(); ++i) {
    std::shared_ptr<const PluginLibrary> lib = OpenPluginLibrary(paths[i], origins[i]);
    bool known = false;
    for (const auto& have : c->libraries_) known = known || have->path == lib->path;
    if (!known) c->AddLibrary(std::move(lib), origins[i]);
  }
  c->Sort();
  return c;
}

std::shared_ptr<const PluginCatalog> PluginCatalog::WithLibrary(
    const std::shared_ptr<const PluginCatalog>& base, std::shared_ptr<const PluginLibrary> library,
    const std::string& origin) {
  ARMBENCH_DEMAND(base && library && library->description);
  auto c = std::make_shared<PluginCatalog>(*base);
  c->AddKinds(library, origin);
  c->in_process_.push_back(std::move(library));
  c->Sort();
  return c;
}

void PluginCatalog::AddLibrary(std::shared_ptr<const PluginLibrary> library,
                               const std::string& origin) {
  AddKinds(library, origin);
  libraries_.push_back(std::move(library));
}

void PluginCatalog::AddKinds(const std::shared_ptr<const PluginLibrary>& library,
                             const std::string& origin) {
  const armbench_plugin* d = library->description;
  const std::string from = "plugin " + library->path;
  try {
    for (int i = 0; i < d->observer_count; ++i) {
      Add(ObserverKindInfo(library, &d->observers[i]), from);
      kind_library_.emplace_back(d->observers[i].kind, library.get());
    }
    for (int i = 0; i < d->controller_count; ++i) {
      Add(ControllerKindInfo(library, &d->controllers[i]), from);
      kind_library_.emplace_back(d->controllers[i].kind, library.get());
    }
  } catch (const InputError& e) {
    throw InputError(origin + ": " + e.what());
  }
}

std::string PluginCatalog::OriginOf(const std::string& kind) const {
  const PluginLibrary* lib = LibraryOf(kind);
  return lib ? "plugin " + lib->path : "a built-in";
}

namespace {

// The one rule of the way in: a kind is defined once per family.
template <class Info>
void AddOnce(std::vector<Info>& table, const Info& info, const char* family,
             const std::string& from, const std::string& defined_by) {
  if (FindByName(table, info.name))
    throw InputError(std::string(family) + " kind '" + info.name + "' of " + from +
                     " is already defined by " + defined_by + "; rename one of them");
  table.push_back(info);
}

}  // namespace

void PluginCatalog::Add(const ObserverInfo& info, const std::string& from) {
  AddOnce(observers_, info, "observer", from, OriginOf(info.name));
}

void PluginCatalog::Add(const ControllerInfo& info, const std::string& from) {
  AddOnce(controllers_, info, "controller", from, OriginOf(info.name));
}

void PluginCatalog::Sort() {
  observers_ = SortedByName(std::move(observers_));
  controllers_ = SortedByName(std::move(controllers_));
}

const ObserverInfo* PluginCatalog::FindObserver(const std::string& name) const {
  return FindByName(observers_, name);
}

const ControllerInfo* PluginCatalog::FindController(const std::string& name) const {
  return FindByName(controllers_, name);
}

std::string PluginCatalog::ObserverNames() const { return JoinNames(observers_); }
std::string PluginCatalog::ControllerNames() const { return JoinNames(controllers_); }

const PluginLibrary* PluginCatalog::LibraryOf(const std::string& kind) const {
  for (const auto& [name, lib] : kind_library_)
    if (name == kind) return lib;
  return nullptr;
}

}  // namespace armbench
