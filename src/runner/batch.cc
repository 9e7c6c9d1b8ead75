#include "runner/batch.h"

#include <atomic>
#include <cstdio>
#include <exception>
#include <mutex>
#include <set>
#include <thread>

#include "core/error.h"
#include "studies/reports.h"
#include "runner/csv_writer.h"
#include "runner/ensemble.h"
#include "runner/metrics.h"
#include "scenario/json_path.h"
#include "scenario/names.h"

namespace armbench {
using nlohmann::json;

std::vector<ChildSpec> ExpandChildren(const Scenario& s) {
  std::vector<ChildSpec> children;
  if (!s.variants.is_null()) {
    for (const auto& v : s.variants)
      children.push_back({v["name"].get<std::string>(), v["set"], nullptr});
  } else if (!s.sweep.is_null()) {
    children.push_back({"", json::object(), json::object()});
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
    children.push_back({"", json::object(), nullptr});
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
  for (const auto& c : children) ChildScenario(s, c);  // validate every child before running any
  return children;
}

Scenario ChildScenario(const Scenario& parent, const ChildSpec& child) {
  if (child.label.empty()) return parent;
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
  if (parent.report == "controller_study" || parent.report == "sweep") doc["report"] = "none";
  try {
    if (parent.report == "controller_study" &&
        !(doc.contains("reference") && doc["reference"].is_object() &&
          doc["reference"].value("kind", json("")) == "setpoint"))
      throw InputError(parent.file, "report",
                       "controller_study needs a setpoint reference in every variant");
    Scenario s = ParseScenario(doc, parent.file);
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

namespace {

void RunChild(const Scenario& parent, const BatchOptions& opt, OutputDir& out, ChildResult& r) {
  Scenario s = ChildScenario(parent, r.spec);
  r.run = std::make_unique<PreparedRun>(PrepareRun(s));
  const std::string prefix = r.spec.label.empty() ? "" : r.spec.label + "/";
  const bool sweep_child = !parent.sweep.is_null();
  try {
    RunOutput o = ExecuteRun(*r.run, opt.frames ? &*opt.frames : nullptr);
    r.metrics = ComputeMetrics(*r.run, o.record);
    AnalyzeObserverRun(*r.run, o.record, r.metrics, sweep_child ? nullptr : &out,
                       sweep_child ? nullptr : &prefix);
    if (!sweep_child || opt.sweep_series)
      WriteTimeseriesCsv(o.record, s.log_every, out.Path(prefix + "timeseries.csv"));
    r.track = std::move(o.track);
  } catch (const RunFailed& e) {
    r.failure = e.what();
    r.metrics = nullptr;
  }
  json resolved = ResolvedScenarioJson(s);
  resolved.erase("variants");
  resolved.erase("sweep");
  out.WriteText(prefix + "scenario.json", resolved.dump(2) + "\n");
  // A labelled child's files are complete here; a single run's metrics.json is written by the
  // caller, after the study report has been added to it.
  if (!prefix.empty()) {
    if (!r.failure.empty())
      out.WriteText(prefix + "FAILED.txt", r.failure + "\n");
    else
      out.WriteText(prefix + "metrics.json", r.metrics.dump(2) + "\n");
  }
  if (!opt.quiet && !prefix.empty()) {  // progress of a batch; a single run reports at the end
    static std::mutex print_mutex;
    std::lock_guard<std::mutex> lock(print_mutex);
    std::fprintf(stderr, "armbench: %s %s\n", s.name.c_str(),
                 r.failure.empty() ? "done" : "FAILED");
  }
}

}  // namespace

BatchResult RunBatch(const Scenario& s, const BatchOptions& opt, OutputDir& out) {
  if (s.ensemble) return RunEnsembleBatch(s, opt, out);  // seed/setpoint replicates: ensemble.h
  BatchResult result;
  std::vector<ChildSpec> specs = ExpandChildren(s);
  result.children.resize(specs.size());
  for (size_t i = 0; i < specs.size(); ++i) result.children[i].spec = specs[i];

  std::atomic<size_t> next{0};
  std::vector<std::exception_ptr> errors(specs.size());
  auto worker = [&] {
    for (size_t i; (i = next.fetch_add(1)) < specs.size();) {
      try {
        RunChild(s, opt, out, result.children[i]);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(specs.size())));
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  for (auto& e : errors)
    if (e)
      std::rethrow_exception(e);  // the first failing child, by index: thread-count independent

  for (const auto& c : result.children) result.any_failed |= !c.failure.empty();
  if (specs.size() == 1 && specs[0].label.empty()) {
    result.metrics = result.children[0].metrics;
    if (result.metrics.is_null()) result.metrics = json{{"failed", result.children[0].failure}};
    if (s.report == "observer_table2" && result.metrics.contains("table2"))
      result.report = FormatObserverTable2(result.metrics["table2"]);
    return result;
  }
  json runs = json::object();
  for (const auto& c : result.children)
    runs[c.spec.label] = c.failure.empty() ? c.metrics : json{{"failed", c.failure}};
  result.metrics["name"] = s.name;
  result.metrics["runs"] = runs;
  json report;
  if (s.report == "controller_study") {
    result.report = ControllerStudyReport(s, result.children, report);
  } else if (s.report == "sweep" || !s.sweep.is_null()) {
    result.report = SweepReport(s, result.children, report, out);
  } else if (s.report == "observer_table2") {
    for (const auto& c : result.children)
      if (c.failure.empty() && c.metrics.contains("table2"))
        result.report += "== " + c.spec.label + "\n" + FormatObserverTable2(c.metrics["table2"]);
  }
  if (!report.is_null()) result.metrics["report"] = report;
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
    for (size_t i = 0; i < result.children.size(); ++i)
      resolved["variants"][i]["set"] =
          MergePatch(base, strip(ResolvedScenarioJson(result.children[i].run->scenario)));
  }
  out.WriteText("scenario.json", resolved.dump(2) + "\n");
  return result;
}

}  // namespace armbench
