// SPDX-License-Identifier: MIT
// Prints a libFuzzer dictionary (-dict=) of every scenario field name, section, plugin kind,
// plugin parameter and choice, from the same tables the validator uses, so the dictionary
// never drifts from the schema. tools/fuzz.sh writes it into build-fuzz/ before fuzzing.
#include <cstdio>
#include <set>
#include <string>

#include "controllers/registry.h"
#include "fuzz_harness.h"
#include "observers/registry.h"
#include "references/reference.h"
#include "scenario/schema.h"
#include "studies/study.h"

namespace {

using Tokens = std::set<std::string>;

void AddParams(const std::vector<armbench::ParamSpec>& params, Tokens& tokens) {
  for (const auto& p : params) {
    tokens.insert("\"" + p.name + "\":");
    for (const auto& c : p.choices) tokens.insert("\"" + c + "\"");
  }
}

template <class Table>
void AddFamily(const Table& table, Tokens& tokens) {
  for (const auto& info : table) {
    tokens.insert(std::string("\"") + info.name + "\"");
    AddParams(info.params(), tokens);
  }
}

}  // namespace

int main() {
  Tokens tokens;
  for (const auto& s : armbench::ScenarioSchema(armbench::RegisteredStudyCatalog())) {
    AddParams(s.fields, tokens);
    for (const auto& sub : s.subsections) tokens.insert("\"" + sub + "\":");
  }
  AddFamily(armbench::ControllerRegistry(), tokens);
  AddFamily(armbench::ObserverRegistry(), tokens);
  AddFamily(armbench::ReferenceRegistry(), tokens);
  for (const char* t : {"\n--set ", "[*]", ".*.", "[0]", "=", "-1", "0", "null", "true", "[]", "{}",
                        "\"sweep\": {\"axes\": [{\"name\": \"a\", \"paths\": [\"seed\"], \"values\": [1, 2]}]}",
                        "\"variants\": [{\"name\": \"a\", \"set\": {\"observers\": []}}]",
                        "\"observers\": []"})
    tokens.insert(t);
  for (const std::string& n : armbench::fuzz::ExtremeNumbers()) tokens.insert(n);
  for (const auto& t : tokens) {
    std::string escaped;
    for (char c : t) {
      if (c == '"' || c == '\\') escaped += '\\';
      if (c == '\n')
        escaped += "\\x0A";
      else
        escaped += c;
    }
    std::printf("\"%s\"\n", escaped.c_str());
  }
  return 0;
}
