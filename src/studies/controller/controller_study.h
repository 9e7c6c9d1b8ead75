// SPDX-License-Identifier: MIT
// The controller study (Wang, Ji, Zhai 2023): SOFPD+S against LOPD+S, SOPD+, SOPD+S and SOFPD+
// on the 3-DOF arm, one variant per controller. Per run: the synchronization error of eq. (11)
// and the controller's a-priori torque bound (22); over the variants: the regulation table and
// claims C1-C6 and S; over setpoint draws: each claim as a fraction of draws.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "figures/figures.h"
#include "figures/result_table.h"
#include "runner/batch.h"
#include "runner/ensemble.h"
#include "runner/result_tree.h"
#include "studies/arm_sizing.h"

namespace armbench {

// The variants' table and claims ledger (C1-C6 for the controllers present, S); fills
// `report` (metrics.json -> report) and returns the printed text.
std::string ControllerStudyReport(const Scenario& parent, const std::vector<ChildResult>& runs,
                                  nlohmann::json& report);

// Claims C1-C6 and S on every replicate (draw), each reported as the fraction of draws where it
// holds with a 95 % Wilson interval, and the failing draws named with their q0 / q_d; fills
// metrics["report"].
std::string ControllerDrawsReport(const Scenario& parent, const EnsembleResult& e,
                                  nlohmann::json& metrics, ResultTree& out);

// Adds the units of the study's figures (report.*) to `units`.
void ControllerStudyUnits(const nlohmann::json& metrics, nlohmann::json& units);

// The metrics the paper judges its controllers by (Table 1, Figs. 5-8: settling, synchrony,
// effort, torque), as metrics.json's units key them: the ensemble figure's panels and the
// columns of the table over draws.
inline const std::vector<std::string>& ControllerHeadline() {
  static const std::vector<std::string> m{"setpoint.settling_time", "setpoint.sync_error_max",
                                          "setpoint.iae", "torque.peak_abs_cmd"};
  return m;
}

// Over setpoint draws (studies/controller/tables.cc): each claim's rate with its Wilson
// interval, the first failing and the worst draw; each controller's headline metrics per joint
// with their 95 % intervals.
void ControllerTables(const nlohmann::json& metrics, std::vector<figures::ResultTable>& out);

// `armbench init`'s starting scenario of this study for an arm (StudyInfo::init).
nlohmann::json ControllerInitScenario(const InitArm& arm);

namespace figures {
// Fig. 1-10 per controller and a comparison of all (studies/controller/figures.cc).
void AddControllerFigures(const std::string& dir, const FigureOptions& options, FigureSet& set);
}  // namespace figures

}  // namespace armbench
