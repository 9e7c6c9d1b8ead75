// SPDX-License-Identifier: MIT
// Outputs explain themselves: on the REAL output of every committed scenario, metrics.json
// matches docs/metrics.schema.json (checked with Debian's python3-jsonschema), every number in
// it has a unit in its "units" map (and every unit names a field that some committed scenario
// writes), and every CSV column it writes is documented in docs/outputs.md. One case per
// committed scenario (named by it), so each run has its own timeout.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "build_info.h"
#include "cli_support.h"

namespace armbench::test_output_docs {
namespace {

using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using nlohmann::json;
namespace fs = std::filesystem;

const std::string kSource = ARMBENCH_SOURCE_DIR;

// The committed scenarios, by name.
std::vector<std::string> CommittedScenarios() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kSource + "/scenarios"))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Each case runs one committed scenario as committed, but two that are long for the per-test
// timeout with the same files, columns and keys: the 144-run noise study runs 2 of its 8 seeds for
// 2 s of its 20 s
// (--sweep-series for the children's series), the 500-run random setpoints 4 draws of 100.
std::string Shortened(const std::string& name) {
  if (name == "er3_noise_study")
    return " --set duration=2 --set ensemble.seeds=2 --sweep-series --jobs 2";
  if (name == "arm3_random_setpoints") return " --set ensemble.setpoints.draws=4 --jobs 2";
  return "";
}

class OutputDocs : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    name_ = GetParam();
    const std::string extra = Shortened(name_);
    auto r = RunArmbench("run " + kSource + "/scenarios/" + name_ + ".json --out " +
                         (dir_ / name_) + " --quiet" + extra);
    ASSERT_EQ(r.exit_code, 0) << name_ << ": " << r.err;
  }
  std::vector<fs::path> Files(const std::string& filename) const {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(dir_.path()))
      if (e.path().filename() == filename) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
  }
  void MetricsMatchTheSchema();
  void EveryNumberHasAUnit();
  void EveryUnitIsWrittenBySomeScenario();
  void EveryCsvColumnIsDocumented();
  ScratchDir dir_;
  std::string name_;
  std::set<std::string> used_units_;  // the units keys this scenario's numbers use
};

void OutputDocs::MetricsMatchTheSchema() {
  std::string args;
  int top = 0, child = 0;
  for (const fs::path& f : Files("metrics.json")) {
    const bool is_top = f.parent_path().parent_path() == dir_.path();
    args += std::string(" '") + (is_top ? "top:" : "run:") + f.string() + "'";
    (is_top ? top : child)++;
  }
  EXPECT_EQ(top, 1);
  // A variant writes its own metrics.json (a sweep child only its row of summary.csv, an
  // ensemble's members their rows of ensemble.csv).
  const json sc = json::parse(ReadFile(dir_ / (name_ + "/scenario.json")));
  const bool per_variant = sc.contains("variants") && !sc.contains("ensemble");
  EXPECT_EQ(child, per_variant ? static_cast<int>(sc["variants"].size()) : 0);
  const std::string cmd = "/usr/bin/python3 " + kSource + "/tests/validate_metrics_schema.py " +
                          kSource + "/docs/metrics.schema.json" + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof(buf), p)) out.append(buf, n);
  const int status = pclose(p);
  EXPECT_EQ(status, 0) << out;
}

// Does the units key "a.*.b" name the field path "a.x.b"?
bool Matches(const std::string& pattern, const std::string& path) {
  std::string re;
  for (char c : pattern)
    re += c == '*' ? std::string("[^.]+") : c == '.' ? "\\." : std::string(1, c);
  return std::regex_match(path, std::regex(re));
}

// Every numeric leaf of `j` (arrays are one field) as its dotted path.
void NumericPaths(const json& j, const std::string& path, std::set<std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      NumericPaths(it.value(), path.empty() ? it.key() : path + "." + it.key(), out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i)
      if (j[i].is_object() || j[i].is_array())
        NumericPaths(j[i], path + "." + std::to_string(i), out);
      else if (j[i].is_number())
        out.insert(path);
  } else if (j.is_number()) {
    out.insert(path);
  }
}

void OutputDocs::EveryNumberHasAUnit() {
  {
    const json m = json::parse(ReadFile(dir_ / (name_ + "/metrics.json")));
    ASSERT_TRUE(m.contains("units")) << name_;
    const json& units = m["units"];
    std::set<std::string> paths;
    if (m.contains("runs")) {
      for (auto it = m["runs"].begin(); it != m["runs"].end(); ++it)
        NumericPaths(it.value(), "", paths);
      if (m.contains("report")) NumericPaths(m["report"], "report", paths);
    } else {
      json run = m;
      run.erase("units");
      run.erase("invocation");
      NumericPaths(run, "", paths);
    }
    for (const std::string& p : paths) {
      bool found = false;
      // An ensemble statistic (mean, sd, se, ci95 of a figure over replicates) has the unit of
      // the figure itself; its n is a count. "figures.<figure path>" names the figure.
      static const std::regex stat(R"((.*)\.(mean|sd|se|ci95|n)$)");
      std::smatch m;
      std::string field = p;
      if (std::regex_match(p, m, stat)) {
        if (m[2] == "n") continue;
        field = std::regex_replace(std::string(m[1]), std::regex(R"((\[[0-9]+\]|\.[0-9]+)$)"), "");
        if (field.rfind("figures.", 0) == 0) field = field.substr(8);
      }
      for (auto it = units.begin(); it != units.end(); ++it)
        if (Matches(it.key(), field)) {
          found = true;
          used_units_.insert(it.key());
        }
      EXPECT_TRUE(found) << name_ << ": metrics.json field " << p
                         << " has no unit (add it to src/runner/metric_units.cc)";
    }
  }
}

// A unit that no committed scenario writes is stale. Each case leaves the units map and the
// keys its scenario used in the build tree (beside the armbench it ran); the check over all
// scenarios runs in every case that finds every scenario's file fresh (newer than armbench
// and than the scenario file: the same armbench on the same scenario writes the same numbers),
// so in a whole ctest run the last case to finish checks the union.
void OutputDocs::EveryUnitIsWrittenBySomeScenario() {
  const fs::path store = fs::path(ARMBENCH_EXE).parent_path() / "test_output_docs_units";
  fs::create_directories(store);
  const json m = json::parse(ReadFile(dir_ / (name_ + "/metrics.json")));
  {
    const fs::path tmp = store / (name_ + ".json.tmp");
    std::ofstream(tmp) << json{{"units", m["units"]}, {"used", used_units_}}.dump();
    fs::rename(tmp, store / (name_ + ".json"));
  }
  std::set<std::string> used;
  json units;
  for (const std::string& s : CommittedScenarios()) {
    const fs::path f = store / (s + ".json");
    std::error_code ec;
    const auto t = fs::last_write_time(f, ec);
    if (ec || t < fs::last_write_time(ARMBENCH_EXE) ||
        t < fs::last_write_time(kSource + "/scenarios/" + s + ".json")) {
      std::printf("(units over all scenarios: checked by the case of %s when it has run)\n",
                  s.c_str());
      return;
    }
    const json j = json::parse(ReadFile(f.string()));
    units = j["units"];
    for (const auto& k : j["used"]) used.insert(k.get<std::string>());
  }
  for (auto it = units.begin(); it != units.end(); ++it)
    EXPECT_TRUE(used.count(it.key()))
        << "units names " << it.key() << ", which no committed scenario writes";
}

// The section of docs/outputs.md headed "## <file>".
std::string Section(const std::string& doc, const std::string& file) {
  const size_t start = doc.find("\n## " + file + "\n");
  if (start == std::string::npos) return "";
  return doc.substr(start, doc.find("\n## ", start + 1) - start);
}

std::vector<std::string> HeaderOf(const fs::path& csv) {
  const std::string text = ReadFile(csv.string());
  std::vector<std::string> cols;
  std::stringstream ss(text.substr(0, text.find('\n')));
  for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
  return cols;
}

void OutputDocs::EveryCsvColumnIsDocumented() {
  const std::string doc = ReadFile(kSource + "/docs/outputs.md");
  int checked = 0;
  for (const char* file :
       {"timeseries.csv", "fig3_error_histograms.csv", "fig4_velocity.csv", "summary.csv"}) {
    const std::string section = Section(doc, file);
    ASSERT_FALSE(section.empty()) << "docs/outputs.md has no section '## " << file << "'";
    for (const fs::path& csv : Files(file)) {
      // The observer ids and sweep axes of the scenario that wrote it.
      const json sc = json::parse(ReadFile((csv.parent_path() / "scenario.json").string()));
      std::set<std::string> ids, axes;
      for (const auto& o : sc["observers"]) ids.insert(o["id"].get<std::string>());
      if (sc.contains("sweep"))
        for (const auto& a : sc["sweep"]["axes"]) axes.insert(a["name"].get<std::string>());
      for (std::string col : HeaderOf(csv)) {
        ++checked;
        if (axes.count(col)) col = "<axis>";
        const size_t dot = col.find('.');
        if (dot != std::string::npos && ids.count(col.substr(0, dot)) &&
            file != std::string("fig4_velocity.csv"))
          col = "<id>" + col.substr(dot);
        col = std::regex_replace(col, std::regex("([A-Za-z_])[0-9]+$"), "$1<i>");
        EXPECT_NE(section.find("| `" + col + "` |"), std::string::npos)
            << csv.string() << ": column pattern " << col << " is not in docs/outputs.md ## "
            << file;
      }
    }
  }
  // Every run but an ensemble of single runs writes timeseries.csv or summary.csv.
  const json sc = json::parse(ReadFile(dir_ / (name_ + "/scenario.json")));
  if (!sc.contains("ensemble") || sc.contains("sweep")) {
    EXPECT_GT(checked, 0) << "no CSV written";
  }
}

// On this committed scenario's real output: metrics.json matches docs/metrics.schema.json,
// every number has a unit (and every unit is written by some scenario), and every CSV column
// is documented in docs/outputs.md.
TEST_P(OutputDocs, ExplainThemselves) {
  {
    SCOPED_TRACE("metrics.json against docs/metrics.schema.json");
    MetricsMatchTheSchema();
  }
  {
    SCOPED_TRACE("units of metrics.json");
    EveryNumberHasAUnit();
    EveryUnitIsWrittenBySomeScenario();
  }
  {
    SCOPED_TRACE("CSV columns in docs/outputs.md");
    EveryCsvColumnIsDocumented();
  }
}

// The committed scenarios the OutputDocs cases are made from are found, at least 8: a wrong
// path would otherwise leave no case at all, and nothing would fail.
TEST(OutputDocsScenarios, AreThere) { EXPECT_GE(CommittedScenarios().size(), 8u); }

INSTANTIATE_TEST_SUITE_P(Committed, OutputDocs, ::testing::ValuesIn(CommittedScenarios()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string label;
                           for (char c : info.param)
                             label += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return label;
                         });

}  // namespace
}  // namespace armbench::test_output_docs
