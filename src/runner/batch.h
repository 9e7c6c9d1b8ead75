// SPDX-License-Identifier: MIT
// Running a scenario as the user asked for it: a single run, or one run per variant, or one
// run per combination of the sweep's axes. Every child is a copy of the scenario with its
// overrides applied (the --set mechanism) and fully validated before anything runs. Children
// may run on several threads; results are collected by index, so they do not depend on the
// thread count.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "runner/result_tree.h"
#include "runner/run_view.h"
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

// One finished child, as values: nothing of the run's plugins or models is kept.
struct ChildResult {
  ChildSpec spec;
  Scenario scenario;       // the child's resolved scenario
  ArmLayout layout;        // as the MJCF declares it
  nlohmann::json metrics;  // null when the run failed
  nlohmann::json study;    // what the post-run hooks kept for the batch's report
  std::string failure;     // RunFailed message, empty on success
};

// A member of a batch or ensemble that has just finished, as values (runner/shard.h keeps it).
struct MemberDone {
  size_t member;             // batch: the child's index; ensemble: child * replicates + replicate
  const ChildSpec& spec;     // the child
  int replicate;             // 0-based replicate of an ensemble, -1 in a batch
  const Scenario& scenario;  // the member's resolved scenario (replicate applied)
  const nlohmann::json& metrics;  // null when it failed
  const nlohmann::json& study;
  const std::string& failure;  // empty on success
};

struct BatchOptions {
  int jobs = 1;
  bool quiet = false;
  // Write timeseries.csv of sweep children (single runs and variants write theirs unless
  // `series` is false).
  bool sweep_series = false;
  // false (--no-series): no timeseries.csv for single runs and variants either; their metrics
  // stream and figures that need the series (Fig. 3/4 data) are not written.
  bool series = true;
  // Called in order after each run, with its record still in memory (a study's analysis, a
  // clip's frames); not called for a run that failed.
  std::vector<PostRunHook> post_run;
  // Sharding (runner/shard.h): when set, only the members it accepts run and the batch returns
  // their values without the batch-level files and summary (the merge makes those).
  std::function<bool(size_t member)> run_member;
  // Called on the worker thread as soon as a member has finished (after its post-run hooks).
  std::function<void(const MemberDone&)> member_done;
};

struct BatchResult {
  std::vector<ChildResult> children;
  // What metrics.json at the top of the output holds before a study adds its report: the
  // single run's metrics, or {name, runs: {label: metrics}}.
  nlohmann::json metrics;
  bool any_failed = false;
};

// How many of `total` members this process runs: all, or those opt.run_member accepts (a shard).
size_t CountMembers(size_t total, const BatchOptions& opt);

// Runs every child (not an ensemble: runner/ensemble.h) and adds its files to `out`. Throws
// InputError.
BatchResult RunBatch(const Scenario& s, const BatchOptions& options, ResultTree& out);

// The batch-level values and files of finished children (what RunBatch does after running
// them): metrics.json's {name, runs} (or the single run's metrics) and the top scenario.json.
BatchResult CollectBatch(const Scenario& s, std::vector<ChildResult> children, ResultTree& out);
// The top scenario.json of a batch: the resolved scenario, each variant's set recorded as the
// patch from the resolved base to its resolved child (`children`, in ExpandChildren order).
nlohmann::json BatchScenarioJson(const Scenario& s, const std::vector<Scenario>& children);
// A child's own files: its scenario.json and, for a labelled child, metrics.json or FAILED.txt.
void AddChildFiles(const ChildResult& r, ResultTree& out);

// The view of a finished run handed to post-run hooks (runner/run_view.h).
RunView MakeRunView(const PreparedRun& run, size_t index, const std::string& label,
                    bool keeps_files, const Record& record, const nlohmann::json& metrics);
// Calls each hook in order and merges what it adds into metrics, study and files; hook i sees
// streams[i] (when given) as RunView::stream.
void RunPostRunHooks(const std::vector<PostRunHook>& hooks, const RunView& view,
                     nlohmann::json& metrics, nlohmann::json& study,
                     std::map<std::string, std::string>& files,
                     const std::vector<std::unique_ptr<RowAccumulator>>& streams = {});

// One run of a batch, analysed: the generic metrics and each hook's stream fed while it steps,
// then the hooks. The record is kept only when `write_series` or a hook needs it; `record` is
// non-null only with write_series.
struct AnalyzedRun {
  nlohmann::json metrics;
  nlohmann::json study;
  std::map<std::string, std::string> files;
  std::shared_ptr<const Record> record;
};
// Throws RunFailed.
AnalyzedRun ExecuteAndAnalyze(PreparedRun& run, const std::vector<PostRunHook>& hooks, size_t index,
                              const std::string& label, bool keeps_files, bool write_series);

// Adds `addition` into `target`: objects merge key by key (recursively), anything else
// replaces (null included, unlike a JSON merge patch).
void MergeInto(nlohmann::json& target, const nlohmann::json& addition);

}  // namespace armbench
