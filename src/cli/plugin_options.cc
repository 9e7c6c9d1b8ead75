// SPDX-License-Identifier: MIT
#include "cli/plugin_options.h"

#include "studies/study.h"

namespace armbench {

void AddPluginOption(CLI::App* app, std::vector<std::string>& paths) {
  app->add_option("--plugin", paths,
                  "load observer / controller kinds from a shared library built against "
                  "include/armbench/plugin.h (repeatable; docs/plugins-sdk.md)");
}

std::shared_ptr<const StudyCatalog> CatalogWithPlugins(const std::vector<std::string>& paths) {
  if (paths.empty()) return RegisteredStudyCatalog();
  std::vector<std::string> origins;
  for (const std::string& p : paths) origins.push_back("--plugin " + p);
  auto catalog = std::make_shared<StudyCatalog>(*RegisteredStudyCatalog());
  catalog->plugins = PluginCatalog::WithLibraries(PluginCatalog::Builtins(), paths, origins);
  return catalog;
}

}  // namespace armbench
