// SPDX-License-Identifier: MIT
// Stateless nonlinear functions of both papers, as free functions of one scalar (callers apply
// them joint by joint).
#pragma once

#include <cmath>

namespace armbench {

// sgn with sgn(0) = 0, as in both papers.
inline double Sgn(double x) { return (x > 0.0) - (x < 0.0); }

// Observer paper, Definition 1 / controller paper eq. (13): sig^a(x) = |x|^a sgn(x), a > 0.
// a = 1/2 (the controller paper's default a1) takes sqrt: the same value, correctly rounded, and
// an eighth of pow's cost on the per-tick path.
inline double SigPow(double x, double a) {
  const double m = std::fabs(x);
  return (a == 0.5 ? std::sqrt(m) : std::pow(m, a)) * Sgn(x);
}

// Observer paper, Definition 2: sat_N(x) = N sat(x / N), i.e. x clipped to [-N, N].
inline double SatN(double x, double n) { return x > n ? n : (x < -n ? -n : x); }

// Controller paper eq. (15): sat^a(x) = |x|^a sgn(x) for |x| < 1, sgn(x) for |x| >= 1.
inline double SatPow(double x, double a) { return std::fabs(x) < 1.0 ? SigPow(x, a) : Sgn(x); }

}  // namespace armbench
