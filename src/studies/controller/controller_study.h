// The controller study (Wang, Ji, Zhai 2023): SOFPD+S against LOPD+S, SOPD+, SOPD+S and SOFPD+
// on the 3-DOF arm, one variant per controller. Per run: the synchronization error of eq. (11)
// and the controller's a-priori torque bound (22); over the variants: the regulation table and
// claims C1-C6 and S; over setpoint draws: each claim as a fraction of draws.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "figures/figures.h"
#include "runner/batch.h"
#include "runner/ensemble.h"
#include "runner/result_tree.h"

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

namespace figures {
// Fig. 1-10 per controller and a comparison of all (studies/controller/figures.cc).
void AddControllerFigures(const std::string& dir, const FigureOptions& options, FigureSet& set);
}  // namespace figures

}  // namespace armbench
