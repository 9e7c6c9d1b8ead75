// SPDX-License-Identifier: MIT
#include "runner/batch.h"

#include <set>

#include "core/error.h"
#include "runner/ensemble.h"
#include "runner/metrics.h"
#include "runner/parallel_for.h"
#include "runner/progress.h"
#include "runner/reusable_data.h"
#include "scenario/json_path.h"
#include "scenario/names.h"

namespace armbench {
using nlohmann::json;

std::vector<ChildSpec> ExpandChildren(const Scenario& s) {
  std::vector<ChildSpec> children;
  if (!s.variants.is_null()) {
    for (const auto& v : s.variants)
      children.push_back({v["name"].get<std::string>(), v["set"], nullptr, nullptr});
  } else if (!s.sweep.is_null()) {
    children.push_back({"", json::object(), json::object(), nullptr});
    for (const auto& axis : s.sweep["axes"]) {
      std::vector<ChildSpec> next;
      for (const auto& c : children) {
        for (size_t k = 0; k < axis["values"].size(); ++k) {
          ChildSpec d = c;
          const json& value = axis["values"][k];
          const auto& paths = axis["paths"];
          for (size_t p = 0; p < paths.size(); ++p)
            d.overrides[paths[p].get<std::string>()] = paths.size() > 1 ? value[p] : value;
          const std::string label = SweepValueLabel(axis, k);
          d.axis_values[axis["name"].get<std::string>()] = label;
          d.label += (d.label.empty() ? "" : "_") + axis["name"].get<std::string>() + "=" + label;
          next.push_back(d);
        }
      }
      children = std::move(next);
    }
  } else {
    children.push_back({"", json::object(), nullptr, nullptr});
  }
  std::set<std::string> labels;
  for (const auto& c : children) {
    if (c.label.empty()) continue;
    if (!labels.insert(c.label).second)
      throw InputError(s.file, "sweep",
                       "two combinations have the same directory name \"" + c.label +
                           "\"; give the axes distinct labels");
    CheckName(c.label, s.file, "sweep (combination " + c.label + ")", kMaxScenarioNameLength);
  }
  for (auto& c : children)  // validate every child before running any
    if (!c.label.empty()) c.scenario = std::make_shared<const Scenario>(ChildScenario(s, c));
  return children;
}

Scenario ChildScenario(const Scenario& parent, const ChildSpec& child) {
  if (child.label.empty()) return parent;
  if (child.scenario) return *child.scenario;
  json doc = parent.raw;
  doc.erase("variants");
  doc.erase("sweep");
  const std::string origin =
      parent.file + ": " + (parent.variants.is_null() ? "sweep " : "variants ") + child.label;
  for (auto it = child.overrides.begin(); it != child.overrides.end(); ++it)
    SetJsonPath(doc, it.key(), it.value(), origin + ": " + it.key());
  // A child is one run named "<parent>.<label>" (one path component: rerunning its
  // scenario.json gets its own default output directory). The parent reports on all children;
  // a child keeps only a report a single run makes.
  const std::string base_name = doc.contains("name") && doc["name"].is_string()
                                    ? doc["name"].get<std::string>()
                                    : parent.name;
  doc["name"] = base_name + "." + child.label;
  doc["report"] = parent.studies->ChildReport(parent.report);
  try {
    Scenario s = ParseScenario(doc, parent.file, parent.studies, parent.models);
    // metrics.json keeps the name it had before child names became one path component, so
    // the pinned results (results/golden) stay byte-identical.
    s.metrics_name = base_name + "/" + child.label;
    return s;
  } catch (const InputError& e) {
    std::string what = e.what();
    if (what.rfind(parent.file + ": ", 0) == 0) what = what.substr(parent.file.size() + 2);
    throw InputError(origin + ": " + what);
  }
}

void MergeInto(json& target, const json& addition) {
  if (!target.is_object() || !addition.is_object()) {
    target = addition;
    return;
  }
  for (auto it = addition.begin(); it != addition.end(); ++it)
    MergeInto(target[it.key()], it.value());
}

RunView MakeRunView(const PreparedRun& run, size_t index, const std::string& label,
                    bool keeps_files, const Record& record, const json& metrics) {
  std::optional<Eigen::VectorXd> setpoint;
  if (run.reference->IsSetpoint()) {
    const int n = run.scenario.n;
    Eigen::VectorXd q(n), qd(n), qdd(n);
    run.reference->Evaluate(0, q, qd, qdd);
    setpoint = q;
  }
  return RunView{index,           label,
                 keeps_files,     run.scenario,
                 run.layout,      record,
                 metrics,         run.scenario.torque_lag,
                 run.model,       std::move(setpoint),
                 *run.controller, run.observers,
                 run.disturbances};
}

size_t CountMembers(size_t total, const BatchOptions& opt) {
  if (!opt.run_member) return total;
  size_t n = 0;
  for (size_t i = 0; i < total; ++i) n += opt.run_member(i) ? 1 : 0;
  return n;
}

void RunPostRunHooks(const std::vector<PostRunHook>& hooks, const RunView& view, json& metrics,
                     json& study, std::map<std::string, std::string>& files,
                     const std::vector<std::unique_ptr<RowAccumulator>>& streams) {
  for (size_t i = 0; i < hooks.size(); ++i) {
    RunAnalysis a;
    RunView v = view;
    v.stream = i < streams.size() ? streams[i].get() : nullptr;
    hooks[i](v, a);
    if (!a.metrics.is_null()) MergeInto(metrics, a.metrics);
    if (!a.study.is_null()) MergeInto(study, a.study);
    for (auto& [name, content] : a.files) files[name] = std::move(content);
  }
}

namespace {

// `reused`: the worker's plant mjData; null: a fresh one for this run.
AnalyzedRun Analyze(PreparedRun& run, const std::vector<PostRunHook>& hooks, size_t index,
                    const std::string& label, bool keeps_files, bool write_series,
                    ReusableData* reused) {
  ExecuteOptions eo;
  eo.keep_record = write_series;
  MetricsAccumulator metrics(run);
  eo.accumulators.push_back(&metrics);
  std::vector<std::unique_ptr<RowAccumulator>> streams;
  for (const PostRunHook& h : hooks) {
    eo.keep_record |= h.needs_record;
    streams.push_back(h.stream ? h.stream(run) : nullptr);
    if (streams.back()) eo.accumulators.push_back(streams.back().get());
  }
  RunOutput o = reused ? ExecuteRun(run, eo, *reused) : ExecuteRun(run, eo);
  AnalyzedRun a;
  a.metrics = metrics.Finish();
  RunPostRunHooks(hooks, MakeRunView(run, index, label, keeps_files, o.record, a.metrics),
                  a.metrics, a.study, a.files, streams);
  if (write_series) a.record = std::make_shared<const Record>(std::move(o.record));
  return a;
}

}  // namespace

AnalyzedRun ExecuteAndAnalyze(PreparedRun& run, const std::vector<PostRunHook>& hooks, size_t index,
                              const std::string& label, bool keeps_files, bool write_series) {
  return Analyze(run, hooks, index, label, keeps_files, write_series, nullptr);
}

AnalyzedRun ExecuteAndAnalyze(PreparedRun& run, const std::vector<PostRunHook>& hooks, size_t index,
                              const std::string& label, bool keeps_files, bool write_series,
                              ReusableData& data) {
  return Analyze(run, hooks, index, label, keeps_files, write_series, &data);
}

json BatchScenarioJson(const Scenario& s, const std::vector<Scenario>& children) {
  json resolved = ResolvedScenarioJson(s);
  if (!s.variants.is_null()) {
    // Each variant's set as recorded: the patch from the resolved base to the resolved run
    // (null removes a field the other controller kind does not have), so rerunning this
    // scenario.json repeats every run exactly.
    auto strip = [](json j) {
      for (const char* k : {"name", "report", "provenance", "variants", "sweep"}) j.erase(k);
      return j;
    };
    const json base = strip(resolved);
    for (size_t i = 0; i < children.size(); ++i)
      resolved["variants"][i]["set"] = MergePatch(base, strip(ResolvedScenarioJson(children[i])));
  }
  return resolved;
}

void AddChildFiles(const ChildResult& r, ResultTree& out) {
  const std::string prefix = r.spec.label.empty() ? "" : r.spec.label + "/";
  json resolved = ResolvedScenarioJson(r.scenario);
  resolved.erase("variants");
  resolved.erase("sweep");
  out.Add(prefix + "scenario.json", resolved.dump(2) + "\n");
  // A labelled child's files are complete here; a single run's metrics.json is written by the
  // caller, after the study report has been added to it.
  if (!prefix.empty()) {
    if (!r.failure.empty())
      out.Add(prefix + "FAILED.txt", r.failure + "\n");
    else
      out.Add(prefix + "metrics.json", r.metrics.dump(2) + "\n");
  }
}

namespace {

void RunChild(const Scenario& parent, const BatchOptions& opt, ResultTree& out, size_t index,
              ChildResult& r, Progress& progress) {
  r.scenario = ChildScenario(parent, r.spec);
  const Scenario& s = r.scenario;
  PreparedRun run = PrepareRun(s);
  r.layout = run.layout;
  const std::string prefix = r.spec.label.empty() ? "" : r.spec.label + "/";
  const bool sweep_child = !parent.sweep.is_null();
  try {
    const bool series = sweep_child ? opt.sweep_series : opt.series;
    AnalyzedRun a = ExecuteAndAnalyze(run, opt.post_run, index, r.spec.label, !sweep_child, series);
    r.metrics = std::move(a.metrics);
    r.study = std::move(a.study);
    if (!sweep_child)
      for (auto& [name, content] : a.files) out.Add(prefix + name, std::move(content));
    if (series) out.AddTimeseries(prefix + "timeseries.csv", std::move(a.record), s.log_every);
  } catch (const RunFailed& e) {
    r.failure = e.what();
    r.metrics = nullptr;
  }
  AddChildFiles(r, out);
  if (opt.member_done) opt.member_done({index, r.spec, -1, s, r.metrics, r.study, r.failure});
  if (!r.failure.empty()) progress.Note("armbench: " + s.name + " FAILED");
  progress.Done();
}

}  // namespace

BatchResult RunBatch(const Scenario& s, const BatchOptions& opt, ResultTree& out) {
  ARMBENCH_DEMAND(!s.ensemble);  // replicates: RunEnsembleBatch (runner/ensemble.h)
  BatchResult result;
  std::vector<ChildSpec> specs = ExpandChildren(s);
  result.children.resize(specs.size());
  for (size_t i = 0; i < specs.size(); ++i) result.children[i].spec = specs[i];

  // A single run reports at the end; a batch shows its progress.
  Progress progress(s.name, CountMembers(specs.size(), opt), !opt.quiet && !specs[0].label.empty());
  // Dynamic work split (parallel_for.h); a child's failure to load is rethrown by index.
  ParallelFor(specs.size(), opt.jobs, [&](size_t i) {
    if (opt.run_member && !opt.run_member(i)) return;
    RunChild(s, opt, out, i, result.children[i], progress);
  });
  progress.Finish();
  if (opt.run_member) return result;  // a shard: the merge collects the batch
  return CollectBatch(s, std::move(result.children), out);
}

BatchResult CollectBatch(const Scenario& s, std::vector<ChildResult> children, ResultTree& out) {
  BatchResult result;
  result.children = std::move(children);
  for (const auto& c : result.children) result.any_failed |= !c.failure.empty();
  if (result.children.size() == 1 && result.children[0].spec.label.empty()) {
    result.metrics = result.children[0].metrics;
    if (result.metrics.is_null()) result.metrics = json{{"failed", result.children[0].failure}};
    return result;
  }
  json runs = json::object();
  for (const auto& c : result.children)
    runs[c.spec.label] = c.failure.empty() ? c.metrics : json{{"failed", c.failure}};
  result.metrics["name"] = s.name;
  result.metrics["runs"] = runs;
  std::vector<Scenario> child_scenarios;
  for (const auto& c : result.children) child_scenarios.push_back(c.scenario);
  const json resolved = BatchScenarioJson(s, child_scenarios);
  out.Add("scenario.json", resolved.dump(2) + "\n");
  return result;
}

}  // namespace armbench
