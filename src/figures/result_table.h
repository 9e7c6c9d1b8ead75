// SPDX-License-Identifier: MIT
// A table of a result as a paper prints it: labelled columns with their units, one row per
// item (a joint, a claim), each numeric cell the metrics.json value it shows (its path), with
// its 95 % interval and the paper's value where there is one. A study declares its tables
// (StudyInfo::tables); the same table is shown on report.html (3-4 significant digits, every
// number tagged with its path) and written to DIR/tables/ as CSV (every digit) and as a LaTeX
// booktabs table (4 significant digits, intervals as "12.11 [12.10, 12.12]").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace armbench::figures {

struct TableCell {
  std::string text;  // a text cell (a label, a verdict, a list), shown as is
  bool number = false;
  double value = 0;
  std::string path;  // metrics.json path of value
  bool interval = false;
  double low = 0, high = 0;
  std::string low_path, high_path;
  bool has_paper = false;
  double paper = 0;
  std::string paper_path;  // where metrics.json holds the paper's value
  std::string verdict;     // colours the cell on the page ("reproduced", "contradicted", ...)
  // A round-off check's largest deviation of a perturbed copy from the value (shown as
  // "± 0.0012"), a lower bound on the cell's round-off sensitivity.
  bool has_deviation = false;
  double deviation = 0;
};

struct ResultTable {
  std::string id;     // file stem in DIR/tables/ (letters, digits, '_')
  std::string title;  // the caption
  std::string note;   // under the table: the interval notation, what a column means
  std::vector<std::string> header;  // column headings, units in them ("linear [N m]")
  std::vector<std::vector<TableCell>> rows;
};

// Cells read from metrics.json at `path`: a number (text "-" when it is not one); an
// interval cell {mean, ci95: [low, high] | null} (studies/interval_json.h); a text.
TableCell NumberAt(const nlohmann::json& metrics, const std::string& path);
TableCell IntervalAt(const nlohmann::json& metrics, const std::string& path);
TableCell Text(const std::string& text);
// Adds the paper's value at `path` of metrics.json to a cell (nothing when it is not a number).
TableCell WithPaper(TableCell c, const nlohmann::json& metrics, const std::string& path);

// Adds the largest deviation from the cell's value over a round-off check's copies, read from
// `figures` ({"<cell path>": {value, min, max}}; nothing when the cell is not there).
TableCell WithDeviation(TableCell c, const nlohmann::json& figures);

// The value at a path like "table2_ensemble.max_error.linear[0].mean"; nullptr when absent.
const nlohmann::json* JsonAt(const nlohmann::json& root, const std::string& path);

// `digits` significant digits, "-0" as "0", NaN / inf spelled out.
std::string Significant(double v, int digits = 4);

std::string TableHtml(const ResultTable& t);
// Header row, then one row per table row; a numeric column becomes up to five CSV columns:
// the value, "<heading> ci95 low", "<heading> ci95 high", "<heading> paper" and "<heading>
// roundoff deviation" (each only when some cell of the column has it), every number in its
// shortest round-trip form.
std::string TableCsv(const ResultTable& t);
std::string TableLatex(const ResultTable& t);

}  // namespace armbench::figures
