// SPDX-License-Identifier: MIT
// `armbench merge OUT DIR...`: the result directory a single-machine run writes, made from
// shard directories (runner/shard_merge.h). Only how it was made differs: metrics.json's
// "invocation" is the merge's command line with "merged_from" (each shard's directory and
// command line), and report.txt's header says "merged:" and names the shards.
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "cli/invocation.h"
#include "cli/result_files.h"
#include "core/error.h"
#include "core/temp_registry.h"
#include "runner/output_dir.h"
#include "runner/shard_merge.h"
#include "studies/run_study.h"
#include "studies/study.h"

namespace armbench {
namespace fs = std::filesystem;
using nlohmann::json;

void AddMergeOptions(CLI::App* app, MergeArgs& a) {
  app->add_option("out", a.out, "result directory to write (as armbench run --out)")->required();
  app->add_option("dirs", a.dirs, "shard directories (armbench run SCENARIO --shard K/N --out DIR)")
      ->required();
  app->add_flag("--force", a.force, "replace an existing OUT that is not an armbench result");
  app->add_flag("--quiet", a.quiet, "no progress messages");
}

namespace {

int MergeOrFail(const MergeArgs& a) {
  const LoadedShards shards =
      LoadShards(a.dirs, RegisteredStudyCatalog());  // every check before anything is written
  const Scenario& s = shards.scenario;
  OutputPolicy policy;
  policy.force = a.force;
  policy.inputs = {s.model};
  for (const std::string& dir : a.dirs)
    policy.inputs.push_back((fs::path(dir) / "shard.json").string());
  OutputDir out(a.out, policy);
  ResultTree files;
  StudyResult result = s.ensemble ? ReportEnsemble(s, MergedEnsemble(shards, files), files)
                                  : ReportBatch(s, MergedBatch(shards, files), files);
  // How it was made: this command, the overrides of the shards' command line, and the shards.
  RunArgs how;
  how.argv = a.argv;
  how.cwd = a.cwd;
  const json& first = shards.sources.at(0)["invocation"];
  if (first.is_object() && first.contains("sets")) how.sets = first["sets"];
  json invocation = InvocationJson(how);
  invocation["merged_from"] = shards.sources;
  std::string header = InvocationHeader(how);
  std::string from;
  for (const auto& src : shards.sources)
    from += (from.empty() ? "" : ", ") + src["dir"].get<std::string>() + " (shard " +
            src["shard"].get<std::string>() + ")";
  header.insert(header.size() - 1, "merged:    from " + from + "\n");
  AddResultFiles(result, invocation, header, files);
  try {
    WriteResultTree(files, out);
  } catch (const WriteFailed& e) {
    throw RunFailed(out.NameOutputs(e.what()));
  }
  out.Commit();
  // A failed member is a result: each is listed (also with --quiet), stdout stays the report a
  // single run prints.
  size_t failed = 0;
  for (const MemberRecord& m : shards.members) {
    if (m.failure.empty()) continue;
    ++failed;
    std::fprintf(stderr, "armbench: merge: FAILED %s: %s\n", m.description.c_str(),
                 m.failure.c_str());
  }
  if (!a.quiet)
    std::fprintf(stderr, "armbench: merged %zu shard%s (%zu members, %zu failed) into %s\n",
                 a.dirs.size(), a.dirs.size() == 1 ? "" : "s", shards.members.size(), failed,
                 out.final_dir().c_str());
  if (!result.report.empty()) std::fputs(result.report.c_str(), stdout);
  std::fflush(stdout);
  return result.any_failed ? kExitRunFailed : kExitOk;
}

}  // namespace

int CommandMerge(const MergeArgs& a) {
  InstallSignalCleanup();
  return MergeOrFail(a);
}

}  // namespace armbench
