#include "stats/verdict.h"

namespace armbench::stats {

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kReproduced:
      return "reproduced";
    case Verdict::kContradicted:
      return "contradicted";
    case Verdict::kUndecided:
      break;
  }
  return "undecided";
}

Verdict BelowBoundary(const Interval& i, double boundary) {
  if (!i.defined) return Verdict::kUndecided;
  if (i.high < boundary) return Verdict::kReproduced;
  if (i.low > boundary) return Verdict::kContradicted;
  return Verdict::kUndecided;
}

Verdict InsideBand(const Interval& i, double low, double high) {
  if (!i.defined) return Verdict::kUndecided;
  if (i.low >= low && i.high <= high) return Verdict::kReproduced;
  if (i.high < low || i.low > high) return Verdict::kContradicted;
  return Verdict::kUndecided;
}

void VerdictCounts::Add(Verdict v) {
  if (v == Verdict::kReproduced) ++reproduced;
  if (v == Verdict::kUndecided) ++undecided;
  if (v == Verdict::kContradicted) ++contradicted;
}

Verdict VerdictCounts::Overall() const {
  if (contradicted > 0) return Verdict::kContradicted;
  if (reproduced == Total() && Total() > 0) return Verdict::kReproduced;
  return Verdict::kUndecided;
}

}  // namespace armbench::stats
