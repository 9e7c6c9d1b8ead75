// The README's "Using it" block runs and does what it says: every command of its first ```sh
// block is parsed from README.md (so the test cannot drift from the page), run in a scratch
// directory laid out like the checkout (build/armbench, scenarios/, models/; "/tmp/" in a
// command becomes the scratch directory's tmp/), and checked for the effect its comment claims.
// A command this test has no check for fails, so a new example needs a new check.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "build_info.h"
#include "cli_support.h"
#include "controllers/registry.h"
#include "observers/registry.h"
#include "references/reference.h"

namespace armbench {
namespace {

using armbench::testing::CliResult;
using armbench::testing::ReadFile;
using armbench::testing::ScratchDir;
using nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kSource = ARMBENCH_SOURCE_DIR;

// The commands of the first ```sh block after "## Using it", continuation lines joined and
// trailing comments removed.
std::vector<std::string> UsingItCommands() {
  const std::string readme = ReadFile(kSource + "/README.md");
  const size_t section = readme.find("\n## Using it\n");
  const size_t begin = readme.find("```sh\n", section);
  const size_t end = readme.find("\n```", begin + 6);
  if (section == std::string::npos || begin == std::string::npos) return {};
  std::stringstream block(readme.substr(begin + 6, end - begin - 6));
  std::vector<std::string> commands;
  std::string pending;
  for (std::string line; std::getline(block, line);) {
    line = std::regex_replace(line, std::regex("\\s+#.*$"), "");  // a comment after the command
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

TEST(ReadmeUsingItBlock, IsThere) { EXPECT_GE(UsingItCommands().size(), 8u); }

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
    auto shows_every = [&r](const auto& registry) {  // every registered plugin, no hand list
      for (const auto& info : registry)
        EXPECT_THAT(r.out, HasSubstr(std::string("  ") + info.name + ":"))
            << "list shows " << info.name;
    };
    shows_every(ControllerRegistry());
    shows_every(ObserverRegistry());
    shows_every(ReferenceRegistry());
  } else if (has(" compare ")) {
    const std::string clip = dir / std::regex_replace(cmd, std::regex(".*--video (\\S+).*"), "$1");
    ASSERT_TRUE(fs::exists(clip)) << clip;
    EXPECT_GT(fs::file_size(clip), 10000u);
    for (const char* v : {"lopd_s", "sofpd", "sofpd_s", "sopd", "sopd_s"})  // five controllers
      EXPECT_TRUE(fs::exists(
          dir / ("results/compare/arm3_all/arm3_all/" + std::string(v) + "/timeseries.csv")))
          << v << ": compare writes under results/compare/, never over run's results/runs/";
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
  } else if (has("--out ")) {
    const std::string out = dir / "tmp/sim2";
    for (const char* v : {"sofpd_s", "sopd"})  // SOFPD+S vs SOPD+
      EXPECT_TRUE(fs::exists(out + "/" + v + "/timeseries.csv")) << v;
    EXPECT_FALSE(fs::exists(runs + "arm3_sim2")) << "--out replaces the default directory";
  } else if (has("er3_table2.json")) {
    EXPECT_THAT(r.out, HasSubstr("Table 2")) << "prints Table 2";
    EXPECT_THAT(r.out, HasSubstr("T1 ["));
    EXPECT_TRUE(ReadJson(runs + "er3_table2/metrics.json").contains("table2"));
  } else {
    FAIL() << "no check for this README command; add one to " << __FILE__ << ": " << cmd;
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

}  // namespace
}  // namespace armbench
