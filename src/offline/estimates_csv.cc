// SPDX-License-Identifier: MIT
#include "offline/estimates_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace armbench {

namespace {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();  // a trailing empty cell
  return cells;
}

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// A whole cell as a finite number (false for text, NaN, inf, an empty cell).
bool ParseFinite(const std::string& cell, double& out) {
  const std::string s = Trim(cell);
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE && std::isfinite(out);
}

std::string CsvNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", x);
  return buf;
}

// Where each header column goes: 0 = t, 1..n = tau_hat, n+1..2n = qd_hat.
std::vector<int> HeaderSlots(const std::vector<std::string>& header, int n, const std::string& path,
                             bool& has_qd) {
  auto name_of = [n](int slot) {
    if (slot == 0) return std::string("t");
    return (slot <= n ? "tau_hat" : "qd_hat") + std::to_string(slot <= n ? slot : slot - n);
  };
  const std::string expected = "; expected " + EstimatesColumnsText(n);
  std::vector<int> slots, seen(2 * n + 1, 0);
  for (const std::string& raw : header) {
    const std::string name = Trim(raw);
    int slot = -1;
    for (int k = 0; k <= 2 * n && slot < 0; ++k)
      if (name == name_of(k)) slot = k;
    if (slot < 0) throw InputError(path, "header", "unexpected column '" + name + "'" + expected);
    if (seen[slot]++) throw InputError(path, "header", "column '" + name + "' appears twice");
    slots.push_back(slot);
  }
  has_qd = false;
  for (int k = n + 1; k <= 2 * n; ++k) has_qd |= seen[k] != 0;
  for (int k = 0; k <= (has_qd ? 2 * n : n); ++k)
    if (!seen[k])
      throw InputError(path, "header", "missing column '" + name_of(k) + "'" + expected);
  return slots;
}

}  // namespace

std::string EstimatesColumnsText(int n) {
  const std::string last = std::to_string(n);
  return "t, tau_hat1..tau_hat" + last + " and optionally all of qd_hat1..qd_hat" + last;
}

ExternalEstimates ReadEstimatesCsv(const std::string& path, const EstimatesTimeBase& run) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the estimates file");
  const int n = run.joints;
  std::string line;
  if (!std::getline(in, line))
    throw InputError(path, "", "empty; expected a header row with " + EstimatesColumnsText(n));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  bool has_qd = false;
  const std::vector<std::string> header = SplitCells(line);
  const std::vector<int> slots = HeaderSlots(header, n, path, has_qd);

  ExternalEstimates e;
  e.joints = n;
  e.tau_hat.reserve(static_cast<size_t>(run.rows) * n);
  if (has_qd) e.qd_hat.reserve(static_cast<size_t>(run.rows) * n);
  std::vector<double> row(2 * n + 1, 0.0);
  long k = 0, line_no = 1;
  const double h = run.timestep;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() && in.peek() == EOF) break;  // the final newline
    const std::string where = "line " + std::to_string(line_no);
    const std::vector<std::string> cells = SplitCells(line);
    if (cells.size() != slots.size())
      throw InputError(path, where,
                       "expected " + std::to_string(slots.size()) + " cells (as the header), got " +
                           std::to_string(cells.size()));
    for (size_t c = 0; c < cells.size(); ++c)
      if (!ParseFinite(cells[c], row[slots[c]]))
        throw InputError(path, where + ": column '" + Trim(header[c]) + "'",
                         "expected a finite number, got '" + Trim(cells[c]) + "'");
    // t of row k against the run's t_k = k h: a file of another timestep, start or run fails
    // at its first row that differs.
    const double t_k = static_cast<double>(k) * h;
    if (k < run.rows && std::fabs(row[0] - t_k) > h * 1e-3)
      throw InputError(path, where,
                       "t = " + CsvNumber(row[0]) + ": expected " + CsvNumber(t_k) +
                           " (the run's time base t_k = k x " + CsvNumber(h) +
                           " s, one row per step from t = 0); estimates of another run?");
    if (k < run.rows) {
      for (int j = 0; j < n; ++j) e.tau_hat.push_back(row[1 + j]);
      if (has_qd)
        for (int j = 0; j < n; ++j) e.qd_hat.push_back(row[1 + n + j]);
    }
    ++k;
  }
  if (k != run.rows)
    throw InputError(path, "",
                     "expected " + std::to_string(run.rows) +
                         " rows (one per step of the run: t = 0 .. " +
                         CsvNumber(static_cast<double>(run.rows - 1) * h) + " s every " +
                         CsvNumber(h) + " s), got " + std::to_string(k));
  e.rows = k;
  return e;
}

}  // namespace armbench
