// SPDX-License-Identifier: MIT
// Every observer and controller kind a scenario may name: the built-in tables
// (observers/registry.cc, controllers/registry.cc) and the kinds of the plugin libraries
// loaded for this process or scenario. Built once (at CLI start, or when a scenario names
// libraries), immutable afterwards, and handed down by shared pointer: no mutable table.
// Built-ins and libraries come in through the same Add, which refuses a kind that is already
// there.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "observers/observer.h"
#include "plugin_host/plugin_library.h"

namespace armbench {

class PluginCatalog {
 public:
  // The built-in kinds alone.
  static std::shared_ptr<const PluginCatalog> Builtins();
  // `base` plus the kinds of each library at `paths`, in order. A library already in `base`
  // (same absolute path) is not added twice. `origins[i]` names where paths[i] came from in
  // errors ("--plugin", "scenarios/x.json: plugins[0]"). Throws InputError.
  static std::shared_ptr<const PluginCatalog> WithLibraries(
      const std::shared_ptr<const PluginCatalog>& base, const std::vector<std::string>& paths,
      const std::vector<std::string>& origins);

  // `base` plus the kinds of a library made in this process (not opened from a file), e.g.
  // the Python module's classes; `origin` as above. Such a library is not among libraries():
  // those are files a result names, hashes and reopens on a rerun. Throws InputError.
  static std::shared_ptr<const PluginCatalog> WithLibrary(
      const std::shared_ptr<const PluginCatalog>& base,
      std::shared_ptr<const PluginLibrary> library, const std::string& origin);

  // Sorted by name.
  const std::vector<ObserverInfo>& observers() const { return observers_; }
  const std::vector<ControllerInfo>& controllers() const { return controllers_; }
  // The loaded libraries, in load order.
  const std::vector<std::shared_ptr<const PluginLibrary>>& libraries() const { return libraries_; }

  // nullptr when unknown.
  const ObserverInfo* FindObserver(const std::string& name) const;
  const ControllerInfo* FindController(const std::string& name) const;
  // "a, b, c": the valid names, for error messages.
  std::string ObserverNames() const;
  std::string ControllerNames() const;
  // The library a kind came from; nullptr for a built-in.
  const PluginLibrary* LibraryOf(const std::string& kind) const;

 private:
  // The one way in. `from` names the kind's origin in a clash message.
  void Add(const ObserverInfo& info, const std::string& from);
  void Add(const ControllerInfo& info, const std::string& from);
  void AddLibrary(std::shared_ptr<const PluginLibrary> library, const std::string& origin);
  void AddKinds(const std::shared_ptr<const PluginLibrary>& library, const std::string& origin);
  std::string OriginOf(const std::string& kind) const;
  void Sort();

  std::vector<ObserverInfo> observers_;
  std::vector<ControllerInfo> controllers_;
  std::vector<std::shared_ptr<const PluginLibrary>> libraries_;
  std::vector<std::pair<std::string, const PluginLibrary*>> kind_library_;
  std::vector<std::shared_ptr<const PluginLibrary>> in_process_;  // WithLibrary's, kept alive
};

}  // namespace armbench
