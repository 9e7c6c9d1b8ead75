// SPDX-License-Identifier: MIT
#include "runner/shard.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/atomic_output.h"
#include "core/error.h"
#include "core/temp_registry.h"
#include "runner/ensemble.h"
#include "scenario/model_files.h"

namespace armbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A whole decimal number of at most 9 digits, or -1.
int ParseShardNumber(const std::string& text) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stoi(text);
}

}  // namespace

json ReadShardJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read it");
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    throw InputError(path, "", "not valid JSON");
  }
}

ShardSpec ParseShardSpec(const std::string& text, const std::string& origin) {
  const size_t slash = text.find('/');
  ShardSpec s;
  if (slash != std::string::npos) {
    s.index = ParseShardNumber(text.substr(0, slash));
    s.count = ParseShardNumber(text.substr(slash + 1));
  }
  if (slash == std::string::npos || s.index < 1 || s.count < 1 || s.index > s.count)
    throw InputError(origin + ": expected K/N with whole numbers 1 <= K <= N (e.g. 2/8), got '" +
                     text + "'");
  return s;
}

std::string MemberHash(const Scenario& member_scenario) {
  json resolved = ResolvedScenarioJson(member_scenario);
  resolved.erase("variants");
  resolved.erase("sweep");
  return Sha256Hex(resolved.dump());
}

nlohmann::json ShardScenarioJson(const Scenario& s) {
  std::vector<Scenario> children;
  for (const ChildSpec& c : ExpandChildren(s)) children.push_back(ChildScenario(s, c));
  return BatchScenarioJson(s, children);
}

std::string SweepHash(const Scenario& s, size_t members) {
  return Sha256Hex(ShardScenarioJson(s).dump() + "\nmembers " + std::to_string(members));
}

std::vector<MemberInfo> ListMembers(const Scenario& s) {
  const std::vector<ChildSpec> children = ExpandChildren(s);
  std::vector<MemberInfo> members;
  const std::vector<Replicate> reps = s.ensemble ? ExpandReplicates(s) : std::vector<Replicate>{};
  for (size_t c = 0; c < children.size(); ++c) {
    const Scenario child = ChildScenario(s, children[c]);
    if (!s.ensemble) {
      members.push_back({members.size(), c, -1, children[c].label, MemberHash(child)});
      continue;
    }
    for (size_t k = 0; k < reps.size(); ++k)
      members.push_back({members.size(), c, static_cast<int>(k), children[c].label,
                         MemberHash(ReplicateScenario(child, reps[k]))});
  }
  return members;
}

std::string DescribeMember(const MemberInfo& m) {
  std::string what;
  if (!m.label.empty()) what += "run " + m.label;
  if (m.replicate >= 0)
    what +=
        (what.empty() ? "" : ", ") + std::string("replicate ") + std::to_string(m.replicate + 1);
  return "member " + std::to_string(m.member) + (what.empty() ? "" : " (" + what + ")");
}

std::string MemberFileName(size_t member) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "members/m%06zu.json", member);
  return buf;
}

ShardWriter::ShardWriter(const std::string& dir, const Scenario& s, const ShardSpec& shard,
                         bool resume, const json& invocation)
    : dir_(dir), members_(ListMembers(s)) {
  const std::string manifest_path = (fs::path(dir) / "shard.json").string();
  std::error_code ec;
  const bool exists = fs::exists(dir, ec);
  const bool is_shard = fs::is_regular_file(manifest_path, ec);
  if (exists && !is_shard && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec)))
    throw InputError(dir +
                     ": exists and is not an armbench shard directory (it holds no "
                     "shard.json); give another --out or remove it");
  json manifest = {{"armbench_shard", 1},
                   {"sweep_hash", SweepHash(s, members_.size())},
                   {"shard", {{"index", shard.index}, {"count", shard.count}}},
                   {"members", members_.size()},
                   {"scenario_file", s.file},
                   {"scenario", ShardScenarioJson(s)},
                   {"invocation", invocation}};
  if (is_shard && resume) {
    const json old = ReadShardJson(manifest_path);
    if (old.value("sweep_hash", "") != manifest["sweep_hash"])
      throw InputError(manifest_path, "sweep_hash",
                       "holds a shard of another sweep (the scenario, its overrides, the models "
                       "or the armbench version differ); cannot --resume it");
    if (old.value("shard", json()) != manifest["shard"])
      throw InputError(manifest_path, "shard",
                       "holds shard " + old.value("shard", json()).dump() + ", not " +
                           shard.Text() + "; cannot --resume it");
    for (const MemberInfo& m : members_) {
      if (!shard.Holds(m.member)) continue;
      const std::string path = (fs::path(dir) / MemberFileName(m.member)).string();
      if (!fs::is_regular_file(path, ec)) continue;
      json record;
      try {
        record = ReadShardJson(path);
      } catch (const InputError&) {
        continue;  // not a whole member: run it again
      }
      if (record.value("scenario_hash", "") != m.hash) continue;
      complete_.insert(m.member);
      if (record.contains("failed"))
        failures_.push_back({m.member, DescribeMember(m) + ": " + record.value("failed", "")});
    }
  } else {
    if (is_shard) fs::remove_all(fs::path(dir) / "members", ec);  // a fresh run of the shard
    fs::create_directories(fs::path(dir) / "members", ec);
    if (ec) throw InputError(dir + ": cannot create the shard directory: " + ec.message());
  }
  fs::create_directories(fs::path(dir) / "members", ec);
  // Temporaries of a process killed with SIGKILL (the registry could not remove them): one
  // process writes a shard directory at a time, so none of them is in use.
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "members", ec))
    if (e.path().filename().string().rfind(".m", 0) == 0) fs::remove(e.path(), ec);
  WriteFileAtomically((fs::path(dir) / "shard.json").string(), manifest.dump(2) + "\n");
}

void ShardWriter::Keep(const MemberDone& done) {
  const MemberInfo& m = members_.at(done.member);
  json record = {{"member", done.member},
                 {"run", done.spec.label},
                 {"replicate", done.replicate >= 0 ? json(done.replicate + 1) : json()},
                 {"seed", done.scenario.seed},
                 {"scenario_hash", MemberHash(done.scenario)},
                 {"metrics", done.metrics},
                 {"study", done.study}};
  if (!done.failure.empty()) record["failed"] = done.failure;
  WriteFileAtomically((fs::path(dir_) / MemberFileName(done.member)).string(),
                      record.dump(2) + "\n");
  std::lock_guard<std::mutex> lock(mutex_);
  ++written_;
  if (!done.failure.empty())
    failures_.push_back({done.member, DescribeMember(m) + ": " + done.failure});
}

std::vector<std::string> ShardWriter::Failures() const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto sorted = failures_;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::string> lines;
  for (auto& [member, line] : sorted) lines.push_back(line);
  return lines;
}

}  // namespace armbench
