// SPDX-License-Identifier: MIT
// Results never harm what they do not own: an existing output path is replaced only when it is
// an armbench result (or with --force, and never '/', $HOME, the cwd or its ancestors, or a
// directory holding an input); temporaries are exclusive, removed on SIGINT/SIGTERM and, when
// left by a dead process, by the next run; compare has its own layout; write errors are exit 3.
// Every case checks the exit code, one stderr line naming the thing, and what is left on disk.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <thread>

#include "build_info.h"
#include "cli_support.h"
#include "core/temp_paths.h"
#include "runner/output_dir.h"

namespace armbench::test_output_safety {
namespace {

using armbench::testing::CliResult;
using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kScenarios = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/";
const std::string kShortRun = "run " + kScenarios + "arm3_sim2.json --set duration=0.2 --quiet ";

int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// Every file under `dir` (relative path -> content): to show that nothing was touched.
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    files[rel] = e.is_regular_file() ? ReadFile(e.path().string()) : "<dir>";
  }
  return files;
}

std::set<std::string> Entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

bool HasTemporary(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

void ExpectBadInput(const CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(needle));
  EXPECT_EQ(Lines(r.err), 1) << r.err;
}

// A scenario name that is ".", "..", or a path ("a/b", "../../src") is one line of bad input
// naming `name`, and nothing is created.
TEST(OutputSafety, UnsafeNamesAreBadInput) {
  for (const char* name : {".", "..", "../../src", "a/b", "../../../elsewhere"}) {
    ScratchDir dir;
    CliResult r = RunArmbench(kShortRun + "--set 'name=\"" + std::string(name) + "\"'",
                              "cd " + dir.path().string() + " && ");
    ExpectBadInput(r, "name");
    EXPECT_TRUE(Entries(dir.path()).empty()) << name << ": " << *Entries(dir.path()).begin();
  }
}

// --out onto a directory that is not an armbench result is bad input ("exists and is not an
// armbench result", pointing to --force), and the directory is left as it was.
TEST(OutputSafety, OutOntoUserDirRefused) {
  ScratchDir dir;
  fs::create_directory(dir / "thesis");
  WriteFile(dir / "thesis/thesis.tex", "\\documentclass{article}");
  const auto before = Snapshot(dir.path());
  CliResult r = RunArmbench(kShortRun + "--out " + (dir / "thesis"));
  ExpectBadInput(r, dir / "thesis" + ": exists and is not an armbench result");
  EXPECT_THAT(r.err, HasSubstr("--force"));
  EXPECT_EQ(Snapshot(dir.path()), before);
}

// --out onto a regular file is bad input ("exists and is not an armbench result") and the file
// is left as it was.
TEST(OutputSafety, OutOntoARegularFileIsRefused) {
  ScratchDir dir;
  WriteFile(dir / "notes.txt", "mine");
  CliResult r = RunArmbench(kShortRun + "--out " + (dir / "notes.txt"));
  ExpectBadInput(r, dir / "notes.txt" + ": exists and is not an armbench result");
  EXPECT_EQ(ReadFile(dir / "notes.txt"), "mine");
  EXPECT_EQ(Entries(dir.path()), std::set<std::string>{"notes.txt"});
}

// With --force a user's directory is replaced by the result, with a one-line .armbench-result
// marker naming the pid and the time.
TEST(OutputSafety, ForceReplacesAndMarks) {
  ScratchDir dir;
  fs::create_directory(dir / "old");
  WriteFile(dir / "old/thesis.tex", "x");
  CliResult r = RunArmbench(kShortRun + "--out " + (dir / "old") + " --force");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir / "old/thesis.tex"));
  const std::string marker = ReadFile(dir / "old/.armbench-result");
  EXPECT_THAT(marker, HasSubstr("\"armbench_result\": 1"));
  EXPECT_THAT(marker, HasSubstr("\"pid\": "));
  EXPECT_THAT(marker, HasSubstr("\"time\": \""));
  EXPECT_EQ(Lines(marker), 1);
  EXPECT_TRUE(fs::exists(dir / "old/metrics.json"));
  EXPECT_EQ(Entries(dir.path()), std::set<std::string>{"old"});
}

// An earlier armbench result is replaced as a whole without --force (a file added to it is
// gone), and nothing is left beside it.
TEST(OutputSafety, ResultReplacedWithoutForce) {
  ScratchDir dir;
  ASSERT_EQ(RunArmbench(kShortRun + "--out " + (dir / "r")).exit_code, 0);
  WriteFile(dir / "r/stale-extra.txt", "from before");
  CliResult r = RunArmbench(kShortRun + "--out " + (dir / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir / "r/stale-extra.txt"));  // the whole old result was replaced
  EXPECT_TRUE(fs::exists(dir / "r/.armbench-result"));
  EXPECT_EQ(Entries(dir.path()), std::set<std::string>{"r"});
}

// Even with --force, --out onto /, ., .., the current directory or an ancestor, $HOME or a
// directory holding an input is bad input, and nothing changes.
TEST(OutputSafety, NeverOverRootHomeCwdOrInputs) {
  ScratchDir dir;
  fs::create_directories(dir / "home/work");
  fs::create_directories(dir / "inputs");
  fs::copy_file(kScenarios + "arm3_sim2.json", dir / "inputs/s.json");
  fs::copy(std::string(ARMBENCH_SOURCE_DIR) + "/models", dir / "models");  // ../models/ of it
  const std::string in_work = "cd " + (dir / "home/work") + " && HOME=" + (dir / "home") + " ";
  const auto before = Snapshot(dir.path());
  struct Case {
    std::string out, needle;
  };
  const std::vector<Case> cases = {
      {"/", "expected a directory to create"},
      {".", "expected a directory to create"},
      {"..", "expected a directory to create"},
      {dir / "home/work", "the current directory or one of its ancestors"},
      {dir.path().string(), "the current directory or one of its ancestors"},
      {dir / "home", "the current directory or one of its ancestors"},
      {dir / "inputs", "an input of this run"},
  };
  for (const Case& c : cases) {
    CliResult r = RunArmbench(
        "run " + (dir / "inputs/s.json") + " --set duration=0.2 --quiet --force --out " + c.out,
        in_work);
    ExpectBadInput(r, c.needle);
    EXPECT_EQ(Snapshot(dir.path()), before) << c.out;
  }
  // $HOME itself, from elsewhere.
  CliResult r = RunArmbench(kShortRun + "--force --out " + (dir / "home"),
                            "cd " + (dir / "inputs") + " && HOME=" + (dir / "home") + " ");
  ExpectBadInput(r, "$HOME");
  EXPECT_EQ(Snapshot(dir.path()), before);
}

// --out or a still onto a planted symlink is refused, and a symlink at an old temporary name is
// not followed: the targets are untouched.
TEST(OutputSafety, SymlinksAreNeverFollowed) {
  ScratchDir dir;
  fs::create_directory(dir / "victim");
  WriteFile(dir / "victim/precious", "keep");
  WriteFile(dir / "victim.png", "png of someone else");
  // --out is a symlink to a user's directory: not a result, refused; the target is untouched.
  fs::create_directory_symlink(dir / "victim", dir / "link");
  CliResult r = RunArmbench(kShortRun + "--out " + (dir / "link"));
  ExpectBadInput(r, "is not an armbench result");
  // A still onto a planted symlink: refused, the target untouched.
  fs::create_symlink(dir / "victim.png", dir / "still.png");
  r = RunArmbench(kShortRun + "--out " + (dir / "r") + " --frame 0.1 " + (dir / "still.png"));
  ExpectBadInput(r, "still.png: cannot write: exists and is not a regular file");
  // Symlinks planted at the old predictable temporary names of this process (in-process
  // OutputDir): the temporary is created exclusively elsewhere, the targets stay untouched.
  const std::string out = dir / "inproc";
  fs::create_directory_symlink(dir / "victim", out + ".tmp-" + std::to_string(getpid()));
  {
    OutputDir o(out);
    o.WriteText("metrics.json", "{}\n");
    o.Commit();
  }
  EXPECT_EQ(Snapshot(dir / "victim"), (std::map<std::string, std::string>{{"precious", "keep"}}));
  EXPECT_EQ(ReadFile(dir / "victim.png"), "png of someone else");
  EXPECT_EQ(ReadFile(out + "/metrics.json"), "{}\n");
  EXPECT_FALSE(fs::exists(dir / "r"));
}

// Starts armbench in the background (its own pid, no shell in between).
pid_t Spawn(const std::string& args, const std::string& err_file) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = std::string("exec ") + ARMBENCH_EXE + " " + args + " >/dev/null 2>" +
                            err_file + " </dev/null";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

class OutputSignals : public ::testing::TestWithParam<int> {};

// SIGINT or SIGTERM during a run exits 128 + signal, leaving the previous result unchanged and
// no temporary beside it.
TEST_P(OutputSignals, InterruptKeepsOldResult) {
  const int sig = GetParam();
  ScratchDir dir;
  const std::string base =
      "run " + kScenarios + "er3_table2.json --quiet --set metrics.from=0 --out " + (dir / "r");
  ASSERT_EQ(RunArmbench(base + " --set duration=0.2").exit_code, 0);
  const auto before = Snapshot(dir / "r");
  const pid_t pid = Spawn(base + " --set duration=60", dir / "err.txt");
  // Wait until the run has its temporary (it is then stepping for several seconds).
  for (int i = 0; i < 400 && !HasTemporary(dir.path()); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(HasTemporary(dir.path()));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
  EXPECT_EQ(Entries(dir.path()), (std::set<std::string>{"err.txt", "r"}));
  EXPECT_EQ(Snapshot(dir / "r"), before);
}

INSTANTIATE_TEST_SUITE_P(Signals, OutputSignals, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::string(info.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

pid_t DeadPid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}

// The next run onto r removes r's temporaries of dead processes (and the clip's); a live
// process's temporary and another output's are kept.
TEST(OutputSafety, StaleTemporariesRemoved) {
  ScratchDir dir;
  const std::string dead = std::to_string(DeadPid());
  const std::string alive = std::to_string(getpid());
  for (const std::string& name : {"r.tmp-" + dead + "-abcdefgh", "r.tmp-" + dead, "r.old-" + dead,
                                  "r.tmp-" + alive + "-abcdefgh", "other.tmp-" + dead})
    fs::create_directory(dir / name), WriteFile(dir / (name + "/timeseries.csv"), "t\n0\n");
  fs::create_directory(dir / ("clip.mp4.tmp-" + dead + "-abcdefgh"));
  CliResult r =
      RunArmbench(kShortRun + "--out " + (dir / "r") + " --frame 0.1 " + (dir / "clip.png") +
                  " --video " + (dir / "clip.mp4") + " --size 64x48");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Ours (a live pid) and another output's are kept.
  EXPECT_EQ(Entries(dir.path()),
            (std::set<std::string>{"r", "r.tmp-" + alive + "-abcdefgh", "other.tmp-" + dead,
                                   "clip.mp4", "clip.png"}));
}

// compare writes under results/compare/ with one subdirectory per scenario (a repeated name
// gets ".2"), whatever their number, and leaves run's result untouched.
TEST(OutputSafety, CompareHasItsOwnLayout) {
  ScratchDir dir;
  const std::string in_dir = "cd " + dir.path().string() + " && ";
  ASSERT_EQ(RunArmbench(kShortRun, in_dir).exit_code, 0);  // results/runs/arm3_sim2 from run
  const auto run_result = Snapshot(dir / "results/runs/arm3_sim2");
  const std::string cmp = "compare " + kScenarios + "arm3_sim2.json --set duration=0.2 --quiet ";
  CliResult one = RunArmbench(cmp + "--frame 0.1 " + (dir / "a.png"), in_dir);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_TRUE(fs::exists(dir / "results/compare/arm3_sim2/arm3_sim2/sofpd_s/metrics.json"));
  EXPECT_TRUE(fs::exists(dir / "results/compare/arm3_sim2/.armbench-result"));
  // Two scenarios with the same name: distinct subdirectories, same layout.
  CliResult two = RunArmbench(cmp + kScenarios + "arm3_sim2.json --out " + (dir / "two") +
                              " --frame 0.1 " + (dir / "b.png"));
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(Entries(dir / "two"),
            (std::set<std::string>{".armbench-result", "arm3_sim2", "arm3_sim2.2"}));
  EXPECT_EQ(ReadFile(dir / "two/arm3_sim2/sofpd_s/timeseries.csv"),
            ReadFile(dir / "two/arm3_sim2.2/sofpd_s/timeseries.csv"));
  EXPECT_EQ(Snapshot(dir / "results/runs/arm3_sim2"), run_result);  // run's result untouched
}

// Rerunning a child's scenario.json onto the child or inside the parent is refused, and by
// default it goes elsewhere (or is bad input): the parent result is unchanged.
TEST(OutputSafety, ChildRerunKeepsParent) {
  ScratchDir dir;
  const std::string in_dir = "cd " + dir.path().string() + " && ";
  ASSERT_EQ(RunArmbench(kShortRun + "--out " + (dir / "parent")).exit_code, 0);
  const auto parent = Snapshot(dir / "parent");
  // Onto the child itself: it holds the scenario being run, refused even with --force.
  CliResult r = RunArmbench("run " + (dir / "parent/sofpd_s/scenario.json") +
                            " --quiet --force --out " + (dir / "parent/sofpd_s"));
  ExpectBadInput(r, "an input of this run");
  // Anywhere else inside the parent: inside an armbench result, refused.
  r = RunArmbench("run " + (dir / "parent/sofpd_s/scenario.json") + " --quiet --out " +
                  (dir / "parent/again"));
  ExpectBadInput(r, "is inside the armbench result");
  // By default: results/runs/<child name>, which is one path component (exit 0), or bad input
  // while child names still carry the parent's '/' (exit 2, nothing created).
  r = RunArmbench("run " + (dir / "parent/sofpd_s/scenario.json") + " --quiet", in_dir);
  if (r.exit_code == 0) {
    ASSERT_EQ(Entries(dir / "results/runs").size(), 1u);
    EXPECT_TRUE(IsArmbenchResult(
        (fs::path(dir / "results/runs") / *Entries(dir / "results/runs").begin()).string()));
  } else {
    ExpectBadInput(r, "name");
    EXPECT_FALSE(fs::exists(dir / "results"));
  }
  EXPECT_EQ(Snapshot(dir / "parent"), parent);
}

// A write that fails (file size limit, EFBIG) is exit 3 in one line naming the file and the
// reason, and no result is left.
TEST(OutputSafety, WriteErrorIsExit3) {
  // The file size limit makes every write past 8 KiB fail with EFBIG (SIGXFSZ ignored), as a
  // full disk would with ENOSPC; no privileges needed.
  ScratchDir dir;
  CliResult r = RunArmbench(kShortRun + "--out " + (dir / "r"), "trap '' XFSZ; ulimit -f 16; ");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr(dir / "r/"));
  EXPECT_THAT(r.err, HasSubstr("cannot write: File too large"));
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_TRUE(Entries(dir.path()).empty());
}

// A real full disk: a 256 KiB tmpfs (needs root; skipped otherwise).
class TinyDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    mount_ = dir_ / "disk";
    fs::create_directory(mount_);
    if (geteuid() != 0 || mount("tmpfs", mount_.c_str(), "tmpfs", 0, "size=256k") != 0)
      GTEST_SKIP() << "cannot mount a tmpfs here";
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) umount(mount_.c_str());
  }
  ScratchDir dir_;
  std::string mount_;
  bool mounted_ = false;
};

// A run onto a full 256 KiB tmpfs is exit 3 in one line naming the file ("No space left on
// device"), and nothing is left on the disk.
TEST_F(TinyDisk, ResultsOnFullDiskExit3) {
  CliResult r = RunArmbench("run " + kScenarios + "arm3_sim2.json --set duration=2 --quiet --out " +
                            mount_ + "/r");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr(mount_ + "/r/"));
  EXPECT_THAT(r.err, HasSubstr("No space left on device"));
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_TRUE(Entries(mount_).empty());
}

// A clip onto a full disk is exit 3 in one line naming the clip; neither the clip nor the
// results are committed.
TEST_F(TinyDisk, ClipOnFullDiskExit3) {
  WriteFile(mount_ + "/filler", std::string(200 * 1024, 'x'));
  CliResult r = RunArmbench(kShortRun + "--set duration=2 --out " + (dir_ / "r") + " --video " +
                            mount_ + "/a.mp4 --size 320x240");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr(mount_ + "/a.mp4: cannot write"));
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_EQ(Entries(mount_), std::set<std::string>{"filler"});
  EXPECT_FALSE(fs::exists(dir_ / "r"));  // the results are not committed either
}

// --out / and a --frame onto a non-regular file (/dev/full) are one line of bad input, and
// nothing is written.
TEST(OutputSafety, OutputPathFlagsAreBadInput) {
  ScratchDir dir;
  ExpectBadInput(RunArmbench(kShortRun + "--out /"), "/: expected a directory to create");
  ExpectBadInput(RunArmbench(kShortRun + "--out " + (dir / "r") + " --frame 0.1 /dev/full"),
                 "/dev/full: cannot write: exists and is not a regular file");
  EXPECT_TRUE(Entries(dir.path()).empty());
}

}  // namespace
}  // namespace armbench::test_output_safety
