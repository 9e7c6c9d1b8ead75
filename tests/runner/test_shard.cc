// SPDX-License-Identifier: MIT
// Sharding and merging (runner/shard.h, armbench run --shard / merge): the shards of a sweep or
// an ensemble merged give the files a single run writes, byte for byte (all but the record of
// how they were made); bad shard specs and bad merges are one line, exit 2, nothing written; a
// shard killed mid-run resumes without recomputing the members it had finished; a failed member
// is listed.
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "build_info.h"
#include "cli_support.h"

namespace armbench::test_shard {
namespace {

using armbench::testing::ReadFile;
using armbench::testing::ReadResultFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kSrc = ARMBENCH_SOURCE_DIR;
// The observer study's noise sweep, 2 x 2 combinations x 2 seeds (8 members), short: a sweep
// of ensembles whose study keeps per-member values that its summary reads.
const std::string kSweep =
    kSrc +
    "/scenarios/er3_noise_study.json --quiet --seeds 2 --set duration=0.6 --set "
    "'sweep.axes=[{\"name\":\"noise_std\",\"paths\":[\"sensors.position.noise_std\"],"
    "\"values\":[0,0.001]},{\"name\":\"mismatch\",\"paths\":[\"observers.*.nominal."
    "mass_scale\"],\"values\":[1,1.2]}]'";
// A seed ensemble of the observer study's Table 2 (intervals over replicates).
const std::string kEnsemble =
    kSrc + "/scenarios/er3_table2.json --quiet --set duration=0.8 --seeds 3";
// A plain sweep (no replicates, generic summary) whose second combination diverges at once.
const std::string kFailing =
    kSrc +
    "/scenarios/er3_table2.json --quiet --set duration=0.3 --set metrics.from=0 --set "
    "report=none --set plant.torque_limit=ignore --set 'sweep={\"axes\":[{\"name\":\"kp\","
    "\"paths\":[\"controller.kp\",\"controller.kd\"],\"values\":[[800,40],[1e9,1e7],"
    "[400,20]],\"labels\":[\"a\",\"b\",\"c\"]}]}'";
// Variants (the controller study's SOPD+S against SOFPD+S), the first made to diverge.
const std::string kVariants = kSrc +
                              "/scenarios/arm3_sim2.json --quiet --set duration=0.3 --set "
                              "'variants[0].set.controller.kp=[1e300,1e300,1e300]'";

// Every file of a result directory by relative path, without the record of how it was made
// (also the commit marker .armbench-result: its pid and time differ between any two runs).
std::map<std::string, std::string> ResultFiles(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != ".armbench-result")
      files[fs::relative(e.path(), dir).string()] = ReadResultFile(e.path().string());
  return files;
}

// Runs every shard k/n of `scenario` into dir/shardk; returns the directories.
std::string RunShards(const std::string& scenario, int n, const ScratchDir& dir,
                      int expected_exit = 0) {
  std::string dirs;
  for (int k = 1; k <= n; ++k) {
    const std::string out = dir / ("shard" + std::to_string(k));
    auto r = RunArmbench("run " + scenario + " --shard " + std::to_string(k) + "/" +
                         std::to_string(n) + " --out " + out);
    if (expected_exit >= 0) {
      EXPECT_EQ(r.exit_code, expected_exit) << r.err;
    }
    dirs += " " + out;
  }
  return dirs;
}

void ExpectSameResult(const std::string& single, const std::string& merged) {
  const auto a = ResultFiles(single), b = ResultFiles(merged);
  std::vector<std::string> names_a, names_b;
  for (const auto& [name, text] : a) names_a.push_back(name);
  for (const auto& [name, text] : b) names_b.push_back(name);
  ASSERT_EQ(names_a, names_b);
  for (const auto& [name, text] : a) EXPECT_EQ(text, b.at(name)) << name << " differs";
}

// A sweep run as 3 shards and merged is the single run byte for byte (printed table and files),
// and its metrics and report say it was merged from 3 shards.
TEST(Shard, SweepShardsMergedAreTheSingleRun) {
  ScratchDir dir;
  auto single = RunArmbench("run " + kSweep + " --jobs 2 --out " + (dir / "single"));
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const std::string shards = RunShards(kSweep, 3, dir);  // 8 members: 3 + 3 + 2
  auto merged = RunArmbench("merge " + (dir / "merged") + shards + " --quiet");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(merged.out, single.out);  // the printed table
  ASSERT_TRUE(fs::exists(dir / "merged/summary.csv"));
  ExpectSameResult(dir / "single", dir / "merged");
  // Only how it was made differs, and it says so.
  const json m = json::parse(ReadFile(dir / "merged/metrics.json"));
  ASSERT_EQ(m["invocation"]["merged_from"].size(), 3u);
  EXPECT_EQ(m["invocation"]["merged_from"][1]["shard"], "2/3");
  EXPECT_THAT(ReadFile(dir / "merged/report.txt"), HasSubstr("merged:    from "));
}

// A seed ensemble in 2 shards (member i in shard i mod 2 + 1), merged, is the single run byte
// for byte.
TEST(Shard, EnsembleShardsMerged) {
  ScratchDir dir;
  auto single = RunArmbench("run " + kEnsemble + " --jobs 2 --out " + (dir / "single"));
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const std::string shards = RunShards(kEnsemble, 2, dir);  // replicates 1, 3 and 2
  auto merged = RunArmbench("merge " + (dir / "merged") + shards + " --quiet");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(merged.out, single.out);
  ASSERT_TRUE(fs::exists(dir / "merged/ensemble.csv"));
  ExpectSameResult(dir / "single", dir / "merged");
  // Member i is in shard (i mod N) + 1.
  EXPECT_TRUE(fs::exists(dir / "shard1/members/m000000.json"));
  EXPECT_TRUE(fs::exists(dir / "shard2/members/m000001.json"));
  EXPECT_TRUE(fs::exists(dir / "shard1/members/m000002.json"));
}

// A failed member is listed by its shard (exit 3) and merged into the same result as the single
// run's, with its FAILED.txt.
TEST(Shard, FailedMemberMergedAsSingle) {
  ScratchDir dir;
  auto single = RunArmbench("run " + kFailing + " --out " + (dir / "single"));
  ASSERT_EQ(single.exit_code, 3) << single.err;
  auto shard = RunArmbench("run " + kFailing + " --shard 2/2 --out " + (dir / "shard2"));
  EXPECT_EQ(shard.exit_code, 3);
  EXPECT_THAT(shard.out, HasSubstr("1 failed"));
  EXPECT_THAT(shard.out, HasSubstr("FAILED member 1 (run kp=b): "));
  RunShards(kFailing, 1, dir, 3);  // shard 1/1 holds every member: the same failure
  auto merged = RunArmbench("merge " + (dir / "merged") + " " + (dir / "shard1") + " --quiet");
  EXPECT_EQ(merged.exit_code, 3) << merged.err;
  EXPECT_EQ(merged.out, single.out);
  ExpectSameResult(dir / "single", dir / "merged");
  EXPECT_TRUE(fs::exists(dir / "merged/kp=b/FAILED.txt"));
}

// Variants in 2 shards, merged, print the single run's output; every merged file is the single
// run's, and only per-variant series and study files are missing.
TEST(Shard, VariantsShardsMerged) {
  ScratchDir dir;
  auto single = RunArmbench("run " + kVariants + " --out " + (dir / "single"));
  ASSERT_EQ(single.exit_code, 3) << single.err;
  const std::string shards = RunShards(kVariants, 2, dir, -1);
  auto merged = RunArmbench("merge " + (dir / "merged") + shards + " --quiet");
  EXPECT_EQ(merged.exit_code, 3) << merged.err;
  EXPECT_EQ(merged.out, single.out);
  // Every merged file is the single run's; what shards do not keep is the per-variant time
  // series and study files (documented), nothing at the top.
  const auto a = ResultFiles(dir / "single"), b = ResultFiles(dir / "merged");
  for (const auto& [name, text] : b) {
    ASSERT_TRUE(a.count(name)) << name;
    EXPECT_EQ(text, a.at(name)) << name << " differs";
  }
  for (const auto& [name, text] : a)
    if (!b.count(name)) {
      EXPECT_NE(name.find('/'), std::string::npos) << name << " not merged";
    }
  EXPECT_TRUE(b.count("metrics.json") && b.count("report.txt") && b.count("sopd/metrics.json"));
}

// Every other shape of members `run` accepts (sweeps of ensembles and seed ensembles: the tests
// above), sharded and merged, is the single --jobs 2 run byte for byte (all but the record of
// how it was made).
struct Shape {
  const char* name;
  std::string args;  // after "run "
  int shards;
};
void PrintTo(const Shape& s, std::ostream* os) { *os << s.name; }

class ShardShapes : public ::testing::TestWithParam<Shape> {};

// Each shape below, sharded and merged, is the single --jobs 2 run byte for byte, and the merged
// scenario.json validates.
TEST_P(ShardShapes, MergedShardsAreTheSingleRun) {
  const Shape& shape = GetParam();
  ScratchDir dir;
  auto single = RunArmbench("run " + shape.args + " --jobs 2 --out " + (dir / "single"));
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const std::string shards = RunShards(shape.args, shape.shards, dir);
  auto merged = RunArmbench("merge " + (dir / "merged") + shards + " --quiet");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(merged.out, single.out);  // the printed report
  ExpectSameResult(dir / "single", dir / "merged");
  // The top scenario.json (the same in both) reruns: a variants ensemble's records each set as
  // a patch, as a batch's does (the raw sets carried one controller's fields into another's).
  auto rerun = RunArmbench("validate " + (dir / "merged/scenario.json"));
  EXPECT_EQ(rerun.exit_code, 0) << rerun.err;
}

// The controller study's random setpoints (5 variants x draws), short.
const std::string kSetpoints =
    kSrc + "/scenarios/arm3_random_setpoints.json --quiet --set duration=0.3";

INSTANTIATE_TEST_SUITE_P(
    Shapes, ShardShapes,
    ::testing::Values(
        Shape{"sweep",
              kSrc + "/scenarios/er3_table2.json --quiet --set duration=0.8 --set "
                     "'sweep.axes=[{\"name\":\"seed\",\"paths\":[\"seed\"],"
                     "\"values\":[1,2,3]}]'",
              2},
        Shape{"variants", kSrc + "/scenarios/arm3_sim2.json --quiet --no-series --set duration=0.3",
              2},
        Shape{
            "setpoint_ensemble",
            kSetpoints + " --set variants=null --set report=none --set ensemble.setpoints.draws=3",
            2},
        Shape{"variants_x_setpoints", kSetpoints + " --set ensemble.setpoints.draws=2", 3},
        Shape{"variants_x_seeds",
              kSrc + "/scenarios/arm3_sim2.json --quiet --set duration=0.3 --seeds 2", 3}),
    [](const ::testing::TestParamInfo<Shape>& info) { return std::string(info.param.name); });

// A malformed --shard is exit 2 in one line and writes nothing; --resume without --shard, and
// --shard on a single run or with --video, are exit 2 saying why.
TEST(Shard, BadShardSpecsAreOneLineExit2) {
  ScratchDir dir;
  for (const std::string spec : {"3/2", "0/0", "a/b", "1", "1/x", "-1/2", "1/2/3", "2/0", ""}) {
    auto r = RunArmbench("run " + kSweep + " --shard '" + spec + "' --out " + (dir / "s"));
    EXPECT_EQ(r.exit_code, 2) << spec << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("--shard")) << spec;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "s")) << spec;
  }
  auto resume = RunArmbench("run " + kSweep + " --resume --out " + (dir / "s"));
  EXPECT_EQ(resume.exit_code, 2);
  EXPECT_THAT(resume.err, HasSubstr("--resume: needs --shard K/N"));
  auto single =
      RunArmbench("run " + kSrc + "/scenarios/er3_table2.json --shard 1/2 --out " + (dir / "s"));
  EXPECT_EQ(single.exit_code, 2);
  EXPECT_THAT(single.err, HasSubstr("is a single run"));
  auto video = RunArmbench("run " + kSweep + " --shard 1/2 --video x.mp4 --out " + (dir / "s"));
  EXPECT_EQ(video.exit_code, 2);
  EXPECT_THAT(video.err, HasSubstr("--video is not available with --shard"));
  EXPECT_FALSE(fs::exists(dir / "s"));
}

// A merge that must not happen: exit 2, one line naming `needle`, OUT not created.
void ExpectRefused(const std::string& args, const std::string& out, const std::string& needle) {
  auto r = RunArmbench("merge " + out + " " + args);
  EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
  EXPECT_THAT(r.err, HasSubstr(needle)) << args;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out)) << args;
}

// A merge of mismatched, missing, repeated, misplaced, unfinished or edited shards is exit 2 in
// one line naming the cause, and nothing is written.
TEST(Shard, BadMergesAreExit2) {
  ScratchDir dir;
  RunShards(kSweep, 2, dir);
  const std::string s1 = dir / "shard1", s2 = dir / "shard2", out = dir / "merged";
  // Shard 2 of another sweep (a different duration).
  auto other =
      RunArmbench("run " + kSweep + " --set duration=0.7 --shard 2/2 --out " + (dir / "other2"));
  ASSERT_EQ(other.exit_code, 0) << other.err;
  ExpectRefused(s1 + " " + (dir / "other2"), out, "other2/shard.json: sweep_hash: differs");
  ExpectRefused(s1, out,
                "members missing, first member 1 (run noise_std=0_mismatch=1, replicate 2): "
                "no directory of shard 2/2 was given");
  ExpectRefused(s1 + " " + s1, out, "shard.index: shard 1/2 is given twice");
  ExpectRefused(s1 + " " + (dir / "nothing"), out, "not an armbench shard directory");
  // A member file in the wrong shard (copied by hand).
  fs::copy_file(s1 + "/members/m000000.json", s2 + "/members/m000000.json");
  ExpectRefused(s1 + " " + s2, out, "m000000.json: member: 0 is not a member of shard 2/2");
  fs::remove(s2 + "/members/m000000.json");
  // A member that shard 2 has not finished.
  fs::remove(s2 + "/members/m000003.json");
  ExpectRefused(s1 + " " + s2, out,
                "first member 3 (run noise_std=0_mismatch=1.2, replicate 2): "
                "shard 2/2 (" +
                    s2 + ") has not finished it");
  // A member edited by hand (another scenario hash).
  json m = json::parse(ReadFile(s1 + "/members/m000002.json"));
  m["scenario_hash"] = "0";
  armbench::testing::WriteFile(s1 + "/members/m000002.json", m.dump(2));
  ExpectRefused(s1 + " " + s2, out, "m000002.json: scenario_hash: does not match member 2");
}

struct FileStamp {
  ino_t inode;
  long long mtime_ns;
  bool operator==(const FileStamp& o) const { return inode == o.inode && mtime_ns == o.mtime_ns; }
};

std::map<std::string, FileStamp> MemberStamps(const std::string& shard_dir) {
  std::map<std::string, FileStamp> stamps;
  if (!fs::exists(shard_dir + "/members")) return stamps;
  for (const auto& e : fs::directory_iterator(shard_dir + "/members")) {
    struct stat st {};
    if (e.path().filename().string()[0] == '.' || ::stat(e.path().c_str(), &st) != 0) continue;
    stamps[e.path().filename().string()] = {st.st_ino,
                                            st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec};
  }
  return stamps;
}

// A shard killed by SIGTERM (exit 143, no temporary left) resumes with --resume running only the
// unfinished members, finished ones not rewritten; merged, it is the single run.
TEST(Shard, KilledShardResumes) {
  ScratchDir dir;
  // Longer runs, one thread: the shard is still running when it is killed.
  const std::string scenario = kSweep + " --set duration=2";
  const std::string shard = dir / "shard";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string cmd = "exec " + std::string(ARMBENCH_EXE) + " run " + scenario +
                            " --shard 1/1 --jobs 1 --out " + shard + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(40);
  while (MemberStamps(shard).size() < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  const auto before = MemberStamps(shard);
  ASSERT_GE(before.size(), 2u);
  ASSERT_LT(before.size(), 8u) << "the shard finished before it was killed: nothing to resume";
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);  // 128 + SIGTERM, temporaries removed
  for (const auto& e : fs::directory_iterator(shard + "/members"))
    EXPECT_NE(e.path().filename().string()[0], '.') << "a temporary survived: " << e.path();

  auto resumed = RunArmbench("run " + scenario + " --shard 1/1 --resume --out " + shard);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr(std::to_string(8 - before.size()) + " run now, " +
                                     std::to_string(before.size()) + " already complete"));
  const auto after = MemberStamps(shard);
  EXPECT_EQ(after.size(), 8u);
  for (const auto& [name, stamp] : before)
    EXPECT_TRUE(after.at(name) == stamp) << name << " was written again";

  auto single = RunArmbench("run " + scenario + " --jobs 2 --out " + (dir / "single"));
  ASSERT_EQ(single.exit_code, 0) << single.err;
  auto merged = RunArmbench("merge " + (dir / "merged") + " " + shard + " --quiet");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  ExpectSameResult(dir / "single", dir / "merged");

  // --resume of another sweep's shard directory is refused.
  auto other = RunArmbench("run " + kSweep + " --shard 1/1 --resume --out " + shard);
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.err, HasSubstr("shard.json: sweep_hash: holds a shard of another sweep"));
}

}  // namespace
}  // namespace armbench::test_shard
