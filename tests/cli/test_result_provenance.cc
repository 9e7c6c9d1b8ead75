// SPDX-License-Identifier: MIT
// Every result records how it was made (metrics.json "invocation", report.txt's first lines)
// and travels: the models it used are copied into DIR/models and named by relative paths with
// their SHA-256, so a result moved elsewhere reruns byte-identically, and a changed model is
// reported in one warning line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_support.h"
#include "scenario/model_files.h"

namespace armbench::test_result_provenance {
namespace {

using armbench::testing::CliResult;
using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kSource = ARMBENCH_SOURCE_DIR;

// metrics.json records argv, the --set overrides and the directory, and report.txt a command
// line that pastes back into sh ("--set 'controller.kp=[12, 6, 6]'").
TEST(Provenance, RecordsTheCommandLine) {
  ScratchDir dir;
  CliResult r = RunArmbench("run " + kSource +
                            "/scenarios/arm3_sim2.json --set duration=0.5 --set "
                            "'controller.kp=[12, 6, 6]' --quiet --out " +
                            (dir / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = json::parse(ReadFile(dir / "r/metrics.json"));
  const json inv = m["invocation"];
  EXPECT_EQ(inv["argv"][0], ARMBENCH_EXE);
  EXPECT_EQ(inv["argv"][1], "run");
  EXPECT_EQ(inv["argv"].back(), dir / "r");
  EXPECT_EQ(inv["sets"], json::parse(R"(["duration=0.5", "controller.kp=[12, 6, 6]"])"));
  EXPECT_EQ(inv["cwd"], fs::current_path().string());
  EXPECT_EQ(m["units"]["setpoint.settling_time"], "s");
  const std::string report = ReadFile(dir / "r/report.txt");
  EXPECT_EQ(report.rfind(std::string("command:   ") + ARMBENCH_EXE + " run ", 0), 0u) << report;
  EXPECT_THAT(report, HasSubstr("--set 'controller.kp=[12, 6, 6]'"));  // pastes back into sh
  EXPECT_THAT(report, HasSubstr("\ndirectory: " + fs::current_path().string() + "\n"));
  EXPECT_THAT(report, HasSubstr("\noverrides: duration=0.5 'controller.kp=[12, 6, 6]'\n"));
  EXPECT_THAT(report, HasSubstr("Claims ledger"));
}

// A private copy of the scenario and its model, so the test can take the model away.
std::string CopyScenario(const ScratchDir& dir, const std::string& model_xml) {
  fs::create_directories(dir / "src/scenarios");
  fs::create_directories(dir / "src/models");
  WriteFile(dir / "src/models/arm3.xml", model_xml);
  fs::copy_file(kSource + "/scenarios/arm3_sim2.json", dir / "src/scenarios/arm3_sim2.json");
  return dir / "src/scenarios/arm3_sim2.json";
}

// A result carries its model (same SHA-256); moved elsewhere with the original removed, it
// reruns without a warning to byte-identical series, and so does a child's scenario.json.
TEST(Provenance, MovedResultReruns) {
  ScratchDir dir;
  const std::string scenario = CopyScenario(dir, ReadFile(kSource + "/models/arm3.xml"));
  ASSERT_EQ(
      RunArmbench("run " + scenario + " --set duration=1 --quiet --out " + (dir / "a/r")).exit_code,
      0);
  // The result carries its model, named relative to each scenario.json, with its hash.
  const std::string hash = Sha256OfFile(kSource + "/models/arm3.xml", "test");
  EXPECT_EQ(Sha256OfFile(dir / "a/r/models/arm3.xml", "test"), hash);
  const json top = json::parse(ReadFile(dir / "a/r/scenario.json"));
  EXPECT_EQ(top["model"], "models/arm3.xml");
  EXPECT_EQ(top["provenance"]["model_sha256"]["model"], hash);
  const json child = json::parse(ReadFile(dir / "a/r/sofpd_s/scenario.json"));
  EXPECT_EQ(child["model"], "../models/arm3.xml");
  EXPECT_EQ(child["provenance"]["model_sha256"]["model"], hash);
  // Take the original away and move the result: it still reruns, to the same series.
  fs::remove_all(dir / "src");
  fs::create_directories(dir / "elsewhere");
  fs::rename(dir / "a/r", dir / "elsewhere/moved");
  CliResult again = RunArmbench("run " + (dir / "elsewhere/moved/scenario.json") +
                                " --quiet --out " + (dir / "rerun"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.err, "");  // no warning: the model is unchanged
  for (const char* f : {"sofpd_s/timeseries.csv", "sopd/timeseries.csv"}) {
    const std::string before = ReadFile(dir / (std::string("elsewhere/moved/") + f));
    EXPECT_GT(before.size(), 10000u);
    EXPECT_EQ(before, ReadFile(dir / (std::string("rerun/") + f))) << f;
  }
  // A child's scenario.json reruns too.
  CliResult one = RunArmbench("run " + (dir / "elsewhere/moved/sopd/scenario.json") +
                              " --quiet --out " + (dir / "one"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(ReadFile(dir / "one/timeseries.csv"),
            ReadFile(dir / "elsewhere/moved/sopd/timeseries.csv"));
}

// A result's model edited after the run gives one warning line from validate naming both files
// (exit 0); overriding the model with another file gives no warning.
TEST(Provenance, AChangedModelIsOneWarningLine) {
  ScratchDir dir;
  const std::string scenario = CopyScenario(dir, ReadFile(kSource + "/models/arm3.xml"));
  ASSERT_EQ(
      RunArmbench("run " + scenario + " --set duration=0.2 --quiet --out " + (dir / "r")).exit_code,
      0);
  WriteFile(dir / "r/models/arm3.xml",
            ReadFile(dir / "r/models/arm3.xml") + "<!-- edited after the run -->\n");
  CliResult v = RunArmbench("validate " + (dir / "r/scenario.json"));
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_EQ(std::count(v.err.begin(), v.err.end(), '\n'), 1) << v.err;
  EXPECT_THAT(v.err,
              HasSubstr("armbench: warning: " + (dir / "r/scenario.json") + ": model: model " +
                        (dir / "r/models/arm3.xml") + " changed since this result was made"));
  // Overriding the model names another file: nothing to warn about.
  CliResult o = RunArmbench("validate " + (dir / "r/scenario.json") + " --set model=" + kSource +
                            "/models/arm3.xml");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.err, "");
}

// A model that refers to other files (meshdir) is not copied into the result: one note line,
// and scenario.json names the model by its absolute path.
TEST(Provenance, ModelWithMeshdirKeepsPath) {
  ScratchDir dir;
  std::string xml = ReadFile(kSource + "/models/arm3.xml");
  xml = std::regex_replace(xml, std::regex("<compiler angle=\"radian\"/>"),
                           "<compiler angle=\"radian\" meshdir=\"meshes\"/>");
  ASSERT_NE(xml.find("meshdir"), std::string::npos);
  const std::string scenario = CopyScenario(dir, xml);
  CliResult r = RunArmbench("run " + scenario + " --set duration=0.2 --quiet --out " + (dir / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("armbench: note: model " + (dir / "src/models/arm3.xml") +
                               " refers to other files (meshdir=\"meshes\")"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "r/models"));
  EXPECT_EQ(json::parse(ReadFile(dir / "r/scenario.json"))["model"], dir / "src/models/arm3.xml");
}

}  // namespace
}  // namespace armbench::test_result_provenance
