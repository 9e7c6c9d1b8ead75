// SPDX-License-Identifier: MIT
#include "studies/observer/mismatch_note.h"

#include <cstdio>
#include <set>
#include <utility>

#include "runner/runner.h"

namespace armbench {

std::string RealisedMismatchNote(const std::vector<EnsembleRun>& runs) {
  if (runs.empty() || runs.front().scenario.observers.empty()) return "";
  // The first observer's nominal stands for the cell (the sweep sets observers.*.nominal).
  std::set<std::pair<double, double>> seen;
  std::string text =
      "Mismatch of the cells: the observers' nominal model has link masses and inertias x "
      "nominal.mass_scale\n and friction x nominal.friction_scale; the joint armature is "
      "scaled by nominal.armature_scale.\n Realised change of each M_ii at q(0) (the whole "
      "M would move by mass_scale - 1 only with armature_scale equal):\n";
  const Scenario& s0 = runs.front().scenario;
  PreparedRun run = PrepareRun(s0);
  Eigen::VectorXd q(s0.n), qd(s0.n), qdd(s0.n);
  run.reference->Evaluate(0.0, q, qd, qdd);
  Eigen::MatrixXd M0(s0.n, s0.n), M(s0.n, s0.n);
  BuildNominal(NominalConfig{}, s0)->MassMatrix(q, M0);
  char buf[96];
  for (const EnsembleRun& r : runs) {
    if (r.scenario.observers.empty()) continue;  // a cell without observers has no nominal
    const NominalConfig& c = r.scenario.observers.front().nominal;
    if (!seen.insert({c.mass_scale, c.armature_scale}).second) continue;
    BuildNominal(c, r.scenario)->MassMatrix(q, M);
    std::snprintf(buf, sizeof(buf), "  mass_scale %g, armature_scale %g:", c.mass_scale,
                  c.armature_scale);
    text += buf;
    for (int i = 0; i < s0.n; ++i) {
      std::snprintf(buf, sizeof(buf), " j%d %+.1f%%", i + 1, 100 * (M(i, i) / M0(i, i) - 1));
      text += buf;
    }
    text += "\n";
  }
  return text;
}

}  // namespace armbench
