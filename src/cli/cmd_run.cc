// SPDX-License-Identifier: MIT
// `armbench run` and `armbench compare` (`armbench validate`: cmd_validate.cc).
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include "cli/commands.h"
#include "cli/invocation.h"
#include "cli/option_checks.h"
#include "cli/plugin_options.h"
#include "cli/result_files.h"
#include "cli/video_plan.h"
#include "core/error.h"
#include "core/temp_registry.h"
#include "model/arm_model.h"
#include "runner/batch.h"
#include "runner/output_dir.h"
#include "runner/result_tree.h"
#include "studies/plot_result.h"
#include "studies/run_study.h"
#include "studies/study.h"
#include "video/clip.h"
#include "video/run_track.h"

namespace armbench {
namespace fs = std::filesystem;

void AddRunOptions(CLI::App* app, RunArgs& a, bool compare) {
  if (compare)
    app->add_option("scenarios", a.scenarios,
                    "scenario JSON files; every run of each becomes a viewport")
        ->required();
  else
    app->add_option("scenario", a.scenarios, "scenario JSON file")->required()->expected(1);
  app->add_option("--out", a.out,
                  compare ? "results directory, one subdirectory per scenario (default "
                            "results/compare/<name>+<name>...)"
                          : "results directory (default results/runs/<scenario name>)");
  app->add_flag("--force", a.force,
                "replace an existing --out that is not an armbench result (never /, $HOME, the "
                "current directory or its ancestors)");
  app->add_option("--set", a.sets,
                  "override a field: PATH=JSON, e.g. controller.kp=[10,6,6] (repeatable)");
  AddPluginOption(app, a.plugins);
  app->add_flag("--quiet", a.quiet, "no progress messages");
  app->add_option("--jobs", a.jobs,
                  "runs of a sweep/variants in parallel threads (results do not depend on it)")
      ->check(WholeNumberIn(1, 64));
  if (!compare)
    app->add_option("--seeds", a.seeds,
                    "run N paired replicates (seeds first_seed..first_seed+N-1): an ensemble with "
                    "intervals (= --set ensemble.seeds=N)")
        ->check(WholeNumberIn(1, 100000));
  if (!compare) {
    app->add_option("--shard", a.shard,
                    "run shard K of N of a sweep, variants or ensemble into --out (member i is in "
                    "shard (i mod N)+1); combine the shards with armbench merge")
        ->type_name("K/N")
        ->check([](const std::string& v) {  // the form is checked at run (ParseShardSpec)
          return v.empty() ? std::string("expected K/N, e.g. 2/8") : std::string();
        });
    app->add_flag("--resume", a.resume,
                  "with --shard: keep the members --out already holds, run only the rest");
  }
  app->add_flag("--sweep-series", a.sweep_series,
                "also write timeseries.csv for every sweep combination");
  app->add_flag("--no-series", a.no_series,
                "metrics only: no timeseries.csv (nor Fig. 3/4 data); memory does not grow with "
                "the duration");
  app->add_option("--video", a.video, "write an H.264 clip of the run(s): .mp4, .mkv or .mov");
  app->add_option("--fps", a.fps,
                  "video frames per simulated second (default: video.fps of the scenario, 30)");
  app->add_option("--size", a.size, "video size WIDTHxHEIGHT, both even (default 640x480)");
  app->add_option("--camera", a.camera,
                  "MJCF camera name, or 'shared': one free camera framing every run, the "
                  "same in every tile (default: each tile's camera follows its own arm)");
  app->add_option("--frame", a.frame,
                  "write one frame at simulated time T as PNG: --frame T out.png")
      ->expected(2);
  app->add_option("--strip", a.strip,
                  "clip: plot strip under each tile, error or torque over time with a cursor")
      ->type_name("error|torque");
  app->add_flag("--plots", a.plots,
                "after the run, draw the figures and report.html (as armbench plot DIR)");
  AddFigureOptions(app, a.figures);
  app->add_option("--from", a.from, "clip starts at simulated time T [s]");
  app->add_option("--to", a.to, "clip ends at simulated time T [s]");
  if (compare)
    app->callback([&a] {
      if (a.video.empty() && a.frame.empty())
        throw CLI::ValidationError("compare", "needs --video FILE and/or --frame T out.png");
    });
}

namespace {

void Render(const VideoPlan& plan, const std::vector<video::Track>& tracks, const RunArgs& a,
            bool quiet) {
  if (!a.video.empty()) {
    video::WriteClip(tracks, plan.options, a.video);
    if (!quiet) std::fprintf(stderr, "armbench: wrote %s\n", a.video.c_str());
  }
  if (!plan.still_path.empty()) {
    video::WriteStill(tracks, plan.options, plan.still_t, plan.still_path);
    if (!quiet) std::fprintf(stderr, "armbench: wrote %s\n", plan.still_path.c_str());
  }
}

struct ScenarioRun {
  Scenario scenario;
  StudyResult result;
  std::vector<video::Track> tracks;  // the runs that finished, in batch order (when wanted)
};

// A post-run hook collecting each finished run's clip track (video/run_track.h), by index so
// the order does not depend on --jobs.
class TrackCollector {
 public:
  TrackCollector(std::string scenario_name, double fps)
      : scenario_name_(std::move(scenario_name)), fps_(fps) {}
  PostRunHook Hook() {
    return [this](const RunView& run, RunAnalysis&) {
      video::Track t = video::TrackOfRun(run, scenario_name_, fps_);
      MarkStudyEvents(run.metrics, t);  // e.g. a detector's first alarm
      std::lock_guard<std::mutex> lock(mutex_);
      tracks_.emplace(run.index, std::move(t));
    };
  }
  std::vector<video::Track> Take() {
    std::vector<video::Track> v;
    for (auto& [index, t] : tracks_) v.push_back(std::move(t));
    return v;
  }

 private:
  std::string scenario_name_;
  double fps_;
  std::mutex mutex_;
  std::map<size_t, video::Track> tracks_;
};

// The files a run reads: the results must never be written over them.
void AddInputs(const Scenario& s, OutputPolicy& policy) {
  policy.inputs.push_back(s.file);
  policy.inputs.push_back(s.model);
  for (const PluginConfig* p : {&s.controller})
    if (!p->nominal.model.empty()) policy.inputs.push_back(p->nominal.model);
  for (const PluginConfig& o : s.observers)
    if (!o.nominal.model.empty()) policy.inputs.push_back(o.nominal.model);
}

ScenarioRun RunOne(Scenario scenario, const RunArgs& a, const VideoPlan& plan, OutputDir& out) {
  ScenarioRun sr;
  sr.scenario = std::move(scenario);
  const Scenario& s = sr.scenario;
  BatchOptions opt;
  opt.jobs = a.jobs;
  opt.quiet = a.quiet;
  opt.sweep_series = a.sweep_series;
  opt.series = !a.no_series;
  if (plan.wanted && s.ensemble)
    throw InputError(
        "--video/--frame: an ensemble is not rendered; rerun one replicate alone with --set "
        "seed=K (and --seeds 1)");
  TrackCollector tracks(s.name, plan.options.fps);
  if (plan.wanted) opt.post_run.push_back(tracks.Hook());
  ResultTree files;  // the whole result directory, written at once below
  sr.result = RunStudy(s, opt, files);
  const bool single = sr.result.children.size() == 1 && sr.result.children[0].spec.label.empty();
  if (single && sr.result.any_failed)
    throw RunFailed(out.NameOutputs(sr.result.children[0].failure) + "; no results written");
  AddResultFiles(sr.result, InvocationJson(a), InvocationHeader(a), files);
  try {
    WriteResultTree(files, out);
  } catch (const WriteFailed& e) {
    throw RunFailed(out.NameOutputs(e.what()));  // the file as the user will look for it
  }
  sr.tracks = tracks.Take();
  return sr;
}

// Video options need the models for the camera: checked before anything runs.
void CheckCamera(const VideoPlan& plan, const std::vector<Scenario>& all) {
  if (!plan.wanted) return;
  for (const Scenario& s : all) {
    video::ValidateClipOptions(plan.options, {s.models->Get(s.model, s.file + ": model").get()},
                               plan.origins);
  }
}

void PrintReport(const ScenarioRun& sr) {
  if (!sr.result.report.empty()) std::fputs(sr.result.report.c_str(), stdout);
  std::fflush(stdout);
}

// Every scenario's tracks, in order (run: one scenario; compare: several).
std::vector<video::Track> TracksOf(std::vector<ScenarioRun>& runs) {
  std::vector<video::Track> tracks;
  for (auto& sr : runs)
    for (auto& t : sr.tracks) tracks.push_back(std::move(t));
  return tracks;
}

// compare's subdirectory of each scenario: its name, made unique with ".2", ".3", ...
std::vector<std::string> SubdirNames(const std::vector<Scenario>& all) {
  std::set<std::string> taken;
  for (const Scenario& s : all) taken.insert(s.name);
  std::vector<std::string> names;
  std::set<std::string> used;
  for (const Scenario& s : all) {
    std::string name = s.name;
    // Skip names in use and other scenarios' own names.
    for (int k = 2; used.count(name) || (name != s.name && taken.count(name)); ++k)
      name = s.name + "." + std::to_string(k);
    used.insert(name);
    names.push_back(name);
  }
  return names;
}

std::string DefaultCompareDir(const std::vector<Scenario>& all) {
  std::string joined;
  for (const Scenario& s : all) joined += (joined.empty() ? "" : "+") + s.name;
  if (joined.size() > 200)
    joined = all.front().name + "+" + std::to_string(all.size() - 1) + "-more";
  return "results/compare/" + joined;
}

// Figures and report.html of committed results (--plots), with the clip when one was made.
void PlotRuns(const std::vector<std::string>& dirs, const RunArgs& a) {
  const figures::FigureOptions options = ToFigureOptions(a.figures);
  for (const std::string& dir : dirs)
    figures::PlotResult(
        dir, options, a.video.empty() ? std::vector<std::string>{} : std::vector{a.video}, a.quiet);
}

int RunOrFail(const RunArgs& a) {
  // Validate everything the run will need before running anything (RunBatch validates every
  // child before the first step).
  if (a.plots) ToFigureOptions(a.figures);  // bad figure options fail before the run
  std::vector<std::string> sets = a.sets;
  if (a.seeds > 0) sets.push_back("ensemble.seeds=" + std::to_string(a.seeds));
  Scenario s = LoadScenario(a.scenarios.at(0), sets, a.catalog);
  if (!a.shard.empty() || a.resume) return RunShard(a, std::move(s));
  const VideoPlan plan = PlanVideo(a, {&s});
  CheckCamera(plan, {s});
  std::string dir = a.out;
  if (dir.empty()) {
    CheckPathComponent(s.name, s.file + ": name");  // the default path stays in results/runs/
    dir = "results/runs/" + s.name;
  }
  OutputPolicy policy;
  policy.force = a.force;
  AddInputs(s, policy);
  OutputDir out(dir, policy);
  std::vector<ScenarioRun> runs;
  runs.push_back(RunOne(std::move(s), a, plan, out));
  if (plan.wanted) Render(plan, TracksOf(runs), a, a.quiet);
  out.Commit();
  if (!a.quiet) std::fprintf(stderr, "armbench: results in %s\n", out.final_dir().c_str());
  if (a.report_to_stdout) PrintReport(runs.front());
  if (a.plots) PlotRuns({out.final_dir()}, a);
  return runs.front().result.any_failed ? kExitRunFailed : kExitOk;
}

int CompareOrFail(const RunArgs& a) {
  if (a.plots) ToFigureOptions(a.figures);
  std::vector<Scenario> scenarios;
  for (const auto& f : a.scenarios) scenarios.push_back(LoadScenario(f, a.sets, a.catalog));
  std::vector<const Scenario*> pointers;
  for (const auto& s : scenarios) pointers.push_back(&s);
  const VideoPlan plan = PlanVideo(a, pointers);
  CheckCamera(plan, scenarios);
  for (const auto& s : scenarios) ExpandChildren(s);  // every scenario valid before any runs
  OutputPolicy policy;
  policy.force = a.force;
  for (const auto& s : scenarios) {
    CheckPathComponent(s.name, s.file + ": name");
    AddInputs(s, policy);
  }
  const std::vector<std::string> subdirs = SubdirNames(scenarios);
  OutputDir out(a.out.empty() ? DefaultCompareDir(scenarios) : a.out, policy);
  std::vector<ScenarioRun> runs;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    std::unique_ptr<OutputDir> sub = out.Subdir(subdirs[i]);
    runs.push_back(RunOne(std::move(scenarios[i]), a, plan, *sub));
  }
  bool failed = false;
  for (const auto& sr : runs) failed |= sr.result.any_failed;
  Render(plan, TracksOf(runs), a, a.quiet);
  out.Commit();
  if (!a.quiet) std::fprintf(stderr, "armbench: results in %s\n", out.final_dir().c_str());
  for (const auto& sr : runs) PrintReport(sr);
  if (a.plots) {
    std::vector<std::string> dirs;
    for (const std::string& sub : subdirs)
      dirs.push_back((fs::path(out.final_dir()) / sub).string());
    PlotRuns(dirs, a);
  }
  return failed ? kExitRunFailed : kExitOk;
}

}  // namespace

int CommandRun(const RunArgs& a) {
  InstallSignalCleanup();
  return RunOrFail(a);
}

int CommandCompare(const RunArgs& a) {
  InstallSignalCleanup();
  return CompareOrFail(a);
}

}  // namespace armbench
