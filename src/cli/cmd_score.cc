// SPDX-License-Identifier: MIT
// `armbench score RESULT_DIR --estimates FILE.csv [--name ID] [--out DIR]`: an estimate
// computed outside armbench scored against the run's ground truth by the code that scores a
// built-in observer (offline/score_run.h): the generic metrics, the study's per-run analysis
// (Table 2 with its claims ledger) and, for a --seeds result, the study's summary over
// replicates (intervals, paired differences against the baseline, verdicts). An ensemble
// takes --estimates DIR holding replicate_<k>.csv for every replicate k (as `armbench export`
// writes the inputs). Every estimates file is checked before anything runs; nothing is written
// on bad input.
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "cli/invocation.h"
#include "cli/result_files.h"
#include "cli/run_result.h"
#include "core/error.h"
#include "core/temp_registry.h"
#include "offline/score_run.h"
#include "runner/output_dir.h"
#include "scenario/model_files.h"
#include "scenario/names.h"
#include "studies/run_study.h"
#include "studies/study.h"

namespace armbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void CheckEstimateName(const std::string& name, const Scenario& s) {
  const std::string problem = NameProblem(name);
  if (!problem.empty())
    throw InputError("--name", "",
                     "'" + name + "': " + problem + " (it becomes a CSV column prefix)");
  for (const auto& o : s.observers)
    if (o.id == name)
      throw InputError("--name", "",
                       "'" + name + "' is already an observer of this run; choose another name");
}

// Every member's estimates file: FILE for one run, DIR/replicate_<k>.csv for an ensemble.
std::vector<std::string> EstimateFiles(const RunResult& r, const std::string& estimates) {
  std::error_code ec;
  if (!r.scenario.ensemble) {
    if (fs::is_directory(estimates, ec))
      throw InputError("--estimates " + estimates, "",
                       "is a directory; one run takes one CSV file (a directory of "
                       "replicate_<k>.csv is for a --seeds result)");
    return {estimates};
  }
  if (!fs::is_directory(estimates, ec))
    throw InputError("--estimates " + estimates, "",
                     "expected a directory holding replicate_1.csv .. replicate_" +
                         std::to_string(MemberCount(r)) + ".csv: the result is an ensemble of " +
                         std::to_string(MemberCount(r)) + " replicates");
  std::vector<std::string> files;
  for (size_t k = 0; k < MemberCount(r); ++k) {
    const std::string f = (fs::path(estimates) / ReplicateFileName(k)).string();
    if (!fs::exists(f, ec))
      throw InputError(f, "",
                       "missing: the result has " + std::to_string(MemberCount(r)) +
                           " replicates, one estimates file each");
    files.push_back(f);
  }
  const std::string extra = (fs::path(estimates) / ReplicateFileName(MemberCount(r))).string();
  if (fs::exists(extra, ec))
    throw InputError(extra, "",
                     "unexpected: the result has only " + std::to_string(MemberCount(r)) +
                         " replicates (estimates of another ensemble?)");
  return files;
}

// One run's estimate scored: its analysis files and series in `tree`, the study's report.
StudyResult ScoreOneRun(const RunResult& r, const std::vector<PostRunHook>& hooks,
                        const std::string& name, const ExternalEstimates& estimates,
                        ResultTree& tree) {
  const Scenario& s = r.scenario;
  std::vector<json> rerun;  // the member's metrics, for the reproduction check
  ScoredRun scored = ScoreExternalEstimates(s, hooks, name, estimates, 0, true);
  for (auto& [file, content] : scored.analysis.files) tree.Add(file, std::move(content));
  // The series with the estimate's columns, as the run writes its own (figures read it).
  tree.AddTimeseries("timeseries.csv", scored.analysis.record, s.log_every);
  BatchResult b;
  ChildResult c;
  c.scenario = scored.scenario;
  c.layout = scored.layout;
  c.metrics = scored.analysis.metrics;
  c.study = std::move(scored.analysis.study);
  rerun.push_back(c.metrics);
  b.metrics = c.metrics;
  b.children.push_back(std::move(c));
  CheckRerunReproduces(r, rerun, ObserverIds(s));
  const Scenario scored_scenario = b.children[0].scenario;  // b is moved into the report
  return ReportBatch(scored_scenario, std::move(b), tree);
}

// Every replicate's estimate scored; a replicate that fails is left out of the summary and
// named, as in the run.
StudyResult ScoreEnsemble(const RunResult& r, const std::vector<PostRunHook>& hooks,
                          const ScoreArgs& a, const std::vector<ExternalEstimates>& estimates,
                          ResultTree& tree) {
  const Scenario& s = r.scenario;
  EnsembleRun er;
  const size_t R = MemberCount(r);
  er.metrics.assign(R, nullptr);
  er.study.assign(R, nullptr);
  er.failures.assign(R, "");
  for (size_t k = 0; k < R; ++k) {
    try {
      ScoredRun scored =
          ScoreExternalEstimates(MemberScenario(r, k), hooks, a.name, estimates[k], 0, false);
      if (k == 0) er.layout = scored.layout;
      er.metrics[k] = std::move(scored.analysis.metrics);
      er.study[k] = std::move(scored.analysis.study);
    } catch (const RunFailed& e) {
      er.failures[k] = e.what();  // as in the run: the replicate is left out of the summary
    }
    if (!a.quiet) std::fprintf(stderr, "\rarmbench: score: replicate %zu of %zu", k + 1, R);
  }
  if (!a.quiet) std::fprintf(stderr, "\n");
  CheckRerunReproduces(r, er.metrics, ObserverIds(s));
  er.scenario = WithExternalObserver(s, a.name);
  EnsembleResult e;
  e.replicates = r.replicates;
  ChildResult c;
  c.scenario = er.scenario;
  c.layout = er.layout;
  for (size_t k = 0; k < R && c.failure.empty(); ++k)
    if (!er.failures[k].empty())
      c.failure = "replicate " + std::to_string(k + 1) + ": " + er.failures[k];
  e.any_failed = !c.failure.empty();
  e.children.push_back(std::move(c));
  e.runs.push_back(std::move(er));
  const Scenario scored_scenario = e.runs[0].scenario;
  return ReportEnsemble(scored_scenario, std::move(e), tree);
}

// Where the scored result goes: --out, else results/scored/<scenario>+<name>.
std::string ScoredDir(const ScoreArgs& a, const Scenario& s) {
  if (!a.out.empty()) return a.out;
  CheckPathComponent(s.name, s.file + ": name");
  return "results/scored/" + s.name + "+" + a.name;
}

int ScoreOrFail(const ScoreArgs& a) {
  const RunResult r = LoadRunResult(a.result_dir);
  const Scenario& s = r.scenario;
  CheckEstimateName(a.name, s);
  // Every estimates file is read and checked before anything runs.
  const std::vector<std::string> files = EstimateFiles(r, a.estimates);
  std::vector<ExternalEstimates> estimates;
  json provenance = json::array();
  for (size_t k = 0; k < files.size(); ++k) {
    estimates.push_back(ReadEstimatesCsv(files[k], RunTimeBase(MemberScenario(r, k))));
    provenance.push_back({{"file", fs::absolute(files[k]).lexically_normal().string()},
                          {"sha256", Sha256OfFile(files[k], files[k])}});
  }
  OutputPolicy policy;
  policy.force = a.force;
  policy.inputs = files;
  policy.inputs.push_back(s.file);
  policy.inputs.push_back(s.model);
  OutputDir out(ScoredDir(a, s), policy);

  const StudyInfo* study = FindStudy(s.report);
  ARMBENCH_DEMAND(study);  // the schema checked the choice
  std::vector<PostRunHook> hooks;
  if (study->analysis) hooks.push_back(study->analysis(s));
  ResultTree tree;
  tree.Add("scenario.json", ResolvedScenarioJson(s).dump(2) + "\n");  // reruns the run itself
  StudyResult result = s.ensemble ? ScoreEnsemble(r, hooks, a, estimates, tree)
                                  : ScoreOneRun(r, hooks, a.name, estimates[0], tree);
  result.metrics["offline_score"] = {
      {"result", fs::absolute(r.dir).lexically_normal().string()},
      {"observer", a.name},
      {"estimates", provenance},
      {"note",
       "scored offline: the run was executed again from the result's scenario.json (its "
       "figures reproduced bit for bit) and the estimate scored as observer '" +
           a.name + "' by the code that scores a built-in; no round-off check rerun"}};
  RunArgs how;
  how.argv = a.argv;
  how.cwd = a.cwd;
  std::string header = InvocationHeader(how);
  header.insert(header.size() - 1, "scored:    " + a.estimates + " as observer '" + a.name +
                                       "' against the run " + r.dir + "\n");
  AddResultFiles(result, InvocationJson(how), header, tree);
  try {
    WriteResultTree(tree, out);
  } catch (const WriteFailed& e) {
    throw RunFailed(out.NameOutputs(e.what()));
  }
  out.Commit();
  if (!a.quiet) std::fprintf(stderr, "armbench: results in %s\n", out.final_dir().c_str());
  std::fputs(result.report.c_str(), stdout);
  std::fflush(stdout);
  return result.any_failed ? kExitRunFailed : kExitOk;
}

}  // namespace

void AddScoreOptions(CLI::App* app, ScoreArgs& a) {
  app->add_option("result", a.result_dir, "results directory of one run or of a --seeds ensemble")
      ->required();
  app->add_option("--estimates", a.estimates,
                  "CSV of t, tau_hat1..n [, qd_hat1..n], one row per step (an ensemble: a "
                  "directory of replicate_<k>.csv)")
      ->required();
  app->add_option("--name", a.name, "the estimate's observer id in the tables (default external)");
  app->add_option("--out", a.out, "results directory (default results/scored/<scenario>+<name>)");
  app->add_flag("--force", a.force, "replace an existing --out that is not an armbench result");
  app->add_flag("--quiet", a.quiet, "no progress messages");
}

int CommandScore(const ScoreArgs& a) {
  InstallSignalCleanup();
  try {
    return ScoreOrFail(a);
  } catch (const WriteFailed& e) {
    throw RunFailed(e.what());
  }
}

}  // namespace armbench
