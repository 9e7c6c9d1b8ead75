// SPDX-License-Identifier: MIT
// The three-valued verdict of a claim judged on replicates: the interval of the paired
// difference lies wholly on the paper's side (reproduced), wholly on the other side
// (contradicted), or straddles the boundary (undecided). No interval (one replicate) is
// always undecided. Bit-identical replicates (stats::Interval::identical, e.g. every seed of a
// noise-free cell) are one run repeated: their verdict is kPointEstimate, never a decided one;
// the side of the boundary that one run lies on is still counted (VerdictCounts::point_*),
// labelled as a point estimate.
#pragma once

#include <string>

#include "stats/summary.h"

namespace armbench::stats {

enum class Verdict { kReproduced, kUndecided, kContradicted, kPointEstimate };

// "reproduced" | "undecided" | "contradicted" | "point estimate (replicates identical)"
const char* VerdictName(Verdict v);

// Which side of the boundary a point estimate lies on, as if it were decided (what one seed
// says): kReproduced below, kContradicted above, kUndecided on it.
Verdict PointSide(const Interval& i, double boundary = 0);
Verdict PointInsideBand(const Interval& i, double low, double high);

// The paper says the quantity is below `boundary` (e.g. sliding - linear < 0).
Verdict BelowBoundary(const Interval& i, double boundary = 0);

// The paper says the quantity lies in [low, high] (e.g. within 10 points of its percentage).
Verdict InsideBand(const Interval& i, double low, double high);

struct VerdictCounts {
  int reproduced = 0, undecided = 0, contradicted = 0;
  // Items that are point estimates (identical replicates), counted in the three fields above
  // by the side their one run lies on (`side`), not decided by replicates.
  int point_estimates = 0;
  void Add(Verdict v);
  // A kPointEstimate item: counted by `side` (PointSide / PointInsideBand) and as a point.
  void AddPoint(Verdict side);
  // Add(v), or AddPoint(side) when v is kPointEstimate.
  void Add(Verdict v, Verdict side);
  int Total() const { return reproduced + undecided + contradicted; }
  // The claim over all its items (joints, draws): a point estimate when any item is one (no
  // verdict from replicates), else reproduced when every item is, contradicted when any item
  // is, undecided otherwise.
  Verdict Overall() const;
};

}  // namespace armbench::stats
