// SPDX-License-Identifier: MIT
// Regulation measures of one set-point run under the choices the controller paper leaves open:
// the settling criterion (a band relative to the step or absolute) and how synchronization is
// measured (settling spread, the synchronization error E = T e of eq. (11), the coupled error
// eps = (I + lambda T) e of eq. (12)). Accumulated row by row (fixed memory, no allocation per
// row), so the same figures come from a run's stream and from a kept record.
//
// Row convention (as runner/metrics.cc): row k holds the state at t_k = k h before step k.
// A joint's settling time under a band is t of the first row after the last row outside the
// band (0 when no row is outside); null when the last row is outside. The same rule gives the
// time |E_i| enters its band (the joint's band applied to E_i). Integrals are left rectangle
// sums over the rows: sum_k |x_k| h.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/record.h"
#include "runner/row_stream.h"

namespace armbench {

struct SettleBand {
  std::string label;      // "2%", "1e-2 rad", ...
  double fraction = 0.0;  // band = fraction * |e_i(0)| when > 0
  double absolute = 0.0;  // else band = absolute [rad]
};

// The bands the robustness table scores: the study's own first (metrics.settle_tolerance of
// the step, 2 % by default), then those of 1 %, 2 %, 5 % it is not, then 1e-2 rad and 1e-3 rad.
std::vector<SettleBand> SettleBands(double study_tolerance);
// The headline criterion of the report: |e_i| <= 1e-2 rad. The paper reads "reaches q_d"
// off error plots spanning pi rad; 1e-2 rad is where such a curve meets its zero line.
SettleBand PaperMatchedBand();

class RegulationMeasures final : public RowAccumulator {
 public:
  RegulationMeasures(const RecordLayout& layout, double timestep, std::vector<SettleBand> bands,
                     double lambda);
  void Add(long k, const double* row) override;
  // {"bands": [{label, settling_time[], settling_time_all, settling_spread,
  //   sync_error_settle[], sync_error_settle_all}], "sync_error_max"[], "sync_error_iae"[],
  //   "coupled_error_max"[], "coupled_error_iae"[], "lambda"}; null entries never settled.
  nlohmann::json Finish() const;
  // The same over a kept record.
  static nlohmann::json Of(const Record& record, double timestep, std::vector<SettleBand> bands,
                           double lambda);

 private:
  const int col_, t_col_, n_;
  const double h_, lambda_;
  const std::vector<SettleBand> bands_;
  const Eigen::MatrixXd T_;
  Eigen::VectorXd e_, E_, E_max_, E_iae_, eps_max_, eps_iae_;
  // per band b and joint j at [b * n + j]
  std::vector<double> band_, t_in_e_, t_in_E_;
  std::vector<long> out_e_, out_E_;  // last row outside the band (-1: none yet)
  long rows_ = 0;
};

// `v` as a JSON array of numbers, as the study's metrics hold vectors.
nlohmann::json VectorJson(const Eigen::VectorXd& v);

}  // namespace armbench
