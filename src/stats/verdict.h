// The three-valued verdict of a claim judged on replicates: the interval of the paired
// difference lies wholly on the paper's side (reproduced), wholly on the other side
// (contradicted), or straddles the boundary (undecided). No interval (one replicate) is
// always undecided.
#pragma once

#include <string>

#include "stats/summary.h"

namespace armbench::stats {

enum class Verdict { kReproduced, kUndecided, kContradicted };

const char* VerdictName(Verdict v);  // "reproduced" | "undecided" | "contradicted"

// The paper says the quantity is below `boundary` (e.g. sliding - linear < 0).
Verdict BelowBoundary(const Interval& i, double boundary = 0);

// The paper says the quantity lies in [low, high] (e.g. within 10 points of its percentage).
Verdict InsideBand(const Interval& i, double low, double high);

struct VerdictCounts {
  int reproduced = 0, undecided = 0, contradicted = 0;
  void Add(Verdict v);
  int Total() const { return reproduced + undecided + contradicted; }
  // The claim over all its items (joints, draws): reproduced when every item is, contradicted
  // when any item is, undecided otherwise.
  Verdict Overall() const;
};

}  // namespace armbench::stats
