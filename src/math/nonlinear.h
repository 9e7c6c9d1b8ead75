// Stateless nonlinear functions of both papers, as free functions over scalars and Eigen
// vectors. Every function is element-wise; vector overloads check sizes at the boundary.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "core/error.h"

namespace armbench {

// sgn with sgn(0) = 0, as in both papers.
inline double Sgn(double x) { return (x > 0.0) - (x < 0.0); }

// Observer paper, Definition 1 / controller paper eq. (13): sig^a(x) = |x|^a sgn(x), a > 0.
inline double SigPow(double x, double a) { return std::pow(std::fabs(x), a) * Sgn(x); }

// Observer paper, Definition 2: sat_N(x) = N sat(x / N), i.e. x clipped to [-N, N].
inline double SatN(double x, double n) { return x > n ? n : (x < -n ? -n : x); }

// Controller paper eq. (15): sat^a(x) = |x|^a sgn(x) for |x| < 1, sgn(x) for |x| >= 1.
inline double SatPow(double x, double a) { return std::fabs(x) < 1.0 ? SigPow(x, a) : Sgn(x); }

// Vector forms: out_i = f(x_i). Sizes must match (programming error otherwise).
template <class F>
inline void Elementwise(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out,
                        F f) {
  ARMBENCH_DEMAND(x.size() == out.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) out[i] = f(x[i], i);
}

}  // namespace armbench
