// SPDX-License-Identifier: MIT
// A numeric CSV file (header row, then rows of numbers) read into columns, as the figures read
// a result directory's timeseries.csv and summary.csv. Values are parsed with strtod, which
// reads back the shortest round-trip form armbench writes exactly.
#pragma once

#include <string>
#include <vector>

namespace armbench::figures {

class CsvTable {
 public:
  // Throws InputError naming the file when it cannot be read or a row is malformed. Non-numeric
  // cells (e.g. a sweep's labels) are kept as text; their numeric value is NaN.
  static CsvTable Read(const std::string& path);

  bool Has(const std::string& column) const { return Index(column) >= 0; }
  int Index(const std::string& column) const;  // -1 if absent
  // Column by name; throws InputError naming the file when absent.
  const std::vector<double>& Col(const std::string& column) const;
  const std::vector<std::string>& Text(const std::string& column) const;
  size_t rows() const { return rows_; }
  const std::vector<std::string>& names() const { return names_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> cols_;
  std::vector<std::vector<std::string>> text_;
  size_t rows_ = 0;
};

}  // namespace armbench::figures
