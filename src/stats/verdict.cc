// SPDX-License-Identifier: MIT
#include "stats/verdict.h"

#include "core/error.h"

namespace armbench::stats {

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kReproduced:
      return "reproduced";
    case Verdict::kContradicted:
      return "contradicted";
    case Verdict::kPointEstimate:
      return "point estimate (replicates identical)";
    case Verdict::kUndecided:
      break;
  }
  return "undecided";
}

Verdict BelowBoundary(const Interval& i, double boundary) {
  if (i.identical) return Verdict::kPointEstimate;
  if (!i.defined) return Verdict::kUndecided;
  if (i.high < boundary) return Verdict::kReproduced;
  if (i.low > boundary) return Verdict::kContradicted;
  return Verdict::kUndecided;
}

Verdict InsideBand(const Interval& i, double low, double high) {
  if (i.identical) return Verdict::kPointEstimate;
  if (!i.defined) return Verdict::kUndecided;
  if (i.low >= low && i.high <= high) return Verdict::kReproduced;
  if (i.high < low || i.low > high) return Verdict::kContradicted;
  return Verdict::kUndecided;
}

Verdict PointSide(const Interval& i, double boundary) {
  if (i.estimate < boundary) return Verdict::kReproduced;
  if (i.estimate > boundary) return Verdict::kContradicted;
  return Verdict::kUndecided;
}

Verdict PointInsideBand(const Interval& i, double low, double high) {
  return i.estimate >= low && i.estimate <= high ? Verdict::kReproduced : Verdict::kContradicted;
}

void VerdictCounts::AddPoint(Verdict side) {
  Add(side);
  ++point_estimates;
}

void VerdictCounts::Add(Verdict v, Verdict side) {
  if (v == Verdict::kPointEstimate)
    AddPoint(side);
  else
    Add(v);
}

void VerdictCounts::Add(Verdict v) {
  ARMBENCH_DEMAND(v != Verdict::kPointEstimate);  // AddPoint: a point is counted by its side
  if (v == Verdict::kReproduced) ++reproduced;
  if (v == Verdict::kUndecided) ++undecided;
  if (v == Verdict::kContradicted) ++contradicted;
}

Verdict VerdictCounts::Overall() const {
  if (point_estimates > 0) return Verdict::kPointEstimate;
  if (contradicted > 0) return Verdict::kContradicted;
  if (reproduced == Total() && Total() > 0) return Verdict::kReproduced;
  return Verdict::kUndecided;
}

}  // namespace armbench::stats
