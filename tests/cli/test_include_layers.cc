// SPDX-License-Identifier: MIT
// The layering of src/, checked on the includes themselves (a grep-able rule): the engine
// (runner/) reaches nothing above it (studies/, reports/, video/, figures/, cli/), scenario/
// nothing above it either (it is handed a StudyCatalog), and no two top-level folders of src/
// include each other, directly or around a circle. (That the engine also links without the
// layers above is checked by linking test_engine against armbench_engine alone.)
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "build_info.h"

namespace test_include_layers {
namespace {
namespace fs = std::filesystem;

using Graph = std::map<std::string, std::map<std::string, std::string>>;  // from -> to -> example

// Folder-to-folder include edges of src/, each with one example "file: #include line".
Graph IncludeGraph(const fs::path& src) {
  Graph g;
  const std::regex include(R"(^\s*#\s*include\s*"([^/"]+)/[^"]+")");
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    if (!e.is_regular_file()) continue;
    const std::string ext = e.path().extension().string();
    if (ext != ".h" && ext != ".cc") continue;
    const fs::path rel = fs::relative(e.path(), src);
    if (rel.begin() == rel.end() || std::next(rel.begin()) == rel.end()) continue;  // main.cc
    const std::string from = rel.begin()->string();
    std::ifstream in(e.path());
    std::string line;
    std::smatch m;
    while (std::getline(in, line)) {
      if (!std::regex_search(line, m, include)) continue;
      const std::string to = m[1];
      if (to == from || !fs::is_directory(src / to)) continue;
      g[from].emplace(to, rel.string() + ": " + line);
    }
  }
  return g;
}

// A circle of folders ("a -> b -> a"), or "" when there is none.
std::string FindCycle(const Graph& g) {
  std::map<std::string, int> state;  // 0 new, 1 on the path, 2 done
  std::vector<std::string> path;
  std::string found;
  std::function<void(const std::string&)> visit = [&](const std::string& v) {
    state[v] = 1;
    path.push_back(v);
    auto it = g.find(v);
    if (it != g.end())
      for (const auto& [w, example] : it->second) {
        if (!found.empty()) break;
        if (state[w] == 1) {
          for (auto p = std::find(path.begin(), path.end(), w); p != path.end(); ++p)
            found += *p + " -> ";
          found += w + " (e.g. " + g.at(path.back()).at(w) + ")";
        } else if (state[w] == 0) {
          visit(w);
        }
      }
    path.pop_back();
    state[v] = 2;
  };
  for (const auto& [v, edges] : g)
    if (state[v] == 0 && found.empty()) visit(v);
  return found;
}

const fs::path kSrc = fs::path(ARMBENCH_SOURCE_DIR) / "src";

// No file under src/runner/ includes a header of studies, reports, video, figures or cli.
TEST(IncludeLayers, RunnerIncludesNothingAbove) {
  const Graph g = IncludeGraph(kSrc);
  ASSERT_TRUE(g.count("runner")) << "no includes found under " << kSrc;
  for (const char* above : {"studies", "reports", "video", "figures", "cli"})
    if (g.at("runner").count(above)) ADD_FAILURE() << g.at("runner").at(above);
}

// Scenario loading is handed the studies it knows (scenario/study_catalog.h); it names none.
TEST(IncludeLayers, ScenarioIncludesNoStudy) {
  const Graph g = IncludeGraph(kSrc);
  ASSERT_TRUE(g.count("scenario")) << "no includes found under " << kSrc;
  for (const char* above : {"studies", "reports", "video", "figures", "cli", "runner"})
    if (g.at("scenario").count(above)) ADD_FAILURE() << g.at("scenario").at(above);
}

// The top-level folders of src/ do not include each other around a circle.
TEST(IncludeLayers, NoCircleBetweenTopLevelFolders) {
  const std::string cycle = FindCycle(IncludeGraph(kSrc));
  EXPECT_EQ(cycle, "") << "folders include each other around a circle";
}

// The checker itself finds what it must: a planted circle and a planted upward include.
TEST(IncludeLayers, CheckerFindsAPlantedCircle) {
  Graph g;
  g["runner"]["scenario"] = "runner/x.cc: #include \"scenario/s.h\"";
  g["scenario"]["studies"] = "scenario/s.cc: #include \"studies/t.h\"";
  EXPECT_EQ(FindCycle(g), "");
  g["studies"]["runner"] = "studies/t.cc: #include \"runner/x.h\"";
  EXPECT_NE(FindCycle(g).find("runner -> scenario -> studies -> runner"), std::string::npos)
      << FindCycle(g);
}

// The include graph of src/ sees the includes that are there: studies on runner, cli on studies.
TEST(IncludeLayers, GraphSeesRealIncludes) {
  const Graph g = IncludeGraph(kSrc);
  ASSERT_TRUE(g.count("studies"));
  EXPECT_TRUE(g.at("studies").count("runner"));  // studies sit on the engine
  EXPECT_TRUE(g.at("cli").count("studies"));
}

}  // namespace
}  // namespace test_include_layers
