// SPDX-License-Identifier: MIT
// Honest model mismatch: nominal.mass_scale scales link masses and inertias
// but not the joint armature, so on the ER3 (armature-dominated distal joints) it moves the
// diagonal of M(q0) by far less than its value; nominal.armature_scale set to the same value
// scales the whole M(q0). Prints the realised change of each M_ii (quoted in
// docs/observer-study.md).
#include <gtest/gtest.h>

#include <cstdio>

#include "build_info.h"

#include "runner/runner.h"
#include "scenario/scenario.h"
#include "studies/study.h"

namespace armbench::test_mismatch {
namespace {

Eigen::MatrixXd MassAtStart(const Scenario& s, const NominalConfig& c) {
  PreparedRun run = PrepareRun(s);
  Eigen::VectorXd q(s.n), qd(s.n), qdd(s.n);
  run.reference->Evaluate(0.0, q, qd, qdd);
  Eigen::MatrixXd M(s.n, s.n);
  BuildNominal(c, s)->MassMatrix(q, M);
  return M;
}

// On the ER3 at q0, mass_scale alone moves some M_ii by less than half its value (the armature
// is not scaled), while mass_scale with armature_scale moves every M_ii by it (to 1e-9).
TEST(Mismatch, MassScaleMissesArmature) {
  const Scenario s = LoadScenario(std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/er3_table2.json",
                                  {}, RegisteredStudyCatalog());
  const NominalConfig plant;  // scales 1
  const Eigen::MatrixXd M0 = MassAtStart(s, plant);
  for (double m : {1.05, 1.2}) {
    NominalConfig links;
    links.mass_scale = m;
    NominalConfig whole = links;
    whole.armature_scale = m;
    const Eigen::MatrixXd Ml = MassAtStart(s, links), Mw = MassAtStart(s, whole);
    std::printf(
        "mismatch %.2f: realised change of M_ii at q0 (%%), mass_scale only / with "
        "armature_scale:",
        m - 1);
    for (int i = 0; i < s.n; ++i) {
      const double dl = Ml(i, i) / M0(i, i) - 1, dw = Mw(i, i) / M0(i, i) - 1;
      std::printf(" j%d %.1f/%.1f", i + 1, 100 * dl, 100 * dw);
      EXPECT_NEAR(dw, m - 1, 1e-9 * m) << "joint " << i + 1;  // the whole inertia scales
      EXPECT_GT(dl, 0) << "joint " << i + 1;
    }
    std::printf("\n");
    // With mass_scale alone at least one joint moves by less than half the nominal mismatch
    // (the armature dominates the distal joints' inertia).
    double smallest = 1;
    for (int i = 0; i < s.n; ++i) smallest = std::min(smallest, Ml(i, i) / M0(i, i) - 1);
    EXPECT_LT(smallest, 0.5 * (m - 1));
  }
}

}  // namespace
}  // namespace armbench::test_mismatch
