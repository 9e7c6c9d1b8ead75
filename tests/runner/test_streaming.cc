// SPDX-License-Identifier: MIT
// Streaming metrics: a run that keeps no record gives exactly the figures of the
// same run scored from its kept record, and its memory does not grow with its duration.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_support.h"
#include "core/error.h"
#include "runner/batch.h"
#include "runner/metrics.h"
#include "runner/reusable_data.h"
#include "scenario/scenario.h"
#include "studies/observer/observer_study.h"
#include "studies/study.h"

extern char** environ;

namespace armbench::test_streaming {
namespace {

using nlohmann::json;
const std::string kRoot = ARMBENCH_SOURCE_DIR;

Scenario Load(const std::string& name, const std::vector<std::string>& sets) {
  return LoadScenario(kRoot + "/scenarios/" + name + ".json", sets, RegisteredStudyCatalog());
}

// The run's metrics with every hook, streamed (no record) or from the kept record.
json Analyze(const Scenario& s, const std::vector<PostRunHook>& hooks, bool series) {
  PreparedRun run = PrepareRun(s);
  AnalyzedRun a = ExecuteAndAnalyze(run, hooks, 0, "", false, series);
  EXPECT_EQ(series, a.record != nullptr);
  return a.metrics;
}

// The same hook reading the record instead of its stream.
PostRunHook FromRecord(PostRunHook h) {
  h.stream = nullptr;
  h.needs_record = true;
  return h;
}

// Table 2 and the generic metrics streamed during the run equal those computed from the kept
// record, every digit, also with a torque lag, an exclusion window and a later start.
TEST(Streaming, ObserverFiguresExact) {
  // Every branch of the generic metrics: lag 2 (the ring), the torque-step exclusion window.
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{"duration=3"},
        std::vector<std::string>{"duration=3", "metrics.torque_lag=2",
                                 "metrics.exclude_after_torque_steps=0.05", "metrics.from=0.5"}}) {
    const Scenario s = Load("er3_table2", sets);
    const json streamed = Analyze(s, {Table2Hook()}, false);
    const json replayed = Analyze(s, {FromRecord(Table2Hook())}, true);
    ASSERT_TRUE(streamed.contains("table2"));
    EXPECT_EQ(streamed.dump(), replayed.dump());  // every digit
    // And the generic metrics of a kept record, scored after the run.
    PreparedRun run = PrepareRun(s);
    const RunOutput o = ExecuteRun(run);
    json m = ComputeMetrics(run, o.record);
    m.erase("table2");
    json g = streamed;
    g.erase("table2");
    EXPECT_EQ(g.dump(), m.dump());
  }
}

// The controller study's setpoint and synchronisation figures streamed during the run equal
// those computed from the kept record, every digit.
TEST(Streaming, SetpointFiguresExact) {
  const Scenario parent = Load("arm3_sim1", {"duration=3"});
  const Scenario s = ChildScenario(parent, ExpandChildren(parent)[0]);
  const PostRunHook hook = FindStudy("controller_study")->analysis(parent);
  const json streamed = Analyze(s, {hook}, false);
  const json replayed = Analyze(s, {FromRecord(hook)}, true);
  ASSERT_TRUE(streamed["setpoint"].contains("sync_error_max"));
  ASSERT_TRUE(streamed["setpoint"].contains("settling_time"));
  EXPECT_EQ(streamed.dump(), replayed.dump());
}

// Every row of a run, on a fresh plant mjData and fresh evaluators (worker null) or on the ones
// a worker reuses.
std::vector<double> Rows(const Scenario& s, WorkerScratch* worker) {
  if (!worker) {
    PreparedRun run = PrepareRun(s);
    return ExecuteRun(run).record.data;
  }
  PreparedRun run = PrepareRun(s, worker->evaluators);
  return ExecuteRun(run, ExecuteOptions{}, worker->plant).record.data;
}

// A member stepped on a worker's reused mjData (reset between members) with the worker's
// rigid-body evaluators, as an ensemble does, gives every number of the same member on fresh
// ones, bit for bit: first on the worker, after
// another member of the same plant (another seed, another length), after one that pushed the
// arm with an external wrench (MuJoCo's xfrc_applied left set), after a member whose
// simulation failed (its warnings and diverged state left in the data) and after a member of
// another plant (the data remade for it).
TEST(Streaming, ReusedPlantDataSameNumbers) {
  const Scenario member = Load("er3_table2", {"duration=0.8", "seed=5"});
  const std::vector<double> fresh = Rows(member, nullptr);
  WorkerScratch data;
  EXPECT_EQ(Rows(member, &data), fresh);  // first on the worker
  Rows(Load("er3_table2", {"duration=1.1", "seed=9"}), &data);
  EXPECT_EQ(Rows(member, &data), fresh);  // after another member
  // A push on the flange still on at its last step leaves MuJoCo's xfrc_applied set.
  Rows(Load("er3_table2", {"duration=0.8", R"(disturbances=[{"kind": "wrench", "site": "flange",
        "shape": "step", "start": 0.2, "duration": 5, "force": [5, 0, 0], "amplitude": 1}])"}),
       &data);
  EXPECT_EQ(Rows(member, &data), fresh);  // after a member that pushed the arm
  PreparedRun failing =
      PrepareRun(Load("er3_table2", {"duration=0.8", "plant.torque_limit=\"ignore\"",
                                     "controller.kp=[1e9,1e9,1e9,1e9,1e9,1e9]",
                                     "controller.kd=[1e7,1e7,1e7,1e7,1e7,1e7]"}));
  EXPECT_THROW(ExecuteRun(failing, ExecuteOptions{}, data.plant), RunFailed);
  EXPECT_EQ(Rows(member, &data), fresh);  // after a member that failed
  Rows(Load("arm3_sim1", {"duration=0.3", "variants=[{\"name\":\"x\",\"set\":{}}]"}), &data);
  EXPECT_EQ(Rows(member, &data), fresh);  // after another plant
}

// A hook that reads the record gets every row; with needs_record false the run keeps none
// (0 rows).
TEST(Streaming, OnlyReadingHookKeepsRecord) {
  const Scenario s = Load("er3_table2", {"duration=1"});
  long rows_seen = -1;
  PostRunHook reader([&](const RunView& run, RunAnalysis&) { rows_seen = run.record.rows; });
  PreparedRun a = PrepareRun(s);
  ExecuteAndAnalyze(a, {reader}, 0, "", false, false);
  EXPECT_EQ(rows_seen, a.steps);  // a bare function reads the record: kept
  PostRunHook streaming = reader;
  streaming.needs_record = false;
  PreparedRun b = PrepareRun(s);
  ExecuteAndAnalyze(b, {streaming}, 0, "", false, false);
  EXPECT_EQ(rows_seen, 0);
}

// AddressSanitizer keeps freed memory in a quarantine (256 MB by default) and maps shadow
// memory, so the resident size of a sanitized armbench says nothing about the program's own
// memory: the memory tests below run in the plain build (tools/test.sh), not under --sanitize.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif
#define SKIP_UNDER_ASAN() \
  if (kAddressSanitizer) GTEST_SKIP() << "resident size is not meaningful under AddressSanitizer"

// Peak resident size [KiB] of `armbench <args>` in a child process.
long PeakResidentKiB(const std::string& args) {
  std::vector<std::string> words = {ARMBENCH_EXE};
  std::string w;
  for (char c : args + " ") {
    if (c != ' ') {
      w += c;
    } else if (!w.empty()) {
      words.push_back(w);
      w.clear();
    }
  }
  std::vector<char*> argv;
  for (auto& x : words) argv.push_back(x.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  int status = 0;
  rusage ru{};
  EXPECT_EQ(wait4(pid, &status, 0, &ru), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << args;
  return ru.ru_maxrss;
}

// A metrics-only run of 60 s peaks within 4 MiB of one of 10 s (a kept record adds over
// 20 MiB), and writes metrics but no series.
TEST(Streaming, MetricsOnlyMemoryFlat) {
  SKIP_UNDER_ASAN();
  testing::ScratchDir dir;
  const std::string run = "run " + kRoot + "/scenarios/er3_table2.json --quiet --force --out ";
  const long short_run = PeakResidentKiB(run + (dir / "a") + " --no-series --set duration=10");
  const long long_run = PeakResidentKiB(run + (dir / "b") + " --no-series --set duration=60");
  // The same long run keeping its record (a series, thinned on output): ~40 MB more.
  const long with_series =
      PeakResidentKiB(run + (dir / "c") + " --set duration=60 --set log.every=1000");
  EXPECT_LT(long_run - short_run, 4 * 1024) << short_run << " KiB vs " << long_run << " KiB";
  EXPECT_GT(with_series - long_run, 20 * 1024) << "the measurement cannot see a kept record";
  EXPECT_FALSE(std::filesystem::exists(dir / "b/timeseries.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "b/fig3_error_histograms.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "b/metrics.json"));
}

// An ensemble of 100 replicates peaks within 6 MiB of one of 8.
TEST(Streaming, EnsembleMemoryFlat) {
  SKIP_UNDER_ASAN();
  testing::ScratchDir dir;
  const std::string run =
      "run " + kRoot + "/scenarios/er3_table2.json --quiet --force --set duration=1 --out ";
  const long few = PeakResidentKiB(run + (dir / "a") + " --seeds 8");
  const long many = PeakResidentKiB(run + (dir / "b") + " --seeds 100");
  // Each finished replicate keeps its metrics (~30 KB with its rows of ensemble.csv); a kept
  // record would be ~700 KB per simulated second.
  EXPECT_LT(many - few, 6 * 1024) << few << " KiB vs " << many << " KiB";
}

// er3_table2 for 20000 s: 2e7 steps x 85 columns x 8 bytes = 12.7 GiB of record, above the
// 4 GiB bound (kMaxRecordBytes); well within kMaxSteps.
const char* kLongerThanARecord = "duration=20000";

// A metrics-only run whose record would be 12.7 GiB loads, prepares and steps.
TEST(RecordBound, MetricsOnlyRunSteps) {
  const Scenario s = Load("er3_table2", {kLongerThanARecord});
  PreparedRun run = PrepareRun(s);  // neither load nor preparation refuses it
  EXPECT_EQ(run.steps, 20000000);
  struct Stop {};
  long steps = 0;
  ExecuteOptions streamed;
  streamed.keep_record = false;
  streamed.between_steps = [&](const mjModel*, mjData*) {
    if (++steps == 200) throw Stop{};  // it runs: enough to show it, not 20000 s of it
  };
  EXPECT_THROW(ExecuteRun(run, streamed), Stop);
  EXPECT_EQ(steps, 200);
}

// A run that keeps a 12.7 GiB record is bad input before its first step, naming duration, the
// 4 GiB bound and the record's size.
TEST(RecordBound, KeptRecordRefused) {
  const Scenario s = Load("er3_table2", {kLongerThanARecord});
  PreparedRun run = PrepareRun(s);
  long steps = 0;
  ExecuteOptions kept;  // keep_record: a series, a clip, a hook reading the record
  kept.between_steps = [&](const mjModel*, mjData*) { ++steps; };
  try {
    ExecuteRun(run, kept);
    ADD_FAILURE() << "a 12.7 GiB record was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              s.file +
                  ": duration: expected a run whose record fits in 4 GiB (steps x columns x 8 "
                  "bytes), got 20000000 steps x 85 columns = 12.7 GiB; shorten the run or raise "
                  "timestep");
  }
  EXPECT_EQ(steps, 0);
  // The batch's decision: a hook that reads the record makes the run keep it.
  PreparedRun again = PrepareRun(s);
  EXPECT_THROW(ExecuteAndAnalyze(again, {PostRunHook()}, 0, "", false, false), InputError);
}

// A 12.7 GiB run that keeps its record (a single run's series, --sweep-series, a still) is one
// line of bad input from validate and run, writing nothing; a sweep streaming its metrics passes.
TEST(RecordBound, CliRefusesOnlyKeptRecords) {
  testing::ScratchDir dir;
  const std::string table2 = kRoot + "/scenarios/er3_table2.json";
  const std::string out = dir / "out";
  // validate refuses what `run` with its defaults refuses (a single run writes its series)...
  auto validated = testing::RunArmbench("validate " + table2 + " --set " + kLongerThanARecord);
  EXPECT_EQ(validated.exit_code, 2) << validated.out;
  EXPECT_EQ(validated.err.rfind(
                "armbench: " + table2 + ": duration: expected a run whose record fits in 4 GiB", 0),
            0u)
      << validated.err;
  EXPECT_EQ(std::count(validated.err.begin(), validated.err.end(), '\n'), 1) << validated.err;
  // ...and accepts what it runs: a sweep's children stream their metrics (no --sweep-series).
  validated = testing::RunArmbench(
      "validate " + table2 + " --set " + kLongerThanARecord +
      " --set 'sweep.axes=[{\"name\":\"s\",\"paths\":[\"seed\"],\"values\":[1,2]}]'");
  EXPECT_EQ(validated.exit_code, 0) << validated.err;
  const std::string sweep =
      " --set 'sweep.axes=[{\"name\":\"s\",\"paths\":[\"seed\"],\"values\":[1,2]}]' "
      "--sweep-series";
  for (const std::string& kept :
       {std::string(""), sweep, std::string(" --frame 1 ") + (dir / "f.png")}) {
    auto r = testing::RunArmbench("run " + table2 + " --quiet --set " + kLongerThanARecord + kept +
                                  " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << kept << ": " << r.err;
    EXPECT_EQ(r.err.rfind("armbench: " + table2 +
                              ": duration: expected a run whose record fits "
                              "in 4 GiB",
                          0),
              0u)
        << kept << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << kept << ": something was written";
  }
}

// A batch of 4 runs prints progress to stderr ("2/4 runs (50%)", ETA, 100%); --quiet prints
// nothing.
TEST(Progress, BatchShowsProgress) {
  testing::ScratchDir dir;
  const std::string run = "run scenarios/er3_table2.json --seeds 4 --set duration=1 --force ";
  const testing::CliResult loud = testing::RunArmbench(run + "--out " + (dir / "a"));
  ASSERT_EQ(loud.exit_code, 0) << loud.err;
  EXPECT_NE(loud.err.find("armbench: er3_table2: 2/4 runs (50%)"), std::string::npos) << loud.err;
  EXPECT_NE(loud.err.find("ETA"), std::string::npos) << loud.err;
  EXPECT_NE(loud.err.find("4/4 runs (100%)"), std::string::npos) << loud.err;
  const testing::CliResult quiet = testing::RunArmbench(run + "--quiet --out " + (dir / "b"));
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
}

}  // namespace
}  // namespace armbench::test_streaming
