// Running a scenario as the user asked for it: a single run, or one run per variant, or one
// run per combination of the sweep's axes. Every child is a copy of the scenario with its
// overrides applied (the --set mechanism) and fully validated before anything runs. Children
// may run on several threads; results are collected by index, so they do not depend on the
// thread count.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "runner/output_dir.h"
#include "runner/runner.h"
#include "scenario/scenario.h"

namespace armbench {

struct ChildSpec {
  std::string label;           // output subdirectory; "" for a single run
  nlohmann::json overrides;    // {PATH: value}
  nlohmann::json axis_values;  // sweep: {axis name: label}; variants: null
  // The child scenario, parsed once by ExpandChildren (null for the single run: the parent).
  std::shared_ptr<const Scenario> scenario;
};

// Expands variants/sweep (one empty-label child when neither is present) and parses and
// validates each child scenario once. Throws InputError naming the variant or combination.
std::vector<ChildSpec> ExpandChildren(const Scenario& s);
// The child's scenario: the one ExpandChildren parsed, else parsed now.
Scenario ChildScenario(const Scenario& parent, const ChildSpec& child);

struct ChildResult {
  ChildSpec spec;
  std::unique_ptr<PreparedRun> run;  // kept for the models a recorded track refers to
  nlohmann::json metrics;            // null when the run failed
  std::string failure;               // RunFailed message, empty on success
  std::optional<video::Track> track;
};

struct BatchOptions {
  int jobs = 1;
  bool quiet = false;
  std::optional<FrameRequest> frames;
  // Write timeseries.csv of sweep children (single runs and variants always write theirs).
  bool sweep_series = false;
};

struct BatchResult {
  std::vector<ChildResult> children;
  nlohmann::json metrics;  // what metrics.json at the top of the output holds
  std::string report;      // the study's table and claims ledger, printed by the CLI
  bool any_failed = false;
};

// Runs everything and writes into `out` (not committed here). Throws InputError.
BatchResult RunBatch(const Scenario& s, const BatchOptions& options, OutputDir& out);

}  // namespace armbench
