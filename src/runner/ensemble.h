// SPDX-License-Identifier: MIT
// Ensembles: paired replicates of every run of a scenario. Replicate k (1-based) of seed
// ensemble uses seed first_seed + k - 1, so any replicate reruns alone with --set seed=...;
// setpoint draws replace initial.q and reference.q by values drawn from their own seeded
// generator (draw d reruns alone with --set initial.q=... --set reference.q=...). Every
// observer rides on the same replicate, so observer comparisons are paired; with variants
// (controllers) every variant runs on every draw.
//
// Replicates keep only their metrics and the hooks' study json: their figures are accumulated
// while they step (no record is kept unless a hook reads it, runner/run_view.h), so memory
// grows neither with a replicate's duration nor with the replicate count; no time series is
// written, and results are collected by index so they do not depend on --jobs.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/batch.h"
#include "scenario/scenario.h"

namespace armbench {

struct Replicate {
  int index = 0;  // 0-based position in the ensemble
  std::uint64_t seed = 1;
  int draw = -1;  // setpoint draw (0-based), -1 without setpoint draws
  Eigen::VectorXd q0, q_d;
};

// Draws x seeds replicates (draw-major), in a fixed order.
std::vector<Replicate> ExpandReplicates(const Scenario& s);
// The scenario of one replicate: `base` with its seed (and setpoint draw) applied, exactly what
// --set seed=... (and --set initial.q=..., reference.q=...) gives.
Scenario ReplicateScenario(const Scenario& base, const Replicate& r);

// One run of the batch (a variant, a sweep cell or the single run) over every replicate.
struct EnsembleRun {
  ChildSpec spec;
  Scenario scenario;                    // the base child, before replicates
  ArmLayout layout;                     // as the MJCF declares it
  std::vector<nlohmann::json> metrics;  // per replicate; null where it failed
  std::vector<nlohmann::json> study;    // per replicate: what the post-run hooks kept
  std::vector<std::string> failures;    // per replicate; empty on success
};

struct EnsembleResult {
  std::vector<EnsembleRun> runs;
  std::vector<Replicate> replicates;
  // One per run; failure names the first failing replicate.
  std::vector<ChildResult> children;
  bool any_failed = false;
};

// Runs every (child, replicate) pair on opt.jobs threads (post-run hooks on each replicate)
// and adds the top scenario.json to `out`; the summaries over replicates are the caller's (a
// study). Throws InputError.
EnsembleResult RunEnsembleBatch(const Scenario& s, const BatchOptions& opt, ResultTree& out);
// What RunEnsembleBatch does after the runs: each run's first failure (`children`) and the top
// scenario.json.
EnsembleResult CollectEnsemble(const Scenario& s, std::vector<EnsembleRun> runs,
                               std::vector<Replicate> replicates, ResultTree& out);

}  // namespace armbench
