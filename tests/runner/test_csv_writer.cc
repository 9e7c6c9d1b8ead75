// SPDX-License-Identifier: MIT
// timeseries.csv: every number in the shortest form that reads back to the same double, the
// header and row selection as documented, and a failing write reported, never a silently
// truncated file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "runner/csv_writer.h"

namespace armbench::test_csv_writer {
namespace {

Record MakeRecord(long rows, int n) {
  Record r;
  r.layout = RecordLayout::Make(n, {"obs"}, {"v"});
  r.rows = rows;
  r.data.resize(static_cast<size_t>(rows) * r.layout.cols);
  return r;
}

std::string ScratchPath(const std::string& name) {
  return ::testing::TempDir() + "armbench_csv_" + std::to_string(getpid()) + "_" + name;
}

// Significant digits of a decimal number ("-1.250e-07" -> 3, "100" -> 1, "0.0012" -> 2).
int SignificantDigits(const std::string& cell) {
  std::string digits;
  for (char ch : cell.substr(0, cell.find_first_of("eE")))
    if (ch >= '0' && ch <= '9') digits += ch;
  const size_t first = digits.find_first_not_of('0');
  if (first == std::string::npos) return 1;
  return static_cast<int>(digits.find_last_not_of('0') - first + 1);
}

std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// Every number of a several-MiB record (zeros, denormals, extremes) reads back from the CSV
// bitwise equal, in its shortest form: with one significant digit fewer it would not.
TEST(CsvWriter, ShortestExactRoundTrip) {
  Record r = MakeRecord(3000, 6);  // several MiB: crosses the write buffer many times
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-320, 308);
  for (size_t i = 0; i < r.data.size(); ++i)
    r.data[i] = std::ldexp(mantissa(rng), exponent(rng) / 4 * (i % 5 == 0 ? 4 : 1));
  r.data[0] = 0.0;
  r.data[1] = -0.0;
  r.data[2] = std::numeric_limits<double>::denorm_min();
  r.data[3] = -std::numeric_limits<double>::max();
  r.data[4] = 0.1;
  r.data[5] = 100000.0;  // "1e+05": shorter than "100000"
  const std::string path = ScratchPath("roundtrip.csv");
  WriteTimeseriesCsv(r, 1, path);
  const auto rows = ReadCsv(path);
  ASSERT_EQ(rows.size(), 3001u);
  ASSERT_EQ(rows[0], r.layout.names);
  EXPECT_EQ(rows[1][0], "0");
  EXPECT_EQ(rows[1][1], "-0");
  EXPECT_EQ(rows[1][4], "0.1");
  EXPECT_EQ(rows[1][5], "1e+05");
  for (long k = 0; k < r.rows; ++k) {
    ASSERT_EQ(rows[k + 1].size(), static_cast<size_t>(r.layout.cols));
    for (int c = 0; c < r.layout.cols; ++c) {
      const std::string& cell = rows[k + 1][c];
      ASSERT_EQ(std::strtod(cell.c_str(), nullptr), r.At(k, c)) << cell;
      // Shortest: with one significant digit fewer the number no longer reads back. (A large
      // integer in fixed form carries all its digits, so only forms with a point or exponent.)
      const int digits = SignificantDigits(cell);
      if (digits > 1 && cell.find_first_of(".e") != std::string::npos) {
        char fewer[64];
        std::snprintf(fewer, sizeof(fewer), "%.*e", digits - 2, r.At(k, c));
        ASSERT_NE(std::strtod(fewer, nullptr), r.At(k, c)) << cell << " vs " << fewer;
      }
    }
  }
  std::remove(path.c_str());
}

// With every = 3 a 10-row record gives the header (t, q1, ...) and rows 0, 3, 6 and 9.
TEST(CsvWriter, WritesTheHeaderAndEveryNthRow) {
  Record r = MakeRecord(10, 2);
  for (long k = 0; k < r.rows; ++k) r.Row(k)[0] = 0.5 * k;
  const std::string path = ScratchPath("every.csv");
  WriteTimeseriesCsv(r, 3, path);
  const auto rows = ReadCsv(path);
  ASSERT_EQ(rows.size(), 5u);  // header + rows 0, 3, 6, 9
  EXPECT_EQ(rows[0][0], "t");
  EXPECT_EQ(rows[0][1], "q1");
  EXPECT_EQ(rows[1][0], "0");
  EXPECT_EQ(rows[2][0], "1.5");
  EXPECT_EQ(rows[4][0], "4.5");
  std::remove(path.c_str());
}

// A write that fails past the buffer (/dev/full) throws "/dev/full: cannot write"; an
// unopenable path throws too.
TEST(CsvWriter, FailingWriteNamesTheFile) {
  Record r = MakeRecord(20000, 6);  // more than one buffer: the failure is in a write(2)
  if (access("/dev/full", W_OK) == 0) {
    try {
      WriteTimeseriesCsv(r, 1, "/dev/full");
      ADD_FAILURE() << "no error writing to /dev/full";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("/dev/full: cannot write"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW(WriteTimeseriesCsv(r, 1, "/nonexistent-dir/timeseries.csv"), std::runtime_error);
}

}  // namespace
}  // namespace armbench::test_csv_writer
