// SPDX-License-Identifier: MIT
// Replays inputs through the libFuzzer target bodies (fuzz/fuzz_harness.h) in the normal
// suite: the committed scenarios (the seed corpus) and every finding, as an inline case (a
// committed scenario plus --set lines) or a file in tests/data/fuzz/ (format: scenario
// document, then "\n--set PATH=JSON" lines; tools/fuzz.sh also seeds from there). Each case has
// its expected outcome; none may escape as another exception (exit 1).
#include <gtest/gtest.h>

#include <filesystem>

#include "build_info.h"
#include "cli_support.h"
#include "core/mujoco_hooks.h"
#include "fuzz_harness.h"

namespace armbench::fuzz::test_fuzz_regressions {
namespace {
namespace fs = std::filesystem;

using armbench::testing::ReadFile;

// A committed scenario plus --set lines, in the fuzz input format.
std::string WithSets(const std::string& scenario, const std::vector<std::string>& sets) {
  std::string bytes = ReadFile((fs::path(ARMBENCH_SOURCE_DIR) / "scenarios" / scenario).string());
  for (const auto& s : sets) bytes += "\n--set " + s;
  return bytes;
}

class FuzzRegressions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { InstallMujocoHooks(); }
};

// A fuzz input is a JSON document followed by "--set" lines; an override's value may span lines.
TEST_F(FuzzRegressions, InputFormatSplitsOverrideLines) {
  const FuzzInput in = SplitFuzzInput("{\"a\": 1}\n--set duration=1\n--set x={\n}");
  EXPECT_EQ(in.document, "{\"a\": 1}");
  ASSERT_EQ(in.sets.size(), 2u);
  EXPECT_EQ(in.sets[0], "duration=1");
  EXPECT_EQ(in.sets[1], "x={\n}");
}

// The seeds are valid, so the targets reach validation and the run, not only the JSON parser
// (er3_noise_study, an 18-run sweep, is beyond the harness bounds and skipped after loading).
// The structural mutator reaches what byte mutations rarely do: a sweep over a field with
// extreme values, a sweep or variants of which one runs without observers, an extreme number in
// a field; every mutant is a JSON document that keeps the input's --set lines, and each goes
// through the validate target as an outcome, never an escaping exception.
TEST_F(FuzzRegressions, StructuralMutantsAreOutcomes) {
  const std::string seed = WithSets("er3_table2.json", {"duration=0.02"});
  bool sweep = false, no_observers = false, extreme = false;
  for (unsigned k = 0; k < 40; ++k) {
    const std::string mutant = MutateStructure(seed, k);
    ASSERT_FALSE(mutant.empty()) << k;
    const FuzzInput in = SplitFuzzInput(mutant);
    ASSERT_EQ(in.sets, std::vector<std::string>{"duration=0.02"}) << k;
    const nlohmann::json doc = nlohmann::json::parse(in.document);
    sweep = sweep || doc.contains("sweep");
    no_observers = no_observers || !doc.contains("observers") ||
                   in.document.find("\"observers\": []") != std::string::npos;
    for (const std::string& n : ExtremeNumbers())
      extreme = extreme || in.document.find(n.substr(0, 6)) != std::string::npos;
    EXPECT_NO_THROW(ValidateTarget(mutant)) << mutant.substr(0, 400);
  }
  EXPECT_TRUE(sweep);
  EXPECT_TRUE(no_observers);
  EXPECT_TRUE(extreme);
  EXPECT_EQ(MutateStructure("not json\n--set duration=1", 3), "");
}

// Every committed scenario is accepted by the validate and short-run targets, except those
// beyond the harness bounds or with events beyond the 50 ms cap, which are skipped.
TEST_F(FuzzRegressions, SeedScenariosAccepted) {
  int accepted = 0;
  for (const auto& e : fs::directory_iterator(fs::path(ARMBENCH_SOURCE_DIR) / "scenarios")) {
    const std::string bytes = ReadFile(e.path().string());
    // Beyond the harness bounds, skipped after loading: the 18-cell x 8-seed noise study and the
    // 100-draw setpoint ensemble.
    const bool too_big = e.path().filename() == "er3_noise_study.json" ||
                         e.path().filename() == "arm3_random_setpoints.json";
    const Outcome expected = too_big ? Outcome::kSkipped : Outcome::kAccepted;
    EXPECT_EQ(ValidateTarget(bytes), expected) << e.path();
    // The collision scenarios' events lie beyond the run target's 50 ms cap: skipped there.
    const bool events_beyond_cap = bytes.find("\"disturbances\"") != std::string::npos;
    EXPECT_EQ(ShortRunTarget(bytes), events_beyond_cap ? Outcome::kSkipped : expected) << e.path();
    accepted += expected == Outcome::kAccepted;
  }
  EXPECT_GE(accepted, 7);
}

// Malformed JSON and a negative duration come back from the target as kBadInput, not thrown.
TEST_F(FuzzRegressions, BadInputIsAnOutcome) {
  EXPECT_EQ(ValidateTarget("{"), Outcome::kBadInput);
  EXPECT_EQ(ValidateTarget(WithSets("arm3_sim2.json", {"duration=-1"})), Outcome::kBadInput);
}

// --- Findings of the first fuzz runs, each fixed in the validator or the runner (exact input in
// each case); they stay as regressions.

// A run of zero steps passes validation, then the setpoint metrics index an empty record
// (SIGSEGV). Expected: bad input at load. src/scenario, src/runner/metrics.
TEST_F(FuzzRegressions, ZeroStepRunIsBadInput) {
  EXPECT_EQ(ShortRunTarget(WithSets("arm3_sim2.json", {"duration=1e-4"})), Outcome::kBadInput);
}

// log.every = 3e9 passes the positive-integer check and overflows int: the resolved
// scenario.json says -2147483648 (caught by the target's round-trip property). src/scenario.
TEST_F(FuzzRegressions, LogEveryBeyondIntIsBadInput) {
  EXPECT_EQ(ValidateTarget(WithSets("arm3_sim1.json", {"log.every=3e9"})), Outcome::kBadInput);
}

// Found by the structural mutator (an extreme integer in arm3_random_setpoints): any integer
// field beyond its member's type, here draws = 2^31, is bad input at load (the schema bounds
// every int member by its type), not a wrapped -2147483648. src/scenario/field_archives.h.
TEST_F(FuzzRegressions, IntBeyondItsTypeIsBadInput) {
  EXPECT_EQ(ValidateTarget(
                WithSets("arm3_random_setpoints.json", {"ensemble.setpoints.draws=2147483648"})),
            Outcome::kBadInput);
  EXPECT_EQ(ValidateTarget(WithSets("er3_table2.json", {"ensemble={\"seeds\": 3e9}"})),
            Outcome::kBadInput);
}

// control_period_steps = 3e9 likewise. src/scenario.
TEST_F(FuzzRegressions, ControlPeriodBeyondIntIsBadInput) {
  EXPECT_EQ(ValidateTarget(WithSets("arm3_sim1.json", {"control_period_steps=3e9"})),
            Outcome::kBadInput);
}

// Invalid UTF-8 in a --set value is accepted (validate says ok), then writing scenario.json
// throws nlohmann::json type_error 316 (exit 1). src/scenario/json_path.
TEST_F(FuzzRegressions, InvalidUtf8InSetValueIsBadInput) {
  EXPECT_EQ(ShortRunTarget(WithSets("arm3_sim1.json", {"description=\xff\xfe"})),
            Outcome::kBadInput);
}

// An array index beyond long: std::stol throws std::out_of_range (exit 1). src/scenario/json_path.
TEST_F(FuzzRegressions, HugeArrayIndexIsBadInput) {
  EXPECT_EQ(ValidateTarget(WithSets("er3_table2.json", {"observers[99999999999999999999].k1=1"})),
            Outcome::kBadInput);
}

// report=sweep on a variants scenario: json type_error inside the sweep report (exit 1).
// Expected: bad input or a run that works, never an internal error. src/studies/sweep_summary.cc.
TEST_F(FuzzRegressions, SweepReportOnVariants) {
  const Outcome o = ShortRunTarget(WithSets("arm3_sim2.json", {"report=sweep"}));
  EXPECT_TRUE(o == Outcome::kBadInput || o == Outcome::kAccepted) << OutcomeName(o);
}

// Found by an hour of fuzz_scenario: a "base" longer than a file name may be (NAME_MAX) made
// std::filesystem throw "File name too long" (exit 1). Expected: bad input naming `base`.
// src/scenario/scenario.cc.
TEST_F(FuzzRegressions, OverlongBaseNameIsBadInput) {
  EXPECT_EQ(ValidateTarget("{\"base\": \"" + std::string(300, 'y') + ".json\"}"),
            Outcome::kBadInput);
}

}  // namespace
}  // namespace armbench::fuzz::test_fuzz_regressions
