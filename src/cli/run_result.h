// SPDX-License-Identifier: MIT
// A result directory of `armbench run` read back by `export` and `score`: its resolved scenario
// (DIR/scenario.json, which repeats the run exactly) and its metrics.json, checked to be one
// finished run or the --seeds ensemble of one run. The run is executed again from the scenario
// (same scenario and seed, identical numbers) to recover the full-rate record that a result
// does not keep (replicates write no series, log.every may thin it); the rerun's figures are
// compared with metrics.json, so a changed model or build is refused instead of scored.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/ensemble.h"
#include "scenario/scenario.h"

namespace armbench {

struct RunResult {
  std::string dir;
  Scenario scenario;                  // the run (an ensemble: its base, before replicates)
  nlohmann::json metrics;             // DIR/metrics.json
  std::vector<Replicate> replicates;  // an ensemble's, in order; empty for one run
};

// Throws InputError with one line naming the file and what was expected when `dir` is not the
// result of one finished run (no scenario.json / metrics.json, a shard, variants, a sweep, a
// failed run, a run with disturbances).
RunResult LoadRunResult(const std::string& dir);

// The scenario of replicate k (0-based) of an ensemble result, or the run itself.
Scenario MemberScenario(const RunResult& r, size_t k);
size_t MemberCount(const RunResult& r);  // replicates, or 1

// The run's observer ids, in order.
std::vector<std::string> ObserverIds(const Scenario& s);

// The file of replicate k in an export or estimates directory: replicate_<k+1>.csv.
std::string ReplicateFileName(size_t k);

// Throws InputError naming DIR/metrics.json and the first figure of the run's own (tracking,
// the observers `ids`) that the rerun does not reproduce bit for bit. `rerun` holds each
// member's generic metrics (runner/metrics.h), in order.
void CheckRerunReproduces(const RunResult& r, const std::vector<nlohmann::json>& rerun,
                          const std::vector<std::string>& ids);

}  // namespace armbench
