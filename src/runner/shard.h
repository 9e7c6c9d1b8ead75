// SPDX-License-Identifier: MIT
// Sharding a batch or an ensemble over machines: `armbench run SCENARIO --shard K/N` runs the
// members of shard K and keeps each finished member's values in its shard directory;
// `armbench merge` (runner/shard_merge.h) reloads them and makes the report.
//
// Members: a batch's member i is child i (a variant or sweep combination, in ExpandChildren
// order); an ensemble's is child * replicates + replicate (the order RunEnsembleBatch runs
// them in). Member i belongs to shard (i mod N) + 1: round robin rather than contiguous blocks,
// because a sweep's cost often grows along an axis (duration, noise that makes observers work
// harder), and blocks would give the last shard all the expensive cells. The assignment
// depends only on i and N, never on --jobs or on the machine.
//
// A shard directory:
//   shard.json                 {armbench_shard: 1, sweep_hash, shard: {index: K, count: N},
//                               members: total, scenario_file, scenario: the parent as its
//                               top scenario.json records it,
//                               invocation}
//   members/m<000012>.json     one per finished member: {member, run, replicate, seed,
//                               scenario_hash, metrics, study, failed?}
// Each member file is written to a temporary and renamed into place as the member finishes
// (registered with core/temp_registry.h, so an interrupt leaves only whole members), which is
// what --resume relies on: a member is complete when its file exists with the hash of the
// member's resolved scenario.
#pragma once

#include <cstddef>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "runner/batch.h"
#include "scenario/scenario.h"

namespace armbench {

struct ShardSpec {
  int index = 0;  // K, 1-based
  int count = 0;  // N; 0 = not sharded
  bool Holds(size_t member) const { return member % count == static_cast<size_t>(index - 1); }
  std::string Text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// "K/N" with 1 <= K <= N. Throws InputError naming `origin` (e.g. "--shard").
ShardSpec ParseShardSpec(const std::string& text, const std::string& origin);

// One member of a sweep, variants or ensemble, with the hash of its resolved scenario.
struct MemberInfo {
  size_t member = 0;
  size_t child = 0;    // index into ExpandChildren
  int replicate = -1;  // 0-based; -1 outside an ensemble
  std::string label;   // the child's label ("" for an ensemble of a single run)
  std::string hash;    // SHA-256 of the member's resolved scenario.json
};

// Every member of `s` in member order (see above).
std::vector<MemberInfo> ListMembers(const Scenario& s);
// SHA-256 of the resolved scenario of one member (the identity --resume checks).
std::string MemberHash(const Scenario& member_scenario);
// The parent scenario as a run's top scenario.json records it (BatchScenarioJson: it reparses
// to the same scenario), kept in shard.json for the merge.
nlohmann::json ShardScenarioJson(const Scenario& s);
// SHA-256 of ShardScenarioJson and the member count: shards of one sweep agree.
std::string SweepHash(const Scenario& s, size_t members);
// "member 12 (run noise=0.1, replicate 3)" for messages.
std::string DescribeMember(const MemberInfo& m);
// A shard's JSON file. Throws InputError naming it when it cannot be read or parsed.
nlohmann::json ReadShardJson(const std::string& path);
// members/m000012.json
std::string MemberFileName(size_t member);

// The shard directory being written by `armbench run --shard`.
class ShardWriter {
 public:
  // Creates (or, with `resume`, reopens) `dir`. An existing directory must be a shard
  // directory (holds shard.json) or empty; with resume its shard.json must name the same sweep
  // and shard. Throws InputError naming the file and field.
  ShardWriter(const std::string& dir, const Scenario& s, const ShardSpec& shard, bool resume,
              const nlohmann::json& invocation);
  // Members of this shard already complete in the directory (resume), by member index.
  const std::set<size_t>& complete() const { return complete_; }
  // Writes the member's file atomically (thread-safe). Throws WriteFailed.
  void Keep(const MemberDone& done);
  // The finished members that failed so far, "member 12 (...): message", in member order.
  std::vector<std::string> Failures() const;
  size_t written() const { return written_; }
  const std::vector<MemberInfo>& members() const { return members_; }

 private:
  std::string dir_;
  std::vector<MemberInfo> members_;
  std::set<size_t> complete_;
  mutable std::mutex mutex_;
  std::vector<std::pair<size_t, std::string>> failures_;
  size_t written_ = 0;
};

}  // namespace armbench
