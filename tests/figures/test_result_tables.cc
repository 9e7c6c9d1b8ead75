// SPDX-License-Identifier: MIT
// DIR/tables/: each table a study declares, as CSV holding every digit of metrics.json and as
// a LaTeX booktabs table with balanced syntax (compiled when a TeX engine is installed).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"

namespace armbench::test_result_tables {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using testing::ReadFile;
using testing::RunArmbench;
using testing::ScratchDir;

// A CSV file as rows of fields (quoted fields may hold commas and doubled quotes).
std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(ReadFile(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row(1);
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        row.back() += '"', ++i;
      } else if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        row.emplace_back();
      } else {
        row.back() += c;
      }
    }
    rows.push_back(row);
  }
  return rows;
}

// The field of `row` under `heading` (the CSV's first row), parsed as a number.
double Field(const std::vector<std::vector<std::string>>& csv, size_t row,
             const std::string& heading) {
  for (size_t c = 0; c < csv[0].size(); ++c)
    if (csv[0][c] == heading) return std::strtod(csv.at(row)[c].c_str(), nullptr);
  ADD_FAILURE() << "no column '" << heading << "'";
  return NAN;
}

std::string TextField(const std::vector<std::vector<std::string>>& csv, size_t row,
                      const std::string& heading) {
  for (size_t c = 0; c < csv[0].size(); ++c)
    if (csv[0][c] == heading) return csv.at(row)[c];
  ADD_FAILURE() << "no column '" << heading << "'";
  return "";
}

// Balanced braces and brackets outside escapes, every \begin{x} closed by its \end{x} in order,
// booktabs rules, and every row of the tabular with as many cells as the column spec.
void ExpectWellFormedLatex(const std::string& tex, const std::string& name) {
  int braces = 0;
  for (size_t i = 0; i < tex.size(); ++i) {
    if (tex[i] == '%' && (i == 0 || tex[i - 1] != '\\')) {  // a comment to the line's end
      i = tex.find('\n', i);
      if (i == std::string::npos) break;
      continue;
    }
    if (tex[i] == '\\' && i + 1 < tex.size() &&
        std::string("{}%&_#$").find(tex[i + 1]) != std::string::npos) {
      ++i;
      continue;
    }
    braces += tex[i] == '{' ? 1 : tex[i] == '}' ? -1 : 0;
    ASSERT_GE(braces, 0) << name << " at " << i;
  }
  EXPECT_EQ(braces, 0) << name;
  std::vector<std::string> open;
  const std::regex env(R"(\\(begin|end)\{([a-z]+)\})");
  for (auto it = std::sregex_iterator(tex.begin(), tex.end(), env); it != std::sregex_iterator();
       ++it) {
    if ((*it)[1] == "begin") {
      open.push_back((*it)[2]);
    } else {
      ASSERT_FALSE(open.empty()) << name;
      EXPECT_EQ(open.back(), (*it)[2].str()) << name;
      open.pop_back();
    }
  }
  EXPECT_TRUE(open.empty()) << name;
  for (const char* rule : {"\\toprule", "\\midrule", "\\bottomrule"})
    EXPECT_NE(tex.find(rule), std::string::npos) << name << " " << rule;
  std::smatch spec;
  ASSERT_TRUE(std::regex_search(tex, spec, std::regex(R"(\\begin\{tabular\}\{([lr]+)\})")));
  const size_t columns = spec[1].length();
  const size_t from = tex.find("\\toprule"), to = tex.find("\\bottomrule");
  std::istringstream body(tex.substr(from, to - from));
  int rows = 0;
  for (std::string line; std::getline(body, line);) {
    if (line.find("\\\\") == std::string::npos) continue;
    size_t amps = 0;
    for (size_t i = 0; i < line.size(); ++i)
      amps += line[i] == '&' && (i == 0 || line[i - 1] != '\\');
    EXPECT_EQ(amps + 1, columns) << name << ": " << line;
    ++rows;
  }
  EXPECT_GE(rows, 2) << name;
}

// Compiles every table in one document when a TeX engine is installed (texlive is optional).
void CompileIfTexExists(const fs::path& tables) {
  const char* engine = nullptr;
  for (const char* e : {"/usr/bin/pdflatex", "/usr/bin/lualatex", "/usr/bin/xelatex"})
    if (fs::exists(e)) engine = e;
  if (!engine) return;
  std::string doc = "\\documentclass{article}\n\\usepackage{booktabs}\n\\begin{document}\n";
  for (const auto& e : fs::directory_iterator(tables))
    if (e.path().extension() == ".tex") doc += "\\input{" + e.path().stem().string() + "}\n";
  testing::WriteFile((tables / "all.tex").string(), doc + "\\end{document}\n");
  EXPECT_EQ(std::system(("cd " + tables.string() + " && " + engine +
                         " -interaction=nonstopmode -halt-on-error all.tex >/dev/null")
                            .c_str()),
            0);
}

void ExpectTablesWellFormed(const fs::path& tables) {
  for (const auto& e : fs::directory_iterator(tables))
    if (e.path().extension() == ".tex")
      ExpectWellFormedLatex(ReadFile(e.path().string()), e.path().filename().string());
  CompileIfTexExists(tables);
}

// Table 2 over replicates: every cell of the CSV is metrics.json's table2_ensemble value to the
// last digit (mean, interval ends, the paper's value, the paired difference, the verdict), the
// paper's value is the paper's (22.289 N m, joint 1 linear max), and the LaTeX is well formed
// and shows the mean to 4 significant digits.
TEST(Tables, Table2EnsembleEqualsMetrics) {
  ScratchDir dir;
  const auto r = RunArmbench(
      "run scenarios/er3_table2.json --seeds 3 --set duration=1 --jobs 2 "
      "--quiet --out " +
      (dir / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = json::parse(ReadFile(dir / "r/metrics.json"));
  const json& t = m["table2_ensemble"];
  for (const char* stat : {"max_error", "rms_error"}) {
    const auto csv = ReadCsv(dir / ("r/tables/table2_" + std::string(stat) + ".csv"));
    ASSERT_EQ(csv.size(), 7u) << stat;  // header and 6 joints
    for (size_t j = 0; j < 6; ++j) {
      for (const char* id : {"linear", "stsmo", "momentum"}) {
        const std::string h = std::string(id) + " [N m]";
        EXPECT_EQ(Field(csv, j + 1, h), t[stat][id][j]["mean"].get<double>()) << stat << id << j;
        EXPECT_EQ(Field(csv, j + 1, h + " ci95 low"), t[stat][id][j]["ci95"][0].get<double>());
        EXPECT_EQ(Field(csv, j + 1, h + " ci95 high"), t[stat][id][j]["ci95"][1].get<double>());
      }
      EXPECT_EQ(Field(csv, j + 1, "linear [N m] paper"),
                t["paper"][stat]["baseline"][j].get<double>());
      EXPECT_EQ(Field(csv, j + 1, "stsmo - linear [N m]"),
                t[stat]["difference"]["stsmo"][j]["mean"].get<double>());
      EXPECT_EQ(Field(csv, j + 1, "improvement [%]"),
                t[stat]["improvement_percent"][j]["mean"].get<double>());
      EXPECT_EQ(TextField(csv, j + 1, "verdict (stsmo below linear)"),
                t[stat]["verdict"][j].get<std::string>());
    }
  }
  EXPECT_EQ(t["paper"]["max_error"]["baseline"][0].get<double>(), 22.289);
  const std::string tex = ReadFile(dir / "r/tables/table2_max_error.tex");
  char mean[32];
  std::snprintf(mean, sizeof(mean), "%#.4g", t["max_error"]["linear"][0]["mean"].get<double>());
  EXPECT_NE(tex.find(std::string(mean) + " ["), std::string::npos) << mean << "\n" << tex;
  EXPECT_NE(tex.find("(22.29)"), std::string::npos) << tex;
  ExpectTablesWellFormed(dir / "r/tables");
}

// The controller draws: each claim's rate and Wilson interval and each controller's headline
// metrics over the draws, every CSV cell equal to metrics.json.
TEST(Tables, ControllerDrawsEqualMetrics) {
  ScratchDir dir;
  const auto r = RunArmbench(
      "run scenarios/arm3_random_setpoints.json --set ensemble.setpoints.draws=3 --set "
      "duration=3 --jobs 2 --quiet --out " +
      (dir / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = json::parse(ReadFile(dir / "r/metrics.json"));
  const json& claims = m["report"]["claims"];
  const auto csv = ReadCsv(dir / "r/tables/claims_over_draws.csv");
  ASSERT_EQ(csv.size(), claims.size() + 1);
  for (size_t i = 0; i < claims.size(); ++i) {
    EXPECT_EQ(TextField(csv, i + 1, "claim"), claims[i]["id"].get<std::string>());
    EXPECT_EQ(Field(csv, i + 1, "fraction"), claims[i]["fraction"].get<double>());
    EXPECT_EQ(Field(csv, i + 1, "fraction ci95 low"), claims[i]["wilson95"][0].get<double>());
    EXPECT_EQ(Field(csv, i + 1, "fraction ci95 high"), claims[i]["wilson95"][1].get<double>());
    EXPECT_EQ(Field(csv, i + 1, "holds on"), claims[i]["holds"].get<double>());
    EXPECT_EQ(TextField(csv, i + 1, "verdict"), claims[i]["verdict"].get<std::string>());
  }
  const auto runs = ReadCsv(dir / "r/tables/controllers_over_draws.csv");
  ASSERT_EQ(runs.size(), 1u + 5 * 3);  // five controllers x three joints
  for (size_t row = 1; row < runs.size(); ++row) {
    const std::string c = TextField(runs, row, "controller");
    const int j = std::stoi(TextField(runs, row, "joint")) - 1;
    const json& f = m["runs"][c]["figures"]["setpoint.iae[" + std::to_string(j) + "]"];
    EXPECT_EQ(Field(runs, row, "iae [rad s]"), f["mean"].get<double>()) << c << j;
    EXPECT_EQ(Field(runs, row, "iae [rad s] ci95 low"), f["ci95"][0].get<double>()) << c << j;
  }
  ExpectTablesWellFormed(dir / "r/tables");
}

// Over replicates the paper's claims and the comparisons of further observers are two ledgers:
// metrics.json table2_ensemble.claims holds T1-T4 only, .comparisons the momentum observer's,
// and report.txt prints them apart.
TEST(Tables, ExtraObserversAreComparisons) {
  ScratchDir dir;
  const auto r = RunArmbench(
      "run scenarios/er3_table2.json --seeds 2 --set duration=1 --jobs 2 "
      "--quiet --out " +
      (dir / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = json::parse(ReadFile(dir / "r/metrics.json"));
  std::vector<std::string> claims, comparisons;
  for (const auto& c : m["table2_ensemble"]["claims"]) claims.push_back(c["id"]);
  for (const auto& c : m["table2_ensemble"]["comparisons"]) comparisons.push_back(c["id"]);
  EXPECT_EQ(claims, (std::vector<std::string>{"T1", "T2", "T3", "T4"}));
  EXPECT_EQ(comparisons, (std::vector<std::string>{"momentum.max", "momentum.rms"}));
  const std::string txt = ReadFile(dir / "r/report.txt");
  const size_t beyond = txt.find("Comparisons beyond the paper");
  ASSERT_NE(beyond, std::string::npos);
  EXPECT_GT(txt.find("momentum.max ["), beyond);
}

}  // namespace
}  // namespace armbench::test_result_tables
