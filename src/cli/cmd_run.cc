// `armbench run`, `armbench compare` and `armbench validate`.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "core/error.h"
#include "figures/plot_result.h"
#include "runner/batch.h"
#include "runner/output_dir.h"
#include "video/clip.h"

namespace armbench {
namespace fs = std::filesystem;

void AddRunOptions(CLI::App* app, RunArgs& a, bool compare) {
  if (compare)
    app->add_option("scenarios", a.scenarios,
                    "scenario JSON files; every run of each becomes a viewport")
        ->required();
  else
    app->add_option("scenario", a.scenarios, "scenario JSON file")->required()->expected(1);
  app->add_option("--out", a.out, "results directory (default results/runs/<scenario name>)");
  app->add_option("--set", a.sets,
                  "override a field: PATH=JSON, e.g. controller.kp=[10,6,6] (repeatable)");
  app->add_flag("--quiet", a.quiet, "no progress messages");
  app->add_option("--jobs", a.jobs,
                  "runs of a sweep/variants in parallel threads (results do not depend on it)")
      ->check(CLI::Range(1, 64));
  app->add_flag("--sweep-series", a.sweep_series,
                "also write timeseries.csv for every sweep combination");
  app->add_option("--video", a.video, "write an H.264 MP4 of the run(s)");
  app->add_option("--fps", a.fps,
                  "video frames per simulated second (default: video.fps of the scenario, 30)");
  app->add_option("--size", a.size, "video size WIDTHxHEIGHT, both even (default 640x480)");
  app->add_option("--camera", a.camera,
                  "MJCF camera name (default: a free camera framing the arm)");
  app->add_option("--frame", a.frame,
                  "write one frame at simulated time T as PNG: --frame T out.png")
      ->expected(2);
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

struct VideoPlan {
  bool wanted = false;
  video::ClipOptions options;
  double still_t = 0;
  std::string still_path;
};

void CheckWritable(const std::string& path, const std::string& flag) {
  fs::path p = fs::absolute(path);
  std::error_code ec;
  if (!fs::is_directory(p.parent_path(), ec) || access(p.parent_path().c_str(), W_OK) != 0)
    throw InputError(flag + " " + path + ": cannot write: directory '" + p.parent_path().string() +
                     "' does not exist or is not writable");
  if (fs::is_directory(p, ec))
    throw InputError(flag + " " + path + ": cannot write: is a directory");
}

VideoPlan PlanVideo(const RunArgs& a, const Scenario& s) {
  VideoPlan plan;
  plan.wanted = !a.video.empty() || !a.frame.empty();
  if (!plan.wanted) return plan;
  video::ClipOptions& o = plan.options;
  o.fps = std::isnan(a.fps) ? s.video.fps : a.fps;
  o.width = s.video.width;
  o.height = s.video.height;
  o.camera = a.camera.empty() ? s.video.camera : a.camera;
  if (!a.size.empty()) {
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(a.size.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w <= 0 || h <= 0)
      throw InputError("--size " + a.size + ": expected WIDTHxHEIGHT like 640x480");
    o.width = w;
    o.height = h;
  }
  if (!(o.fps > 0)) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%g", o.fps);
    throw InputError(std::string("--fps ") + buf + ": expected a number > 0");
  }
  o.progress = !a.quiet && isatty(STDERR_FILENO);
  if (!std::isnan(a.from)) o.t_from = a.from;
  if (!std::isnan(a.to)) o.t_to = a.to;
  if (!(o.t_from >= 0) || !(o.t_to > o.t_from))
    throw InputError("--from/--to: expected 0 <= from < to in seconds of simulated time");
  if (!a.video.empty()) CheckWritable(a.video, "--video");
  if (!a.frame.empty()) {
    char* end = nullptr;
    plan.still_t = std::strtod(a.frame[0].c_str(), &end);
    if (end == a.frame[0].c_str() || *end != '\0' || plan.still_t < 0)
      throw InputError("--frame " + a.frame[0] + ": expected a time T >= 0 in seconds");
    plan.still_path = a.frame[1];
    CheckWritable(plan.still_path, "--frame");
  }
  return plan;
}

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

// Tile label "<scenario> / <variant>" (the runner's "<scenario>/<variant>" name spaced), subtitle
// the controller or observers; the torque column turns red beyond the joint's tau_max.
void LabelTrack(video::Track& t, const ChildResult& c) {
  const size_t slash = t.label.find('/');
  if (slash != std::string::npos) t.label.replace(slash, 1, " / ");
  if (!c.run) return;
  for (size_t k = 0; k < t.columns.size(); ++k)
    if (t.columns[k].rfind("tau", 0) == 0) {
      t.limit_column = static_cast<int>(k);
      const auto& m = c.run->layout.tau_max;
      t.limits.assign(m.data(), m.data() + m.size());
      break;
    }
}

struct ScenarioRun {
  Scenario scenario;
  BatchResult result;
  std::unique_ptr<OutputDir> out;
};

ScenarioRun RunOne(Scenario scenario, const RunArgs& a, const VideoPlan& plan) {
  ScenarioRun sr;
  sr.scenario = std::move(scenario);
  const Scenario& s = sr.scenario;
  if (plan.wanted) {
    MjModelPtr m = LoadMjcf(s.model, s.file + ": model");
    video::ValidateClipOptions(plan.options, {m.get()}, a.video.empty() ? "--frame" : "--video");
  }
  std::string dir = a.out;
  if (dir.empty())
    dir = "results/runs/" + s.name;
  else if (a.scenarios.size() > 1)
    dir = (fs::path(a.out) / s.name).string();
  sr.out = std::make_unique<OutputDir>(dir);
  BatchOptions opt;
  opt.jobs = a.jobs;
  opt.quiet = a.quiet;
  opt.sweep_series = a.sweep_series;
  if (plan.wanted) opt.frames = FrameRequest{plan.options.fps};
  sr.result = RunBatch(s, opt, *sr.out);
  const bool single = sr.result.children.size() == 1 && sr.result.children[0].spec.label.empty();
  if (single && sr.result.any_failed)
    throw RunFailed(sr.result.children[0].failure + "; no results written");
  sr.out->WriteText("metrics.json", sr.result.metrics.dump(2) + "\n");
  if (!sr.result.report.empty()) sr.out->WriteText("report.txt", sr.result.report);
  return sr;
}

void Finish(ScenarioRun& sr, bool quiet) {
  sr.out->Commit();
  if (!quiet) std::fprintf(stderr, "armbench: results in %s\n", sr.out->final_dir().c_str());
  if (!sr.result.report.empty()) std::fputs(sr.result.report.c_str(), stdout);
  std::fflush(stdout);
}

}  // namespace

int CommandRun(const RunArgs& a) {
  // Validate everything the run will need before running anything (RunBatch validates every
  // child before the first step).
  if (a.plots) ToFigureOptions(a.figures);  // bad figure options fail before the run
  Scenario s = LoadScenario(a.scenarios.at(0), a.sets);
  const VideoPlan plan = PlanVideo(a, s);
  ScenarioRun sr = RunOne(std::move(s), a, plan);
  if (plan.wanted) {
    std::vector<video::Track> tracks;
    for (auto& c : sr.result.children)
      if (c.track) tracks.push_back(*c.track);
    for (size_t i = 0; i < tracks.size(); ++i) LabelTrack(tracks[i], sr.result.children[i]);
    Render(plan, tracks, a, a.quiet);
  }
  Finish(sr, a.quiet);
  if (a.plots)
    figures::PlotResult(sr.out->final_dir(), ToFigureOptions(a.figures),
                        a.video.empty() ? std::vector<std::string>{} : std::vector{a.video},
                        a.quiet);
  return sr.result.any_failed ? kExitRunFailed : kExitOk;
}

int CommandCompare(const RunArgs& a) {
  if (a.plots) ToFigureOptions(a.figures);
  std::vector<Scenario> scenarios;
  for (const auto& f : a.scenarios) scenarios.push_back(LoadScenario(f, a.sets));
  const VideoPlan plan = PlanVideo(a, scenarios.front());
  for (const auto& s : scenarios) ExpandChildren(s);  // every scenario valid before any runs
  std::vector<ScenarioRun> runs;
  for (auto& s : scenarios) runs.push_back(RunOne(std::move(s), a, plan));
  std::vector<video::Track> tracks;
  bool failed = false;
  for (auto& sr : runs) {
    for (auto& c : sr.result.children) {
      failed |= !c.failure.empty();
      if (!c.track) continue;
      tracks.push_back(*c.track);
      LabelTrack(tracks.back(), c);
    }
  }
  Render(plan, tracks, a, a.quiet);
  for (auto& sr : runs) Finish(sr, a.quiet);
  if (a.plots)
    for (auto& sr : runs)
      figures::PlotResult(sr.out->final_dir(), ToFigureOptions(a.figures),
                          a.video.empty() ? std::vector<std::string>{} : std::vector{a.video},
                          a.quiet);
  return failed ? kExitRunFailed : kExitOk;
}

int CommandValidate(const std::string& file, const std::vector<std::string>& sets) {
  Scenario s = LoadScenario(file, sets);
  std::vector<ChildSpec> children = ExpandChildren(s);
  for (const auto& c : children) PrepareRun(ChildScenario(s, c));  // builds every plugin
  std::printf("%s: ok (%zu run%s, %d joints, model %s)\n", file.c_str(), children.size(),
              children.size() == 1 ? "" : "s", s.n, s.model.c_str());
  return 0;
}

}  // namespace armbench
