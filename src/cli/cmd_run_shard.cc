// SPDX-License-Identifier: MIT
// `armbench run SCENARIO --shard K/N [--resume]`: one slice of a sweep's, variants' or
// ensemble's members, each kept in the shard directory as it finishes (runner/shard.h).
#include <cstdio>
#include <mutex>

#include "cli/commands.h"
#include "cli/invocation.h"
#include "core/error.h"
#include "runner/shard.h"
#include "studies/run_study.h"

namespace armbench {

namespace {

void CheckShardOptions(const RunArgs& a, const Scenario& s) {
  if (a.shard.empty())
    throw InputError(
        "--resume: needs --shard K/N (a whole run is written at once; run it as --shard 1/1 "
        "--out DIR to make it resumable, then armbench merge OUT DIR)");
  const char* unavailable = !a.video.empty()   ? "--video"
                            : !a.frame.empty() ? "--frame"
                            : a.plots          ? "--plots"
                            : a.sweep_series   ? "--sweep-series"
                                               : nullptr;
  if (unavailable)
    throw InputError(std::string("--shard: ") + unavailable +
                     " is not available with --shard (a shard keeps each member's metrics only); "
                     "use it on the merged result or on one run");
  if (s.variants.is_null() && s.sweep.is_null() && !s.ensemble)
    throw InputError("--shard: " + s.file +
                     " is a single run; shard a sweep, variants or an ensemble (--seeds N)");
}

}  // namespace

int RunShard(const RunArgs& a, Scenario s) {
  CheckShardOptions(a, s);
  const ShardSpec shard = ParseShardSpec(a.shard, "--shard");
  std::string dir = a.out;
  if (dir.empty()) {
    CheckPathComponent(s.name, s.file + ": name");
    dir = "results/shards/" + s.name + "/" + std::to_string(shard.index) + "-of-" +
          std::to_string(shard.count);
  }
  ShardWriter writer(dir, s, shard, a.resume, InvocationJson(a));
  size_t in_shard = 0;
  for (const MemberInfo& m : writer.members()) in_shard += shard.Holds(m.member);
  const size_t earlier = writer.complete().size();
  BatchOptions opt;
  opt.jobs = a.jobs;
  opt.quiet = a.quiet;
  opt.run_member = [&](size_t i) { return shard.Holds(i) && !writer.complete().count(i); };
  std::mutex progress;
  opt.member_done = [&](const MemberDone& done) {
    writer.Keep(done);
    if (a.quiet) return;
    std::lock_guard<std::mutex> lock(progress);
    std::fprintf(stderr, "armbench: shard %s: %zu/%zu members kept\n", shard.Text().c_str(),
                 earlier + writer.written(), in_shard);
  };
  ResultTree unused;  // a shard keeps members' values only; the merge writes the result files
  RunStudy(s, opt, unused);
  const std::vector<std::string> failures = writer.Failures();
  std::printf(
      "shard %s of %s: %zu of %zu members; %zu run now, %zu already complete, %zu "
      "failed; in %s\n",
      shard.Text().c_str(), s.name.c_str(), in_shard, writer.members().size(), writer.written(),
      earlier, failures.size(), dir.c_str());
  for (const std::string& f : failures) std::printf("  FAILED %s\n", f.c_str());
  std::fflush(stdout);
  return failures.empty() ? kExitOk : kExitRunFailed;
}

}  // namespace armbench
