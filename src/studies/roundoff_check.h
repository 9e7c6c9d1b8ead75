// SPDX-License-Identifier: MIT
// The round-off check of a single run (scenario section roundoff_check): the same run, same
// seed, repeated `runs` times with a seeded last-bits perturbation of its initial angles
// (initial.perturbation = roundoff_check.size, perturbation_draw 1..runs), metrics only. Beside
// every figure of the unperturbed run it records the spread the perturbation causes: what a
// change of floating-point evaluation order (another compiler, FMA, a reordered rigid-body
// evaluation) may move it by, so that a difference inside that spread is not read as a result.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/batch.h"
#include "scenario/scenario.h"
#include "scenario/study_section.h"

namespace armbench {

// Scenario section roundoff_check, read by every study's run (studies/run_study.cc).
struct RoundoffCheckConfig {
  static constexpr const char* kPath = "roundoff_check";
  int runs = 0;          // perturbed copies; 0 = off
  double size = 1e-12;   // [rad]

  template <class Archive>
  void Serialize(Archive* a) {
    using R = ParamRule;
    a->Section(kPath,
               "round-off sensitivity of a single run: the run repeated with seeded last-bits "
               "perturbations of its initial angles, the spread reported beside every figure");
    a->Visit("runs", &runs, Rule(R::kNonNegativeInt).Max(kMaxRoundoffRuns).OmitDefault(),
             "perturbed copies of the run (same seed, initial.perturbation = size, "
             "perturbation_draw 1..runs); 0 = off; single runs only");
    a->Visit("size", &size, Rule(R::kPositive).OmitDefault(),
             "std [rad] of each copy's initial-angle perturbation, at most 1e-6");
  }
  // size is round-off sized; the check repeats a single run.
  void Check(const SectionContext& c) const;
  bool WrittenFor(const Scenario&) const { return true; }  // its defaults are omitted
};

// Its table entry (studies/registry.cc: a section every study shares).
StudySection RoundoffCheckSection();

// The scenario of copy `draw` (1-based) of the check: `s` with initial.perturbation = size and
// perturbation_draw = draw, the check itself off.
Scenario RoundoffCopyScenario(const Scenario& s, int draw);

// Runs the copies on opt.jobs threads with opt.post_run (the study's analysis) and returns
// metrics["roundoff_check"] = {runs, size, failed, figures: {path: {value, min, max, spread,
// runs}}}: per figure of `metrics` (the unperturbed run), the range over the unperturbed run
// and every copy, spread = max - min, and every run's value (runs[0] the unperturbed run, null
// where a copy failed). A copy that fails is named in `failed`.
nlohmann::json RunRoundoffCheck(const Scenario& s, const BatchOptions& opt,
                                const nlohmann::json& metrics);

// The spread of one figure path ("table2.max_error.improvement_percent[2]"); 0 when unknown.
double RoundoffSpread(const nlohmann::json& check, const std::string& path);
// [min, max] of a figure over the runs; both the value when unknown.
std::pair<double, double> RoundoffRange(const nlohmann::json& check, const std::string& path,
                                        double value);

// runs[] of a figure (NaN where missing); empty when unknown.
std::vector<double> RoundoffRuns(const nlohmann::json& check, const std::string& path);

// The printed summary: how many figures move at all, and the largest relative spreads.
std::string FormatRoundoffCheck(const nlohmann::json& check);

}  // namespace armbench
