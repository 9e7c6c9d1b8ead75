// SPDX-License-Identifier: MIT
// Figures computed while a run steps, one completed record row at a time, so that they need no
// full-rate record: a run's memory then does not depend on its duration. The
// generic metrics (runner/metrics.h) and the studies' per-run analyses are such accumulators;
// replaying a kept record row by row through the same accumulator gives the same numbers.
#pragma once

namespace armbench {

class RowAccumulator {
 public:
  virtual ~RowAccumulator() = default;
  // Row k of the run (columns as RecordLayout), complete; called for k = 0, 1, ... in order.
  // Runs on the per-step path: no allocation, no string work.
  virtual void Add(long k, const double* row) = 0;
};

}  // namespace armbench
