// SPDX-License-Identifier: MIT
#include "figures/csv_table.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace armbench::figures {
namespace {

std::vector<std::string> SplitComma(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

CsvTable CsvTable::Read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot read the file");
  CsvTable t;
  t.path_ = path;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "", "expected a header row, file is empty");
  t.names_ = SplitComma(line);
  t.cols_.resize(t.names_.size());
  t.text_.resize(t.names_.size());
  long row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    std::vector<std::string> cells = SplitComma(line);
    if (cells.size() != t.names_.size())
      throw InputError(path, "row " + std::to_string(row),
                       "expected " + std::to_string(t.names_.size()) + " cells, got " +
                           std::to_string(cells.size()));
    for (size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      const bool numeric = !cells[c].empty() && end && *end == '\0';
      t.cols_[c].push_back(numeric ? v : std::nan(""));
      t.text_[c].push_back(cells[c]);
    }
    ++t.rows_;
  }
  return t;
}

int CsvTable::Index(const std::string& column) const {
  for (size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == column) return static_cast<int>(i);
  return -1;
}

const std::vector<double>& CsvTable::Col(const std::string& column) const {
  const int i = Index(column);
  if (i < 0) throw InputError(path_, column, "expected this column, it is missing");
  return cols_[i];
}

const std::vector<std::string>& CsvTable::Text(const std::string& column) const {
  const int i = Index(column);
  if (i < 0) throw InputError(path_, column, "expected this column, it is missing");
  return text_[i];
}

}  // namespace armbench::figures
