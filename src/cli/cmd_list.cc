// SPDX-License-Identifier: MIT
// `armbench list`: every registered controller, observer and reference kind with its
// parameters, defaults and meaning; `--schema`: every scenario field.
#include <cstdio>

#include "cli/commands.h"
#include "references/reference.h"
#include "scenario/schema.h"
#include "studies/study.h"

namespace armbench {
namespace {

std::string DefaultText(const ParamSpec& p) {
  if (p.default_value.is_null()) return p.optional ? "(derived)" : "(required)";
  return p.default_value.dump();
}

void PrintParams(const std::vector<ParamSpec>& params) {
  for (const auto& p : params) {
    std::string type = DescribeSpec(p);
    if (!p.choices.empty()) {
      type = "one of:";
      for (const auto& c : p.choices) type += " " + c;
    }
    std::printf("    %-22s %-14s %s; %s\n", p.name.c_str(), DefaultText(p).c_str(),
                p.meaning.c_str(), type.c_str());
  }
}

// `kinds` says which library a kind came from (a built-in: none).
template <class Table>
void PrintFamily(const char* title, const Table& table, const PluginCatalog& kinds) {
  std::printf("%s:\n", title);
  for (const auto& info : table) {
    const PluginLibrary* lib = kinds.LibraryOf(info.name);
    std::printf("  %s: %s%s\n", info.name, info.summary,
                lib ? (" [plugin " + lib->path + ", version " + lib->version + "]").c_str() : "");
    PrintParams(info.params());
  }
  std::printf("\n");
}

}  // namespace

int CommandList(bool schema, const std::shared_ptr<const StudyCatalog>& catalog) {
  if (schema) {
    for (const auto& s : ScenarioSchema(catalog)) {
      std::printf("%s  (%s)\n", s.path.empty() ? "<top level>" : s.path.c_str(), s.meaning.c_str());
      PrintParams(s.fields);
      for (const auto& sub : s.subsections) std::printf("    %-22s (section)\n", sub.c_str());
    }
    return 0;
  }
  std::printf("parameter              default        meaning; type\n\n");
  const std::shared_ptr<const PluginCatalog> kinds =
      catalog->plugins ? catalog->plugins : PluginCatalog::Builtins();
  PrintFamily("controllers (controller.kind)", kinds->controllers(), *kinds);
  PrintFamily("observers (observers[].kind)", kinds->observers(), *kinds);
  PrintFamily("references (reference.kind)", ReferenceRegistry(), *kinds);
  std::printf("Every scenario field: armbench list --schema (documented in docs/scenario.md)\n");
  return 0;
}

}  // namespace armbench
