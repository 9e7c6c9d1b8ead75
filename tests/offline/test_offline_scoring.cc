// SPDX-License-Identifier: MIT
// Estimates computed outside armbench (armbench export, then armbench score) are scored by the
// code that scores a built-in observer: a built-in's own logged estimate scored offline gives
// its Table 2 row bit for bit, one run or an ensemble; every malformed estimates file or result
// directory gets one line, exit 2, and nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "build_info.h"
#include "cli_support.h"

namespace armbench::test_offline_scoring {
namespace {

namespace fs = std::filesystem;
using armbench::testing::CliResult;
using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using nlohmann::json;
using ::testing::HasSubstr;

const std::string kTable2 = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/er3_table2.json";

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  return cells;
}

std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(ReadFile(path));
  for (std::string line; std::getline(in, line);) rows.push_back(Split(line));
  return rows;
}

// The estimates file of observer `id` taken from a timeseries.csv, cells copied as written
// (shortest round-trip form, so the numbers are the logged doubles).
std::string EstimatesOf(const std::string& timeseries, const std::string& id) {
  const auto rows = ReadCsv(timeseries);
  std::vector<int> cols{0};
  std::string header = "t";
  for (const char* what : {".tau_hat", ".qd_hat"})
    for (size_t c = 0; c < rows[0].size(); ++c)
      if (rows[0][c].rfind(id + what, 0) == 0) {
        cols.push_back(static_cast<int>(c));
        header += "," + rows[0][c].substr(id.size() + 1);
      }
  std::string out = header + "\n";
  for (size_t k = 1; k < rows.size(); ++k) {
    for (size_t i = 0; i < cols.size(); ++i) out += (i ? "," : "") + rows[k][cols[i]];
    out += "\n";
  }
  return out;
}

json ReadJson(const std::string& path) { return json::parse(ReadFile(path)); }

// Claim: the linear observer's own estimates, scored offline under another name, give its
// Table 2 row (max and RMS error per joint) and its metrics bit for bit; the run's own rows
// are unchanged, so the baseline is the same run's.
TEST(OfflineScoring, OwnEstimatesGiveTable2Row) {
  ScratchDir d;
  CliResult run =
      RunArmbench("run " + kTable2 + " --set duration=1.2 --quiet --out " + (d / "run"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  WriteFile(d / "est.csv", EstimatesOf(d / "run/timeseries.csv", "linear"));
  CliResult score = RunArmbench("score " + (d / "run") + " --estimates " + (d / "est.csv") +
                                " --name lin2 --quiet --out " + (d / "scored"));
  ASSERT_EQ(score.exit_code, 0) << score.err;
  const json before = ReadJson(d / "run/metrics.json");
  const json after = ReadJson(d / "scored/metrics.json");
  for (const char* stat : {"max_error", "rms_error"}) {
    EXPECT_EQ(after["table2"]["others"]["lin2"][stat], before["table2"][stat]["linear"]) << stat;
    EXPECT_EQ(after["table2"][stat], before["table2"][stat]) << stat;
  }
  json lin = before["observers"]["linear"], lin2 = after["observers"]["lin2"];
  EXPECT_EQ(lin2["kind"], "external");
  lin.erase("kind");
  lin2.erase("kind");
  EXPECT_EQ(lin2, lin);
  EXPECT_EQ(after["tracking"], before["tracking"]);
  EXPECT_EQ(after["table2"]["claims"], before["table2"]["claims"]);
  EXPECT_THAT(score.out, HasSubstr("max error  lin2"));
  EXPECT_TRUE(fs::exists(d / "scored/report.txt"));
  EXPECT_EQ(after["offline_score"]["observer"], "lin2");
}

// Claim: exported inputs are the run's logged columns t, q_meas, tau, ref at every step.
TEST(OfflineScoring, ExportWritesTheRunsInputColumns) {
  ScratchDir d;
  ASSERT_EQ(
      RunArmbench("run " + kTable2 + " --set duration=0.6 --quiet --out " + (d / "run")).exit_code,
      0);
  CliResult ex = RunArmbench("export " + (d / "run") + " --quiet -o " + (d / "in.csv"));
  ASSERT_EQ(ex.exit_code, 0) << ex.err;
  const auto in = ReadCsv(d / "in.csv"), ts = ReadCsv(d / "run/timeseries.csv");
  ASSERT_EQ(in.size(), ts.size());
  ASSERT_EQ(in[0].size(), 1u + 3 * 6);
  EXPECT_EQ(in[0][0], "t");
  EXPECT_EQ(in[0][1], "q_meas1");
  EXPECT_EQ(in[0][7], "tau1");
  EXPECT_EQ(in[0][18], "ref6");
  for (size_t c = 0; c < in[0].size(); ++c) {
    size_t t = 0;
    while (t < ts[0].size() && ts[0][t] != in[0][c]) ++t;
    ASSERT_LT(t, ts[0].size()) << in[0][c];
    for (size_t k = 1; k < in.size(); ++k)
      ASSERT_EQ(in[k][c], ts[k][t]) << in[0][c] << " row " << k;
  }
}

// Claim: an ensemble scored offline (each replicate's own linear estimates) gives the intervals
// the run gave the linear observer, and the paired difference against the baseline is zero.
TEST(OfflineScoring, EnsembleEqualsInRunIntervals) {
  ScratchDir d;
  const std::string common = " --set duration=0.8 --quiet";
  CliResult run = RunArmbench("run " + kTable2 + common + " --seeds 3 --out " + (d / "ens"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  fs::create_directories(d / "est");
  for (int k = 1; k <= 3; ++k) {  // replicate k is the run with seed k (first_seed 1)
    const std::string one = d / ("seed" + std::to_string(k));
    ASSERT_EQ(RunArmbench("run " + kTable2 + common + " --set seed=" + std::to_string(k) +
                          " --out " + one)
                  .exit_code,
              0);
    WriteFile(d / ("est/replicate_" + std::to_string(k) + ".csv"),
              EstimatesOf(one + "/timeseries.csv", "linear"));
  }
  CliResult score = RunArmbench("score " + (d / "ens") + " --estimates " + (d / "est") +
                                " --name lin2 --quiet --out " + (d / "scored"));
  ASSERT_EQ(score.exit_code, 0) << score.err;
  const json before = ReadJson(d / "ens/metrics.json");
  const json after = ReadJson(d / "scored/metrics.json");
  int compared = 0;
  for (auto it = before["figures"].begin(); it != before["figures"].end(); ++it) {
    const std::string p = it.key();
    if (p.rfind("observers.linear.", 0) != 0 || p.find(".kind") != std::string::npos) continue;
    const std::string q = "observers.lin2." + p.substr(std::string("observers.linear.").size());
    ASSERT_TRUE(after["figures"].contains(q)) << q;
    EXPECT_EQ(after["figures"][q], it.value()) << q;
    ++compared;
  }
  EXPECT_EQ(compared, 4 * 6);  // tau/qd error max/rms per joint
  // The paper's claims are unchanged; the estimate's paired difference against the baseline
  // (itself) is zero with a zero-width interval, and it gets its own comparison lines (apart
  // from the paper's claims, as any extra observer's).
  EXPECT_EQ(after["table2_ensemble"]["claims"], before["table2_ensemble"]["claims"]);
  const json& comparisons = before["table2_ensemble"]["comparisons"];
  for (size_t i = 0; i < comparisons.size(); ++i)
    EXPECT_EQ(after["table2_ensemble"]["comparisons"][i], comparisons[i]) << i;
  EXPECT_EQ(after["table2_ensemble"]["comparisons"].back()["id"], "lin2.rms");
  for (const char* stat : {"max_error", "rms_error"})
    for (const json& cell : after["table2_ensemble"][stat]["difference"]["lin2"]) {
      EXPECT_EQ(cell["mean"], 0.0);
      EXPECT_EQ(cell["ci95"], json({0.0, 0.0}));
    }
  EXPECT_THAT(score.out, HasSubstr("lin2"));
}

// One small result shared by the bad-input cases.
class OfflineBadInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir;
    CliResult r =
        RunArmbench("run " + kTable2 + " --set duration=0.6 --quiet --out " + (*dir_ / "run"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    good_ = EstimatesOf(*dir_ / "run/timeseries.csv", "linear");
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  // Scores `estimates` (written to a file) against `result` (default the shared run); expects
  // one line on stderr holding `expected`, exit 2, and no output directory.
  static void ExpectRefused(const std::string& estimates, const std::string& expected,
                            const std::string& result = "", const std::string& extra = "") {
    ScratchDir d;
    WriteFile(d / "est.csv", estimates);
    CliResult r =
        RunArmbench("score " + (result.empty() ? *dir_ / "run" : result) + " --estimates " +
                    (d / "est.csv") + " --quiet --out " + (d / "out") + extra);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(expected));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(d / "out")) << "a refused score wrote its output";
  }
  // `good_` with line `line` (0 = header) replaced by `edit(line text)`.
  template <class Edit>
  static std::string EditLine(size_t line, const Edit& edit) {
    std::stringstream in(good_);
    std::string out;
    size_t i = 0;
    for (std::string l; std::getline(in, l); ++i) {
      if (i == line) l = edit(l);
      if (!l.empty()) out += l + "\n";
    }
    return out;
  }
  static ScratchDir* dir_;
  static std::string good_;
};
ScratchDir* OfflineBadInput::dir_ = nullptr;
std::string OfflineBadInput::good_;

// Claim: the estimates of the shared run are accepted as they are (the cases below each change
// one thing).
TEST_F(OfflineBadInput, TheUneditedFileScores) {
  ScratchDir d;
  WriteFile(d / "est.csv", good_);
  CliResult r = RunArmbench("score " + (*dir_ / "run") + " --estimates " + (d / "est.csv") +
                            " --quiet --out " + (d / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// Claim: a missing column, an extra column and a repeated one are named.
TEST_F(OfflineBadInput, MissingOrExtraColumns) {
  auto drop_col = [](const std::string& l, size_t col) {
    auto cells = Split(l);
    cells.erase(cells.begin() + col);
    std::string s;
    for (size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + cells[i];
    return s;
  };
  std::string missing;
  {
    std::stringstream in(good_);
    for (std::string l; std::getline(in, l);) missing += drop_col(l, 3) + "\n";  // tau_hat3
  }
  ExpectRefused(missing, "header: missing column 'tau_hat3'");
  std::string extra;
  {
    std::stringstream in(good_);
    bool header = true;
    for (std::string l; std::getline(in, l); header = false)
      extra += l + (header ? ",foo\n" : ",1\n");
  }
  ExpectRefused(extra, "header: unexpected column 'foo'");
  ExpectRefused(EditLine(0, [](std::string l) { return l.replace(0, 1, "tau_hat1"); }),
                "column 'tau_hat1' appears twice");
}

// Claim: a row short or long of cells, a NaN cell, the wrong row count and a row left out in
// the middle are each refused with the line and what was expected there.
TEST_F(OfflineBadInput, MalformedRows) {
  ExpectRefused(EditLine(5, [](std::string l) { return l + ",0"; }),
                "line 6: expected 13 cells (as the header), got 14");
  ExpectRefused(EditLine(7, [](std::string l) { return l.substr(0, l.rfind(',')) + ",nan"; }),
                "line 8: column 'qd_hat6': expected a finite number, got 'nan'");
  ExpectRefused(EditLine(600, [](const std::string&) { return std::string(); }),
                "expected 600 rows (one per step of the run: t = 0 .. 0.599 s every 0.001 s), "
                "got 599");
  ExpectRefused(good_ + EditLine(0, [](const std::string&) { return std::string(); }),
                "expected 600 rows (one per step of the run: t = 0 .. 0.599 s every 0.001 s), "
                "got 1200");
  // A row left out in the middle: the next row's time is not the run's.
  ExpectRefused(EditLine(9, [](const std::string&) { return std::string(); }),
                "line 10: t = 0.009: expected 0.008");
}

// Claim: estimates on another time base (another timestep: t doubled) are refused at the
// first row that differs, naming the expected time.
TEST_F(OfflineBadInput, AnotherRunsTimeBase) {
  std::string doubled;
  std::stringstream in(good_);
  bool header = true;
  for (std::string l; std::getline(in, l); header = false) {
    if (!header) {
      const size_t comma = l.find(',');
      std::ostringstream t;
      t.precision(17);
      t << 2 * std::stod(l.substr(0, comma));
      l = t.str() + l.substr(comma);
    }
    doubled += l + "\n";
  }
  ExpectRefused(doubled, "line 3: t = 0.002: expected 0.001 (the run's time base");
}

// Claim: a directory that is not a run result, and a name that clashes with a built-in of the
// run, are refused before anything runs.
TEST_F(OfflineBadInput, NotARunOrAClashingName) {
  ScratchDir empty;
  ExpectRefused(good_, "scenario.json: missing; expected the --out directory",
                empty.path().string());
  ScratchDir no_metrics;
  fs::copy_file(*dir_ / "run/scenario.json", no_metrics / "scenario.json");
  ExpectRefused(good_, "metrics.json: not an armbench run result", no_metrics.path().string());
  ExpectRefused(good_, "--name: 'stsmo' is already an observer of this run", "", " --name stsmo");
  CliResult ex = RunArmbench("export " + empty.path().string() + " -o " + (empty / "x.csv"));
  EXPECT_EQ(ex.exit_code, 2);
  EXPECT_FALSE(fs::exists(empty / "x.csv"));
}

// Claim: a result whose metrics.json the rerun does not reproduce (here: edited) is refused,
// naming the figure, rather than scored against another ground truth.
TEST_F(OfflineBadInput, AResultTheRerunDoesNotReproduce) {
  ScratchDir d;
  fs::copy(*dir_ / "run", d / "run", fs::copy_options::recursive);
  json m = ReadJson(d / "run/metrics.json");
  m["tracking"]["rms_error"][0] = m["tracking"]["rms_error"][0].get<double>() * 1.5;
  WriteFile(d / "run/metrics.json", m.dump(2));
  ExpectRefused(good_, "metrics.json: tracking: the rerun from scenario.json gives", (d / "run"));
}

}  // namespace
}  // namespace armbench::test_offline_scoring
