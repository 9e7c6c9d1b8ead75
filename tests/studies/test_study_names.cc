// SPDX-License-Identifier: MIT
// Studies own their names: the generic layers above the engine (src/figures/, src/cli/) name no
// registered study and no registered plugin in a string literal, and include nothing from a
// study's own folder (src/studies/<name>/). What a study or plugin adds reaches them through its
// declaration (StudyInfo, the plugin tables). The names come from the registries, so a new study
// or plugin is checked without editing this test.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "build_info.h"
#include "cli_support.h"
#include "controllers/registry.h"
#include "observers/registry.h"
#include "references/reference.h"
#include "scenario/schema.h"
#include "studies/study.h"

namespace armbench::test_study_names {
namespace {

namespace fs = std::filesystem;

// Words that are scenario fields or sections as well (the `sweep` section, the `report`
// default "none") are the scenario format's, not a study's: a generic layer may name them.
std::set<std::string> ScenarioWords() {
  std::set<std::string> words;
  for (const auto& section : ScenarioSchema(RegisteredStudyCatalog())) {
    std::string path = section.path;
    for (char& c : path)
      if (c == '.' || c == '[' || c == ']') c = ' ';
    std::istringstream parts(path);
    for (std::string w; parts >> w;) words.insert(w);
    for (const auto& f : section.fields) {
      words.insert(f.name);
      if (f.default_value.is_string()) words.insert(f.default_value.get<std::string>());
    }
  }
  return words;
}

std::set<std::string> OwnedNames() {
  std::set<std::string> names;
  for (const auto& s : StudyRegistry()) names.insert(s.name);
  for (const auto& o : ObserverRegistry()) names.insert(o.name);
  for (const auto& c : ControllerRegistry()) names.insert(c.name);
  for (const auto& r : ReferenceRegistry()) names.insert(r.name);
  for (const auto& w : ScenarioWords()) names.erase(w);
  return names;
}

// The claim: every string literal of src/figures/ and src/cli/ is no registered study or plugin
// name, nor a metrics.json path under one ("<name>.<key>"), and no #include reaches into a
// study's folder. Fails naming the file, the line and the literal.
TEST(StudyNames, FiguresAndCliNameNoStudyOrPlugin) {
  const fs::path src = fs::path(ARMBENCH_SOURCE_DIR) / "src";
  const std::set<std::string> names = OwnedNames();
  ASSERT_GE(names.size(), 8u);  // the registries were read
  std::set<std::string> study_folders;
  for (const auto& e : fs::directory_iterator(src / "studies"))
    if (e.is_directory()) study_folders.insert(e.path().filename().string());
  ASSERT_FALSE(study_folders.empty());
  const std::regex literal(R"re("((?:[^"\\\n]|\\.)*)")re");
  const std::regex include(R"re(^\s*#\s*include\s+"studies/([^/"]+)/)re");
  int files = 0;
  for (const char* layer : {"figures", "cli"})
    for (const auto& e : fs::recursive_directory_iterator(src / layer)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".cc" && ext != ".h") continue;
      ++files;
      std::istringstream text(testing::ReadFile(e.path().string()));
      int n = 0;
      for (std::string line; std::getline(text, line);) {
        ++n;
        const std::string where =
            e.path().lexically_relative(src).string() + ":" + std::to_string(n);
        std::smatch inc;
        if (std::regex_search(line, inc, include)) {
          EXPECT_FALSE(study_folders.count(inc[1].str()))
              << where << " includes from src/studies/" << inc[1].str() << "/";
        }
        const size_t comment = line.find("//");
        for (auto it = std::sregex_iterator(line.begin(), line.end(), literal);
             it != std::sregex_iterator(); ++it) {
          if (comment != std::string::npos && static_cast<size_t>(it->position()) > comment &&
              line.rfind('"', comment) == std::string::npos)
            break;  // a comment's quotation
          const std::string s = (*it)[1].str();
          const std::string head = s.substr(0, s.find('.'));
          EXPECT_FALSE(names.count(head)) << where << " names \"" << s << "\"";
        }
      }
    }
  EXPECT_GT(files, 20);
}

}  // namespace
}  // namespace armbench::test_study_names
