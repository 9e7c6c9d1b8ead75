// SPDX-License-Identifier: MIT
// A study: what one paper's reproduction adds on top of the engine. Each study lives in one
// folder (src/studies/<name>/) holding its paper values, per-run analysis, report, claims,
// figures and the list of its scenarios and golden files, and is one line of the study table
// (src/studies/registry.cc), which gives the scenario field `report` its choices and checks at
// load that a scenario has the shape its study reads.
//
// The engine (src/runner/) knows nothing of studies: a study sees each finished run through a
// post-run hook (runner/run_view.h) and the batch's results as values (runner/batch.h).
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "figures/figures.h"
#include "figures/result_table.h"
#include "runner/batch.h"
#include "runner/ensemble.h"
#include "runner/result_tree.h"
#include "scenario/scenario.h"
#include "studies/arm_sizing.h"
#include "studies/study_commands.h"
#include "video/clip.h"

namespace armbench {

// Every member but name and summary may be null: the study does not do that.
struct StudyInfo {
  const char* name;     // the scenario's `report` value
  const char* summary;  // one line for `armbench list --schema` and the docs

  // Load-time check of the scenario's shape; throws InputError (one line, field `report`).
  void (*accepts)(const Scenario& s, const std::string& file);
  // The `report` each variant / sweep child records in its scenario.json.
  const char* child_report;
  // The per-run analysis of one batch (its hook may keep state over the batch's runs, e.g. a
  // plant property computed once). Called once per batch, before the runs.
  PostRunHook (*analysis)(const Scenario& parent);

  // The report over the runs of a batch (single run, variants or sweep): adds to `metrics`
  // (what metrics.json at the top holds), may add files to `out`, returns the printed text.
  std::string (*report)(const Scenario& parent, const std::vector<ChildResult>& runs,
                        nlohmann::json& metrics, ResultTree& out);
  // Over replicates: per run of the ensemble (adds to that run's summary `m`, returns the
  // text printed for it), then over the whole ensemble (adds to `metrics`, returns text).
  std::string (*ensemble_run)(const EnsembleRun& run, nlohmann::json& m);
  std::string (*ensemble_report)(const Scenario& parent, const EnsembleResult& e,
                                 nlohmann::json& metrics, ResultTree& out);

  // Adds the figures of a result directory (its metrics.json given) when it holds this
  // study's results; every study is asked, in table order.
  void (*figures)(const std::string& dir, const nlohmann::json& metrics,
                  const figures::FigureOptions& options, figures::FigureSet& set);
  // Adds the units of this study's figures to metrics.json's "units" map (the engine's own
  // come from runner/metric_units.h); every study is asked, given the result's metrics.
  void (*units)(const nlohmann::json& metrics, nlohmann::json& units);
  // The tables of a result directory as a paper prints them (metrics.json given, every study
  // asked): shown on report.html and written to DIR/tables/ as CSV and LaTeX.
  void (*tables)(const nlohmann::json& metrics, std::vector<figures::ResultTable>& out);

  std::vector<std::string> scenarios;  // committed scenarios/*.json of this study
  std::vector<std::string> golden;     // its golden files in results/golden/

  // The ensemble figure's panels: the metrics the paper judges, keyed as metrics.json's units
  // key them ("observers.*.tau_error_rms", "setpoint.settling_time"); empty: every metric.
  std::vector<std::string> headline;
  // The heading of this study's results on results/report/index.html; null: "Other results".
  const char* index_heading;
  // Marks this study's events on a finished run's clip track (its subtitle, a column's limit
  // marking), given that run's metrics; every study is asked, in table order.
  void (*clip_marks)(const nlohmann::json& run_metrics, video::Track& track) = nullptr;
  // `armbench init --study <choice>`: this study's starting scenario for an arm, sized to it
  // (its name, model and seed are init's); null: no starting scenario.
  struct Init {
    const char* choice;
    nlohmann::json (*scenario)(const InitArm& arm);
  } init = {nullptr, nullptr};
  // The scenario sections this study owns (scenario/study_section.h): validated, documented and
  // written back by the scenario layer from these declarations; read with SectionOf<T>.
  std::vector<StudySection> sections = {};
  // `armbench robustness` / `armbench calibrate` on a scenario of this study (its `report`):
  // checks the scenario and the request (InputError, nothing written yet) and returns the
  // procedure (studies/study_commands.h); null: the study has none.
  StudyProcedure (*robustness)(const Scenario& s, const RobustnessRequest& r) = nullptr;
  StudyProcedure (*calibrate)(const Scenario& s, const CalibrateRequest& r) = nullptr;
};


// In table order (the order of `report` choices and of the figures of a directory).
const std::vector<StudyInfo>& StudyRegistry();
// nullptr when unknown.
const StudyInfo* FindStudy(const std::string& name);

// The procedure of the scenario's study for a study command (&StudyInfo::robustness, ...);
// throws InputError naming `report` and the studies that have one when its study has none.
template <class Request>
StudyProcedure StudyCommand(StudyProcedure (*StudyInfo::*member)(const Scenario&, const Request&),
                            const char* command, const Scenario& s, const Request& r) {
  const StudyInfo* study = FindStudy(s.report);
  if (study && study->*member) return (study->*member)(s, r);
  std::string having;
  for (const StudyInfo& i : StudyRegistry())
    if (i.*member) having += (having.empty() ? "" : " | ") + std::string(i.name);
  throw InputError(s.file, "report",
                   std::string("expected a study with a ") + command + " procedure (" + having +
                       "), got \"" + s.report + "\"");
}
// Every study's clip marks of one finished run (StudyInfo::clip_marks).
void MarkStudyEvents(const nlohmann::json& run_metrics, video::Track& track);
// The "units" map of a result's metrics.json: the engine's units and every study's.
nlohmann::json ResultUnits(const nlohmann::json& metrics);
// What the scenario layer is told of the table (scenario/study_catalog.h): built once, handed
// to LoadScenario / ParseScenario by every caller above the engine.
const std::shared_ptr<const StudyCatalog>& RegisteredStudyCatalog();

}  // namespace armbench
