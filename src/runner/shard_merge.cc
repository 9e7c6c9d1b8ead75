// SPDX-License-Identifier: MIT
#include "runner/shard_merge.h"

#include <filesystem>
#include <map>
#include <regex>

#include "core/error.h"
#include "model/arm_model.h"
#include "runner/shard.h"

namespace armbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Manifest {
  std::string dir, path;
  json doc;
  ShardSpec shard;
};

// An integer field of `doc` (what the shard writer wrote), else InputError naming it.
long IntField(const json& doc, const json::json_pointer& where, const std::string& file,
              const std::string& field) {
  if (!doc.contains(where) || !doc.at(where).is_number_integer())
    throw InputError(file, field, "expected a whole number (is this a shard directory?)");
  return doc.at(where).get<long>();
}

Manifest ReadManifest(const std::string& dir) {
  Manifest m;
  m.dir = dir;
  m.path = (fs::path(dir) / "shard.json").string();
  std::error_code ec;
  if (!fs::is_regular_file(m.path, ec))
    throw InputError(dir +
                     ": not an armbench shard directory (no shard.json; make one with "
                     "armbench run SCENARIO --shard K/N --out " +
                     dir + ")");
  m.doc = ReadShardJson(m.path);
  if (IntField(m.doc, json::json_pointer("/armbench_shard"), m.path, "armbench_shard") != 1)
    throw InputError(m.path, "armbench_shard", "expected format 1");
  if (!m.doc.contains("sweep_hash") || !m.doc["sweep_hash"].is_string())
    throw InputError(m.path, "sweep_hash", "expected a string");
  m.shard.index =
      static_cast<int>(IntField(m.doc, json::json_pointer("/shard/index"), m.path, "shard.index"));
  m.shard.count =
      static_cast<int>(IntField(m.doc, json::json_pointer("/shard/count"), m.path, "shard.count"));
  if (m.shard.count < 1 || m.shard.index < 1 || m.shard.index > m.shard.count)
    throw InputError(m.path, "shard", "expected 1 <= index <= count");
  IntField(m.doc, json::json_pointer("/members"), m.path, "members");
  if (!m.doc.contains("scenario") || !m.doc["scenario"].is_object())
    throw InputError(m.path, "scenario", "expected the resolved scenario (an object)");
  return m;
}

// A merged child (ChildResult or EnsembleRun) as the run that made it had it: its spec, its
// resolved scenario and the arm's layout.
template <class Child>
void DescribeChild(const Scenario& parent, const ChildSpec& spec, Child& child) {
  child.spec = spec;
  child.scenario = ChildScenario(parent, spec);
  const Scenario& s = child.scenario;
  child.layout = ResolveArm(s.models->Get(s.model, s.file + ": model").get(), s.file + ": model");
}

// The shards are of one sweep, split the same way, each given once; returns them by index.
std::map<int, const Manifest*> CheckShardsAgree(const std::vector<Manifest>& manifests) {
  const Manifest& first = manifests.at(0);
  std::map<int, const Manifest*> by_index;
  for (const Manifest& m : manifests) {
    if (m.doc["sweep_hash"] != first.doc["sweep_hash"])
      throw InputError(m.path, "sweep_hash",
                       "differs from " + first.path +
                           ": shards of different sweeps (scenario, overrides, models or armbench "
                           "version); nothing merged");
    if (m.shard.count != first.shard.count)
      throw InputError(m.path, "shard.count",
                       "is " + std::to_string(m.shard.count) + " but " + first.path + " has " +
                           std::to_string(first.shard.count) + "; nothing merged");
    if (!by_index.emplace(m.shard.index, &m).second)
      throw InputError(m.path, "shard.index",
                       "shard " + m.shard.Text() + " is given twice (also " +
                           by_index[m.shard.index]->dir + "); nothing merged");
  }
  return by_index;
}

// The finished members of one shard (DIR/members/m<i>.json), each checked to belong to it and
// to the sweep, and found once; `found[i]` the file holding member i.
void ReadShardMembers(const Manifest& m, const std::vector<MemberInfo>& members,
                      std::vector<std::string>& found, LoadedShards& out) {
  const std::regex member_file(R"(m[0-9]+\.json)");
  std::error_code ec;
  const fs::path member_dir = fs::path(m.dir) / "members";
  if (!fs::is_directory(member_dir, ec)) return;  // no member finished: reported as missing
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(member_dir, ec))
    if (std::regex_match(e.path().filename().string(), member_file)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& path : files) {
    const std::string name = path.string();
    const json record = ReadShardJson(name);
    const long i = IntField(record, json::json_pointer("/member"), name, "member");
    if (i < 0 || static_cast<size_t>(i) >= members.size() || !m.shard.Holds(i))
      throw InputError(name, "member",
                       std::to_string(i) + " is not a member of shard " + m.shard.Text() +
                           " of this sweep; nothing merged");
    if (!found[i].empty())
      throw InputError(
          name, "member",
          "member " + std::to_string(i) + " is also in " + found[i] + "; nothing merged");
    if (record.value("scenario_hash", "") != members[i].hash)
      throw InputError(
          name, "scenario_hash",
          "does not match " + DescribeMember(members[i]) + " of the sweep; nothing merged");
    found[i] = name;
    MemberRecord& r = out.members[i];
    r.metrics = record.value("metrics", json());
    r.study = record.value("study", json());
    r.failure = record.value("failed", "");
    r.description = DescribeMember(members[i]);
  }
}

// A member no shard finished: bad input naming the first one and the shard to rerun.
void CheckNoneMissing(const std::vector<MemberInfo>& members, const std::vector<std::string>& found,
                      const Manifest& first, std::map<int, const Manifest*>& by_index) {
  size_t missing = 0;
  const MemberInfo* first_missing = nullptr;
  for (size_t i = 0; i < members.size(); ++i)
    if (found[i].empty() && !missing++) first_missing = &members[i];
  if (!first_missing) return;
  const int k = static_cast<int>(first_missing->member % first.shard.count) + 1;
  const std::string shard = std::to_string(k) + "/" + std::to_string(first.shard.count);
  throw InputError("merge: " + std::to_string(missing) + " of " + std::to_string(members.size()) +
                   " members missing, first " + DescribeMember(*first_missing) + ": " +
                   (by_index.count(k) ? "shard " + shard + " (" + by_index[k]->dir +
                                            ") has not finished it; rerun that shard with "
                                            "--resume"
                                      : "no directory of shard " + shard + " was given") +
                   "; nothing merged");
}

}  // namespace

LoadedShards LoadShards(const std::vector<std::string>& dirs,
                        std::shared_ptr<const StudyCatalog> studies) {
  std::vector<Manifest> manifests;
  for (const std::string& dir : dirs) manifests.push_back(ReadManifest(dir));
  const Manifest& first = manifests.at(0);
  std::map<int, const Manifest*> by_index = CheckShardsAgree(manifests);

  LoadedShards out;
  const std::string file = first.doc.value("scenario_file", first.path);
  out.scenario = ParseScenario(first.doc["scenario"], file, studies);
  const std::vector<MemberInfo> members = ListMembers(out.scenario);
  if (SweepHash(out.scenario, members.size()) != first.doc["sweep_hash"] ||
      first.doc["members"] != members.size())
    throw InputError(first.path, "scenario",
                     "does not give the sweep_hash recorded beside it (edited, or made by another "
                     "armbench version); nothing merged");

  std::vector<std::string> found(members.size());  // the file holding each member
  out.members.resize(members.size());
  for (const Manifest& m : manifests) {
    out.sources.push_back({{"dir", m.dir},
                           {"shard", m.shard.Text()},
                           {"invocation", m.doc.value("invocation", json())}});
    ReadShardMembers(m, members, found, out);
  }
  CheckNoneMissing(members, found, first, by_index);
  return out;
}

BatchResult MergedBatch(const LoadedShards& shards, ResultTree& out) {
  const Scenario& s = shards.scenario;
  std::vector<ChildSpec> specs = ExpandChildren(s);
  ARMBENCH_DEMAND(specs.size() == shards.members.size());
  std::vector<ChildResult> children(specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    ChildResult& c = children[i];
    DescribeChild(s, specs[i], c);
    c.metrics = shards.members[i].metrics;
    c.study = shards.members[i].study;
    c.failure = shards.members[i].failure;
    AddChildFiles(c, out);
  }
  return CollectBatch(s, std::move(children), out);
}

EnsembleResult MergedEnsemble(const LoadedShards& shards, ResultTree& out) {
  const Scenario& s = shards.scenario;
  std::vector<ChildSpec> specs = ExpandChildren(s);
  std::vector<Replicate> reps = ExpandReplicates(s);
  const size_t R = reps.size();
  ARMBENCH_DEMAND(specs.size() * R == shards.members.size());
  std::vector<EnsembleRun> runs(specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    EnsembleRun& er = runs[i];
    DescribeChild(s, specs[i], er);
    for (size_t k = 0; k < R; ++k) {
      const MemberRecord& r = shards.members[i * R + k];
      er.metrics.push_back(r.metrics);
      er.study.push_back(r.study);
      er.failures.push_back(r.failure);
    }
  }
  return CollectEnsemble(s, std::move(runs), std::move(reps), out);
}

}  // namespace armbench
