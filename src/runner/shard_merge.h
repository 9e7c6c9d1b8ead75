// SPDX-License-Identifier: MIT
// Reading shard directories back (runner/shard.h) for `armbench merge`: every check happens
// in LoadShards, before anything is written, so bad input merges nothing. The values are then
// handed to the same functions a single-machine run uses after running its members
// (CollectBatch / CollectEnsemble, then the study's report: studies/run_study.h), which is
// why a merge writes the same bytes.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/batch.h"
#include "runner/ensemble.h"
#include "runner/result_tree.h"
#include "scenario/scenario.h"

namespace armbench {

struct MemberRecord {
  nlohmann::json metrics;  // null when the member failed
  nlohmann::json study;
  std::string failure;      // empty on success
  std::string description;  // "member 12 (run noise=0.1, replicate 3)" (DescribeMember)
};

struct LoadedShards {
  Scenario scenario;                  // the parent, parsed from the shards' resolved scenario
  std::vector<MemberRecord> members;  // every member of the sweep, in member order
  // [{dir, shard: "K/N", invocation}]: where the merged values came from.
  nlohmann::json sources = nlohmann::json::array();
};

// Checks that `dirs` are shards of one sweep (same sweep_hash and shard count, each shard
// given once) that together hold every member exactly once, each with the hash of its resolved
// scenario (parsed against `studies`). Throws InputError with one line naming the file and field.
LoadedShards LoadShards(const std::vector<std::string>& dirs,
                        std::shared_ptr<const StudyCatalog> studies);

// The batch of a merged sweep or variants: every child's own files (AddChildFiles) and the
// batch-level ones (CollectBatch), added to `out`.
BatchResult MergedBatch(const LoadedShards& shards, ResultTree& out);
// The ensemble of merged replicates (CollectEnsemble).
EnsembleResult MergedEnsemble(const LoadedShards& shards, ResultTree& out);

}  // namespace armbench
