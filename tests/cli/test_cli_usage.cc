// SPDX-License-Identifier: MIT
// The command line people live in: --version, help with examples/exit codes/outputs/docs,
// "did you mean" for misspelled commands and options, help text without CLI11 artefacts, and
// usage errors that are one line, exit 2 and point to the command's help.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_support.h"
#include "core/suggest.h"

namespace armbench::test_cli_usage {
namespace {

using armbench::testing::CliResult;
using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using ::testing::HasSubstr;
using ::testing::Not;

size_t Lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

// --version prints "armbench <version>", the MuJoCo version (2.2, mj_version() = 22x) and the
// build type.
TEST(CliUsage, VersionNamesMujocoAndBuild) {
  CliResult r = RunArmbench("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr(std::string("armbench ") + ARMBENCH_VERSION + "\n"));
  EXPECT_THAT(r.out, HasSubstr("MuJoCo 2.2"));
  EXPECT_THAT(r.out, HasSubstr("(mj_version() = 22"));
  EXPECT_THAT(r.out, HasSubstr("build type: "));
}

// The version line is the semantic version of CMakeLists' project(VERSION) and the commit it was
// built from, and CITATION.cff cites that same version.
TEST(CliUsage, VersionIsSemanticWithCommit) {
  CliResult r = RunArmbench("--version");
  EXPECT_THAT(r.out, ::testing::MatchesRegex(
                         "armbench [0-9]+\\.[0-9]+\\.[0-9]+ \\(([0-9a-f]{7,}(-dirty)?|unknown "
                         "commit)\\)\n(.|\n)*"));
  EXPECT_THAT(r.out, HasSubstr(std::string("armbench ") + ARMBENCH_SEMVER + " ("));
  const std::string citation = armbench::testing::ReadFile(ARMBENCH_SOURCE_DIR "/CITATION.cff");
  EXPECT_THAT(citation, HasSubstr(std::string("\nversion: ") + ARMBENCH_SEMVER + "\n"));
}

// --help, help and -h each show examples, the exit codes, the output layout, the docs page and
// the commands validate and compare.
TEST(CliUsage, HelpHasExamplesAndExitCodes) {
  for (const char* args : {"--help", "help", "-h"}) {
    CliResult r = RunArmbench(args);
    EXPECT_EQ(r.exit_code, 0) << args;
    for (const char* part :
         {"Examples:", "armbench run scenarios/er3_table2.json", "Exit codes:", "2 bad input",
          "3 the run failed", "1 internal error", "Outputs:", "results/runs/<scenario name>/",
          "docs/outputs.md", "validate", "compare"})
      EXPECT_THAT(r.out, HasSubstr(part)) << args;
  }
}

// No command's help shows CLI11's placeholders (TEXT, INT, FLOAT, REQUIRED, "[1 - 64]"); run's
// help shows its own ("--frame T FILE.png", "--jobs N (1-64)", "--set PATH=JSON").
TEST(CliUsage, HelpFreeOfLibraryArtefacts) {
  for (const char* args : {"run --help", "help run", "compare --help", "validate --help",
                           "list --help", "--help-all"}) {
    CliResult r = RunArmbench(args);
    EXPECT_EQ(r.exit_code, 0) << args;
    for (const char* artefact : {"TEXT", "INT", "FLOAT", " x 2", "[1 - 64]", "REQUIRED"})
      EXPECT_THAT(r.out, Not(HasSubstr(artefact))) << args;
  }
  CliResult run = RunArmbench("help run");
  EXPECT_THAT(run.out, HasSubstr("--frame T FILE.png"));
  EXPECT_THAT(run.out, HasSubstr("--jobs N (1-64)"));
  EXPECT_THAT(run.out, HasSubstr("--set PATH=JSON"));
  EXPECT_THAT(run.out, HasSubstr("Exit codes:"));
}

// check has an exit code of its own (4): its help lists every code it can return.
TEST(CliUsage, CheckHelpListsEveryExitCode) {
  CliResult r = RunArmbench("help check");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* code : {"Exit codes: 0 ", "; 2 bad input", "another scenario,", "; 3 --write",
                           "4 a figure outside its tolerance", "1 internal error"})
    EXPECT_THAT(r.out, HasSubstr(code));
}

// Writing is part of every command: a write error is exit 3 naming what could not be written,
// stdout included (the full-disk test of every command: tests/full_disk/).
TEST(CliUsage, StdoutWriteErrorIsExit3) {
  ScratchDir dir;
  // The harness redirects stdout last: the command ends before, with its own redirections.
  CliResult r = RunArmbench("list >/dev/full 2>" + (dir / "err") + "; exit $?");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(ReadFile(dir / "err"),
            "armbench: standard output: cannot write: No space left on device\n");
}

// compare's help says it needs --video or --frame, and compare without either is exit 2 in one
// line pointing to 'armbench compare --help'.
TEST(CliUsage, CompareNeedsVideoOrFrame) {
  CliResult r = RunArmbench("compare --help");
  EXPECT_THAT(r.out, HasSubstr("compare needs --video FILE or --frame T FILE.png"));
  CliResult bad = RunArmbench("compare scenarios/arm3_sim1.json");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("(see 'armbench compare --help')"));
  EXPECT_EQ(Lines(bad.err), 1u) << bad.err;
}

struct Typo {
  const char* args;
  const char* expected;
};

// A misspelt or missing command or option is exit 2 in one line "armbench: command line: ..."
// that suggests the near word ("did you mean 'run'?") or says what is required.
TEST(CliUsage, MisspellingsGetDidYouMean) {
  const Typo cases[] = {
      {"rnu scenarios/arm3_sim1.json", "unknown command 'rnu'; did you mean 'run'?"},
      {"valdate x.json", "did you mean 'validate'?"},
      {"run scenarios/arm3_sim1.json --outt /tmp/x",
       "unknown option '--outt' for 'run'; did you mean '--out'? (see 'armbench run --help')"},
      {"run scenarios/arm3_sim1.json --jbos 2", "did you mean '--jobs'?"},
      {"run scenarios/arm3_sim1.json --sweepseries", "did you mean '--sweep-series'?"},
      {"compare a.json --vidoe x.mp4", "did you mean '--video'? (see 'armbench compare --help')"},
      {"list --schemaa", "did you mean '--schema'?"},
      {"--verison", "did you mean '--version'?"},
      {"help rnu", "did you mean 'run'?"},
      {"frobnicate", "unknown command 'frobnicate'; expected one of: run, compare"},
      {"", "a command is required"},
      {"run", "scenario is required (see 'armbench run --help')"},
      {"run scenarios/arm3_sim1.json --jobs 0", "(see 'armbench run --help')"},
  };
  for (const Typo& t : cases) {
    CliResult r = RunArmbench(t.args);
    EXPECT_EQ(r.exit_code, 2) << t.args;
    EXPECT_THAT(r.err, HasSubstr(t.expected)) << t.args;
    EXPECT_EQ(Lines(r.err), 1u) << t.args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("armbench: command line: ", 0), 0u) << r.err;
  }
}

// A count option given 2.5, 1e3 or out of range (--seeds, --jobs, --bins, --plot-width, in run,
// calibrate, robustness and plot) is exit 2 in one line saying the integer range expected, and
// nothing is written.
TEST(CliUsage, NonIntegerCountIsBadInput) {
  // CLI11's range check alone let "2.5" through to say "not in range 1 to 100000".
  const Typo cases[] = {
      {"run scenarios/er3_table2.json --seeds 2.5",
       "--seeds: expected an integer 1..100000, got 2.5 (see 'armbench run --help')"},
      {"run scenarios/er3_table2.json --seeds 0", "--seeds: expected an integer 1..100000, got 0"},
      {"run scenarios/er3_table2.json --seeds 1e3", "--seeds: expected an integer 1..100000"},
      {"run scenarios/er3_table2.json --jobs 1.5", "--jobs: expected an integer 1..64, got 1.5"},
      {"calibrate scenarios/er3_table2.json --seeds 2.5",
       "--seeds: expected an integer 1..100000, got 2.5 (see 'armbench calibrate --help')"},
      {"calibrate scenarios/er3_table2.json --table-seeds -1",
       "--table-seeds: expected an integer 0..100000, got -1"},
      {"robustness scenarios/er3_table2.json --jobs 65", "--jobs: expected an integer 1..64"},
      // The figure options of run (and plot, below) say so too.
      {"run scenarios/er3_table2.json --plots --plot-width 1200.5",
       "--plot-width: expected an integer 300..8000, got 1200.5"},
      {"run scenarios/er3_table2.json --plots --bins 4e1", "--bins: expected an integer 1..100000"},
  };
  testing::ScratchDir dir;
  for (const Typo& t : cases) {
    CliResult r = RunArmbench(std::string(t.args) + " --out " + (dir / "out"));
    EXPECT_EQ(r.exit_code, 2) << t.args;
    EXPECT_EQ(r.err.rfind("armbench: command line: " + std::string(t.expected), 0), 0u) << r.err;
    EXPECT_EQ(Lines(r.err), 1u) << t.args << ": " << r.err;
    EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << t.args << ": something was written";
  }
  // plot's own figure options: checked before any directory is read.
  const std::pair<std::string, std::string> plot_cases[] = {
      {"plot " + dir.path().string() + " --bins 2.5",
       "--bins: expected an integer 1..100000, got 2.5 (see 'armbench plot --help')"},
      {"plot " + dir.path().string() + " --plot-width 299",
       "--plot-width: expected an integer 300..8000, got 299"}};
  for (const auto& [args, expected] : plot_cases) {
    CliResult r = RunArmbench(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err.rfind("armbench: command line: " + expected, 0), 0u) << r.err;
    EXPECT_EQ(Lines(r.err), 1u) << args << ": " << r.err;
  }
}

// EditDistance counts a swap of neighbours ("rnu" to "run") as one edit, and is otherwise the
// Levenshtein distance ("kitten" to "sitting": 3).
TEST(Suggest, TranspositionCountsOnce) {
  EXPECT_EQ(EditDistance("run", "run"), 0u);
  EXPECT_EQ(EditDistance("rnu", "run"), 1u);
  EXPECT_EQ(EditDistance("outt", "out"), 1u);
  EXPECT_EQ(EditDistance("", "list"), 4u);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);
}

// DidYouMean suggests the known word one or two edits away and nothing for an unrelated word.
TEST(Suggest, OnlyNearWordsAreSuggested) {
  const std::vector<std::string> known = {"--out", "--set", "--fps", "--frame", "--jobs"};
  EXPECT_EQ(DidYouMean("--outt", known), " did you mean '--out'?");
  EXPECT_EQ(DidYouMean("--fram", known), " did you mean '--frame'?");
  EXPECT_EQ(DidYouMean("--xyzzy", known), "");
  EXPECT_EQ(DidYouMean("--sat", known), " did you mean '--set'?");
}

}  // namespace
}  // namespace armbench::test_cli_usage
