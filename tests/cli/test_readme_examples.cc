// SPDX-License-Identifier: MIT
// The commands the front page and the docs show run and do what they say. The README's "Quick
// start" block and docs/cli.md's "Examples" block are parsed from the pages (so the test cannot
// drift from them), each command run in a scratch directory laid out like the checkout
// (build/armbench, scenarios/, models/; "/tmp/" in a command becomes the scratch directory's
// tmp/), and checked for the effect its comment claims. A command this test has no check for
// fails, so a new example needs a new check. Every other command line in a fenced block of
// README.md or docs/*.md (the long runs, the usage lines) is checked without running it: its
// command and options exist, the committed files it names exist, and its --set overrides load.
// Every relative link of those pages names a file that exists.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "build_info.h"
#include "cli_support.h"
#include "controllers/registry.h"
#include "observers/registry.h"
#include "references/reference.h"

namespace armbench::test_readme_examples {
namespace {

using armbench::testing::CliResult;
using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kSource = ARMBENCH_SOURCE_DIR;

// The lines of `block` as commands: continuation lines joined, trailing comments removed.
std::vector<std::string> Commands(const std::string& block) {
  std::stringstream in(block);
  std::vector<std::string> commands;
  std::string pending;
  for (std::string line; std::getline(in, line);) {
    line = std::regex_replace(line, std::regex("\\s+#.*$"), "");  // a comment after the command
    if (line.rfind("#", 0) == 0) line.clear();                    // a comment line
    const bool continued = !line.empty() && line.back() == '\\';
    if (continued) line.pop_back();
    pending += std::regex_replace(line, std::regex("^\\s+|\\s+$"), "") + " ";
    if (continued) continue;
    pending = std::regex_replace(pending, std::regex("\\s+$"), "");
    if (!pending.empty()) commands.push_back(pending);
    pending.clear();
  }
  return commands;
}

// The commands of the first ```sh block after `heading` in the page `page`.
std::vector<std::string> BlockAfter(const std::string& page, const std::string& heading) {
  const std::string text = ReadFile(kSource + "/" + page);
  const size_t section = text.find("\n" + heading + "\n");
  if (section == std::string::npos) return {};
  const size_t begin = text.find("```sh\n", section);
  if (begin == std::string::npos) return {};
  const size_t end = text.find("\n```", begin + 6);
  return Commands(text.substr(begin + 6, end - begin - 6));
}

std::vector<std::string> QuickStartCommands() { return BlockAfter("README.md", "## Quick start"); }
std::vector<std::string> CliExampleCommands() { return BlockAfter("docs/cli.md", "## Examples"); }

// The quick start and the CLI examples, each command once.
std::vector<std::string> UsingItCommands() {
  std::vector<std::string> all;
  for (const auto& list : {QuickStartCommands(), CliExampleCommands()})
    for (const auto& c : list)
      if (std::find(all.begin(), all.end(), c) == all.end()) all.push_back(c);
  return all;
}

// Runs `command` with /bin/sh in `dir`, which gets build/armbench, scenarios/ and models/.
CliResult RunInCheckoutLayout(const ScratchDir& dir, std::string command) {
  fs::create_directories(dir / "build");
  fs::create_directories(dir / "tmp");
  fs::create_symlink(ARMBENCH_EXE, dir / "build/armbench");
  fs::create_directory_symlink(kSource + "/scenarios", dir / "scenarios");
  fs::create_directory_symlink(kSource + "/models", dir / "models");
  command = std::regex_replace(command, std::regex("(^|\\s)/tmp/"), "$1" + (dir / "tmp/"));
  const std::string sh = "cd '" + dir.path().string() + "' && " + command + " >" +
                         (dir / "stdout") + " 2>" + (dir / "stderr") + " </dev/null";
  const int status = std::system(sh.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(dir / "stdout");
  r.err = ReadFile(dir / "stderr");
  return r;
}

json ReadJson(const std::string& path) {
  const std::string text = ReadFile(path);
  EXPECT_FALSE(text.empty()) << path << " is missing";
  return text.empty() ? json() : json::parse(text);
}

// Three commands render every frame of a 12-20 s run or run the whole 144-run noise study:
// as written they take 33-93 s, over the per-test timeout on the loaded 2-core machine. They
// run here with overrides appended (a later --set wins): a shorter run (the noise study also
// 2 of its 8 seeds), and for the two clips a smaller, sparser clip; long enough for what the
// check reads: a clip and the still at t = 5 s from the front camera, the five compared runs,
// the summary's 18 rows. Every other command runs exactly as written.
std::string WithinTheTimeout(const std::string& cmd) {
  auto has = [&](const char* text) { return cmd.find(text) != std::string::npos; };
  const std::string small_clip = " --size 320x240 --fps 10";
  if (has(" run ") && has("--video") && has("--frame"))
    return cmd + " --set duration=5.5" + small_clip;
  if (has(" compare ") && has("--video")) return cmd + " --set duration=2" + small_clip;
  if (has("er3_noise_study")) return cmd + " --set duration=2 --set ensemble.seeds=2";
  return cmd;
}

class ReadmeUsingIt : public ::testing::TestWithParam<std::string> {};

// The front page shows a quick start and docs/cli.md the full set of examples.
TEST(ReadmeUsingItBlock, IsThere) {
  EXPECT_GE(QuickStartCommands().size(), 4u);
  EXPECT_GE(CliExampleCommands().size(), 8u);
}

// `armbench list` shows every registered plugin (from the registries, no hand list).
void ExpectListShowsEveryPlugin(const CliResult& r) {
  auto shows_every = [&r](const auto& registry) {  // every registered plugin, no hand list
    for (const auto& info : registry)
      EXPECT_THAT(r.out, HasSubstr(std::string("  ") + info.name + ":"))
          << "list shows " << info.name;
  };
  shows_every(ControllerRegistry());
  shows_every(ObserverRegistry());
  shows_every(ReferenceRegistry());
}

// The variants a result holds, from its own resolved scenario.json (no hand list of them).
std::vector<std::string> VariantNames(const std::string& result_dir) {
  const json scenario = ReadJson(result_dir + "/scenario.json");
  std::vector<std::string> names;
  for (const auto& v : scenario.at("variants")) names.push_back(v.at("name").get<std::string>());
  EXPECT_FALSE(names.empty()) << result_dir << " holds variants";
  return names;
}

// `armbench compare --video` writes the clip and each controller's run under results/compare/.
void ExpectCompareWritesItsOwnTree(const std::string& cmd, const ScratchDir& dir) {
  const std::string clip = dir / std::regex_replace(cmd, std::regex(".*--video (\\S+).*"), "$1");
  ASSERT_TRUE(fs::exists(clip)) << clip;
  EXPECT_GT(fs::file_size(clip), 10000u);
  const std::string result = dir / "results/compare/arm3_all/arm3_all";
  for (const std::string& v : VariantNames(result))
    EXPECT_TRUE(fs::exists(result + "/" + v + "/timeseries.csv"))
        << v << ": compare writes under results/compare/, never over run's results/runs/";
}

// A --set controller.kp override reaches every variant of the run (none shadowed).
void ExpectOverrideReachesEveryVariant(const std::string& cmd, const std::string& runs) {
  const json kp =
      json::parse(std::regex_replace(cmd, std::regex(".*controller\\.kp=(\\S+).*"), "$1"));
  const std::string base = runs + "arm3_sim1/";
  EXPECT_EQ(ReadJson(base + "scenario.json")["duration"], 3.0);
  std::vector<std::string> shadowed;
  for (const auto& e : fs::directory_iterator(base)) {
    if (!fs::exists(e.path() / "scenario.json")) continue;
    const json child = ReadJson((e.path() / "scenario.json").string());
    EXPECT_EQ(child["duration"], 3.0) << e.path();
    if (child["controller"]["kp"] != kp) shadowed.push_back(e.path().filename().string());
  }
  EXPECT_TRUE(shadowed.empty()) << "controller.kp override did not reach variant(s) "
                                << (shadowed.empty() ? "" : shadowed[0]);
}

// Each quick-start and docs/cli.md command runs (exit 0) in a checkout layout and does what its
// text says: the replicates, figures, clip, sweep rows or override it names are there.
TEST_P(ReadmeUsingIt, RunsAndDoesWhatItSays) {
  const std::string cmd = GetParam();
  ScratchDir dir;
  const CliResult r = RunInCheckoutLayout(dir, WithinTheTimeout(cmd));
  ASSERT_EQ(r.exit_code, 0) << WithinTheTimeout(cmd) << "\n" << r.err;
  auto has = [&](const char* text) { return cmd.find(text) != std::string::npos; };
  const std::string runs = dir / "results/runs/";
  if (has("--seeds ")) {
    const int seeds = std::stoi(std::regex_replace(cmd, std::regex(".*--seeds (\\d+).*"), "$1"));
    const json m = ReadJson(runs + "er3_table2/metrics.json");
    EXPECT_EQ(m["ensemble"]["replicates"], seeds) << "one replicate per seed";
    EXPECT_TRUE(fs::exists(runs + "er3_table2/ensemble.csv"));
    EXPECT_THAT(r.out, HasSubstr("mean ± 95% CI")) << "Table 2 with intervals";
  } else if (has("--plots")) {
    EXPECT_TRUE(fs::exists(runs + "arm3_all/report.html"));
    EXPECT_TRUE(fs::exists(runs + "arm3_all/figures/comparison.png") ||
                !fs::is_empty(runs + "arm3_all/figures"))
        << "figures drawn";
  } else if (has(" validate ")) {
    EXPECT_THAT(r.out, HasSubstr(": ok (")) << "validate prints ok";
  } else if (has(" list --schema")) {
    EXPECT_THAT(r.out, HasSubstr("sensors.position")) << "list --schema shows every field";
    EXPECT_THAT(r.out, HasSubstr("noise_std"));
  } else if (has(" list")) {
    ExpectListShowsEveryPlugin(r);
  } else if (has(" compare ")) {
    ExpectCompareWritesItsOwnTree(cmd, dir);
  } else if (has("--video") && has("--frame")) {
    for (const char* f : {"er3.mp4", "er3.png"}) {
      ASSERT_TRUE(fs::exists(dir / f)) << f;
      EXPECT_GT(fs::file_size(dir / f), 1000u) << f;
    }
  } else if (has("er3_noise_study")) {
    const std::string summary = ReadFile(runs + "er3_noise_study/summary.csv");
    EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 1 + 18)
        << "one row per cell of the 18-cell sweep";
  } else if (has("noise_std=") && has("mass_scale=")) {
    const json s = ReadJson(runs + "er3_table2/scenario.json");
    EXPECT_EQ(s["sensors"]["position"]["noise_std"], 1e-3) << "the noise override is applied";
    ASSERT_EQ(s["observers"].size(), 3u);
    for (const auto& o : s["observers"])
      EXPECT_EQ(o["nominal"]["mass_scale"], 1.05) << "the mismatch reaches " << o["id"];
    EXPECT_EQ(ReadJson(runs + "er3_table2/metrics.json")["invocation"]["sets"].size(), 2u);
  } else if (has("controller.kp=")) {
    ExpectOverrideReachesEveryVariant(cmd, runs);
  } else if (has("--out ")) {
    const std::string out = dir / "tmp/sim2";
    for (const std::string& v : VariantNames(out))
      EXPECT_TRUE(fs::exists(out + "/" + v + "/timeseries.csv")) << v;
    EXPECT_FALSE(fs::exists(runs + "arm3_sim2")) << "--out replaces the default directory";
  } else if (has("er3_table2.json")) {
    EXPECT_THAT(r.out, HasSubstr("Table 2")) << "prints Table 2";
    EXPECT_THAT(r.out, HasSubstr("T1 ["));
    EXPECT_TRUE(ReadJson(runs + "er3_table2/metrics.json").contains("table2"));
  } else {
    FAIL() << "no check for this example command; add one to " << __FILE__ << ": " << cmd;
  }
}

std::string Label(const ::testing::TestParamInfo<std::string>& info) {
  std::string words =
      std::regex_replace(info.param, std::regex("build/armbench |scenarios/|\\.json"), "");
  std::string label = std::to_string(info.index) + "_";
  for (char c : words.substr(0, 40)) label += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return label;
}

INSTANTIATE_TEST_SUITE_P(Commands, ReadmeUsingIt, ::testing::ValuesIn(UsingItCommands()), Label);

// README.md and every page of docs/, relative to the source tree.
std::vector<std::string> Pages() {
  std::vector<std::string> pages = {"README.md"};
  for (const auto& e : fs::directory_iterator(kSource + "/docs"))
    if (e.path().extension() == ".md") pages.push_back("docs/" + e.path().filename().string());
  std::sort(pages.begin() + 1, pages.end());
  return pages;
}

struct DocCommand {
  std::string page, command;
};
void PrintTo(const DocCommand& c, std::ostream* os) { *os << c.page << ": " << c.command; }

// The command lines of every fenced block of the pages that are not run above: lines that start
// with build/armbench, armbench or tools/.
std::vector<DocCommand> DocCommands() {
  const std::vector<std::string> run = UsingItCommands();
  std::vector<DocCommand> commands;
  for (const std::string& page : Pages()) {
    std::stringstream in(ReadFile(kSource + "/" + page));
    std::string block;
    bool inside = false;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("```", 0) != 0) {
        if (inside) block += line + "\n";
        continue;
      }
      if (inside)
        for (const std::string& c : Commands(block))
          if (std::regex_search(c, std::regex("^(build/armbench |armbench |tools/)")) &&
              std::find(run.begin(), run.end(), c) == run.end())
            commands.push_back({page, c});
      inside = !inside;
      block.clear();
    }
  }
  return commands;
}

std::vector<std::string> Words(const std::string& command) {
  std::stringstream in(command);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(std::regex_replace(w, std::regex("^\\[|\\]$"), ""));
  return words;
}

// `armbench help [COMMAND]`, asked once per command.
const std::string& HelpOf(const std::string& command) {
  static std::map<std::string, std::string> help;
  if (!help.count(command)) help[command] = RunArmbench("help " + command).out;
  return help[command];
}

class DocsCommandBlocks : public ::testing::TestWithParam<DocCommand> {};

// A command line shown in the docs names a command and options armbench has, files that exist,
// and overrides that load; a tool it names exists and is executable.
TEST_P(DocsCommandBlocks, NamesWhatExists) {
  const DocCommand& doc = GetParam();
  SCOPED_TRACE(doc.page + ": " + doc.command);
  const std::vector<std::string> words = Words(doc.command);
  if (words[0].rfind("tools/", 0) == 0) {
    const fs::path tool = kSource + "/" + words[0];
    ASSERT_TRUE(fs::exists(tool)) << tool;
    EXPECT_NE(fs::status(tool).permissions() & fs::perms::owner_exec, fs::perms::none) << tool;
    return;
  }
  ASSERT_GE(words.size(), 2u);
  const std::string& command = words[1];
  if (command.rfind("--", 0) != 0) {
    ASSERT_TRUE(std::regex_search(HelpOf(""), std::regex("\n  " + command + " ")))
        << "armbench has no command '" << command << "'";
  }
  const std::string& help = HelpOf(command.rfind("--", 0) == 0 ? "" : command);
  std::string sets;
  for (size_t i = 1; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w.rfind("--", 0) == 0) {
      const std::string option = w.substr(0, w.find('='));
      EXPECT_TRUE(std::regex_search(help, std::regex("[ ,]" + option + "[ \n]")))
          << "armbench " << command << " has no option " << option;
      if (option == "--set" && i + 1 < words.size()) sets += " --set " + words[i + 1];
    }
    if (std::regex_search(w, std::regex("^(scenarios|models|results/golden)/[^*{]+$"))) {
      EXPECT_TRUE(fs::exists(kSource + "/" + w)) << w << " does not exist";
    }
  }
  const bool loads_a_scenario =
      std::set<std::string>{"run", "validate", "calibrate", "robustness"}.count(command) > 0;
  if (loads_a_scenario && !sets.empty() && words.size() > 2 &&
      words[2].rfind("scenarios/", 0) == 0) {
    const CliResult r = RunArmbench("validate " + kSource + "/" + words[2] + sets);
    EXPECT_EQ(r.exit_code, 0) << "the overrides do not load: " << r.err;
  }
}

std::string DocLabel(const ::testing::TestParamInfo<DocCommand>& info) {
  std::string label = std::to_string(info.index) + "_";
  const std::string page = fs::path(info.param.page).stem().string();
  for (char c : page) label += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return label;
}

INSTANTIATE_TEST_SUITE_P(Docs, DocsCommandBlocks, ::testing::ValuesIn(DocCommands()), DocLabel);

// The docs show command lines (so the check above has something to check).
TEST(DocsCommandBlocksList, IsThere) { EXPECT_GE(DocCommands().size(), 10u); }

// Every relative link of README.md and docs/*.md names a file of the source tree.
TEST(DocsLinks, NameFilesThatExist) {
  const std::regex link("\\]\\(([^)#\\s]+)(#[^)]*)?\\)");
  for (const std::string& page : Pages()) {
    const std::string text = ReadFile(kSource + "/" + page);
    for (std::sregex_iterator m(text.begin(), text.end(), link), end; m != end; ++m) {
      const std::string target = (*m)[1];
      if (std::regex_search(target, std::regex("^[a-z]+:"))) continue;  // https:, mailto:
      const fs::path file = fs::path(kSource) / fs::path(page).parent_path() / target;
      EXPECT_TRUE(fs::exists(file)) << page << " links to " << target << ", which does not exist";
    }
  }
}

}  // namespace
}  // namespace armbench::test_readme_examples
