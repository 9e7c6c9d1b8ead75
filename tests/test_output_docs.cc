// Outputs explain themselves: on the REAL output of every committed scenario, metrics.json
// matches docs/metrics.schema.json (checked with Debian's python3-jsonschema), every number in
// it has a unit in its "units" map (and every unit names a field that exists), and every CSV
// column it writes is documented in docs/outputs.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "build_info.h"
#include "cli_support.h"

namespace armbench {
namespace {

using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using nlohmann::json;
namespace fs = std::filesystem;

const std::string kSource = ARMBENCH_SOURCE_DIR;

// Every committed scenario, run once for the whole suite. The 18-run noise study runs 2 s of
// its 20 s (same scenario, same columns and keys; --sweep-series for the children's series).
class OutputDocs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir;
    for (const auto& e : fs::directory_iterator(kSource + "/scenarios")) {
      const std::string name = e.path().stem().string();
      const std::string extra =
          name == "er3_noise_study" ? " --set duration=2 --sweep-series --jobs 2" : "";
      auto r =
          RunArmbench("run " + e.path().string() + " --out " + (*dir_ / name) + " --quiet" + extra);
      ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
      names_.push_back(name);
    }
    std::sort(names_.begin(), names_.end());
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::vector<fs::path> Files(const std::string& filename) {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(dir_->path()))
      if (e.path().filename() == filename) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
  }
  void MetricsMatchTheSchema();
  void EveryNumberHasAUnit();
  void EveryCsvColumnIsDocumented();
  static ScratchDir* dir_;
  static std::vector<std::string> names_;
};
ScratchDir* OutputDocs::dir_ = nullptr;
std::vector<std::string> OutputDocs::names_;

void OutputDocs::MetricsMatchTheSchema() {
  std::string args;
  int top = 0, child = 0;
  for (const fs::path& f : Files("metrics.json")) {
    const bool is_top = f.parent_path().parent_path() == dir_->path();
    args += std::string(" '") + (is_top ? "top:" : "run:") + f.string() + "'";
    (is_top ? top : child)++;
  }
  EXPECT_EQ(top, static_cast<int>(names_.size()));
  EXPECT_GE(child, 18);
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
  std::set<std::string> used;
  json units;
  for (const std::string& name : names_) {
    const json m = json::parse(ReadFile(*dir_ / (name + "/metrics.json")));
    ASSERT_TRUE(m.contains("units")) << name;
    units = m["units"];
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
          used.insert(it.key());
        }
      EXPECT_TRUE(found) << name << ": metrics.json field " << p
                         << " has no unit (add it to src/runner/metric_units.cc)";
    }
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
  EXPECT_GT(checked, 500);
}

// One test (one process): the runs are shared, and each check names what it found.
TEST_F(OutputDocs, CommittedScenariosExplainThemselves) {
  EXPECT_GE(names_.size(), 8u);
  {
    SCOPED_TRACE("metrics.json against docs/metrics.schema.json");
    MetricsMatchTheSchema();
  }
  {
    SCOPED_TRACE("units of metrics.json");
    EveryNumberHasAUnit();
  }
  {
    SCOPED_TRACE("CSV columns in docs/outputs.md");
    EveryCsvColumnIsDocumented();
  }
}

}  // namespace
}  // namespace armbench
