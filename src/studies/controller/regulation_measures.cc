// SPDX-License-Identifier: MIT
#include "studies/controller/regulation_measures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "math/synchronization.h"

namespace armbench {
using nlohmann::json;

json VectorJson(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

namespace {

// The settling rule of the header, for one joint's last row outside and time of the row after.
json Settled(long last_out, double t_in, long rows) {
  return last_out == rows - 1 ? json(nullptr) : json(t_in);
}

// max over joints of per-joint times (null when any joint never settles) and max - min.
void AllAndSpread(const json& times, json& all, json& spread) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& t : times) {
    if (t.is_null()) {
      all = spread = nullptr;
      return;
    }
    lo = std::min(lo, t.get<double>());
    hi = std::max(hi, t.get<double>());
  }
  all = hi;
  spread = hi - lo;
}

}  // namespace

std::vector<SettleBand> SettleBands(double study_tolerance) {
  char label[32];
  std::snprintf(label, sizeof(label), "%g%%", 100 * study_tolerance);
  std::vector<SettleBand> bands{{label, study_tolerance, 0.0}};
  for (double f : {0.01, 0.02, 0.05})
    if (std::fabs(f - study_tolerance) > 1e-12) {
      std::snprintf(label, sizeof(label), "%g%%", 100 * f);
      bands.push_back({label, f, 0.0});
    }
  bands.push_back({"1e-2 rad", 0.0, 1e-2});
  bands.push_back({"1e-3 rad", 0.0, 1e-3});
  return bands;
}

SettleBand PaperMatchedBand() { return {"1e-2 rad", 0.0, 1e-2}; }

RegulationMeasures::RegulationMeasures(const RecordLayout& layout, double timestep,
                                       std::vector<SettleBand> bands, double lambda)
    : col_(layout.e),
      t_col_(layout.t),
      n_(layout.n),
      h_(timestep),
      lambda_(lambda),
      bands_(std::move(bands)),
      T_(SynchronizationMatrix(layout.n)),
      e_(n_),
      E_(n_),
      E_max_(Eigen::VectorXd::Zero(n_)),
      E_iae_(Eigen::VectorXd::Zero(n_)),
      eps_max_(Eigen::VectorXd::Zero(n_)),
      eps_iae_(Eigen::VectorXd::Zero(n_)),
      band_(bands_.size() * n_, 0.0),
      t_in_e_(bands_.size() * n_, 0.0),
      t_in_E_(bands_.size() * n_, 0.0),
      out_e_(bands_.size() * n_, -1),
      out_E_(bands_.size() * n_, -1) {}

void RegulationMeasures::Add(long k, const double* row) {
  rows_ = k + 1;
  for (int j = 0; j < n_; ++j) e_[j] = row[col_ + j];
  E_.noalias() = T_ * e_;  // eq. (11)
  for (int j = 0; j < n_; ++j) {
    E_max_[j] = std::max(E_max_[j], std::fabs(E_[j]));
    E_iae_[j] += std::fabs(E_[j]) * h_;
    // eq. (12): eps = e + lambda E
    const double eps = e_[j] + lambda_ * E_[j];
    eps_max_[j] = std::max(eps_max_[j], std::fabs(eps));
    eps_iae_[j] += std::fabs(eps) * h_;
  }
  const double t = row[t_col_];
  for (size_t b = 0; b < bands_.size(); ++b) {
    for (int j = 0; j < n_; ++j) {
      const size_t i = b * n_ + j;
      if (k == 0)
        band_[i] =
            bands_[b].fraction > 0 ? bands_[b].fraction * std::fabs(e_[j]) : bands_[b].absolute;
      if (std::fabs(e_[j]) > band_[i])
        out_e_[i] = k;
      else if (out_e_[i] == k - 1)
        t_in_e_[i] = t;
      if (std::fabs(E_[j]) > band_[i])
        out_E_[i] = k;
      else if (out_E_[i] == k - 1)
        t_in_E_[i] = t;
    }
  }
}

json RegulationMeasures::Finish() const {
  json bands = json::array();
  for (size_t b = 0; b < bands_.size(); ++b) {
    json ts = json::array(), tE = json::array();
    for (int j = 0; j < n_; ++j) {
      ts.push_back(Settled(out_e_[b * n_ + j], t_in_e_[b * n_ + j], rows_));
      tE.push_back(Settled(out_E_[b * n_ + j], t_in_E_[b * n_ + j], rows_));
    }
    json all, spread, E_all, E_spread;
    AllAndSpread(ts, all, spread);
    AllAndSpread(tE, E_all, E_spread);
    bands.push_back({{"label", bands_[b].label},
                     {"settling_time", ts},
                     {"settling_time_all", all},
                     {"settling_spread", spread},
                     {"sync_error_settle", tE},
                     {"sync_error_settle_all", E_all}});
  }
  return {{"bands", bands},
          {"sync_error_max", VectorJson(E_max_)},
          {"sync_error_iae", VectorJson(E_iae_)},
          {"coupled_error_max", VectorJson(eps_max_)},
          {"coupled_error_iae", VectorJson(eps_iae_)},
          {"lambda", lambda_}};
}

json RegulationMeasures::Of(const Record& record, double timestep, std::vector<SettleBand> bands,
                            double lambda) {
  RegulationMeasures m(record.layout, timestep, std::move(bands), lambda);
  for (long k = 0; k < record.rows; ++k) m.Add(k, record.Row(k));
  return m.Finish();
}

}  // namespace armbench
