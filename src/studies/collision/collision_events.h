// SPDX-License-Identifier: MIT
// The events of one run with disturbances on the record's row grid, by integer row indices:
// each scheduled disturbance and each stretch of active contact (gaps under 100 ms merged).
//
// Truth rows: row i of the record carries the external torque that acted over [t_i, t_{i+1})
// (the runner applies a scheduled event's torque At(t_i) with t_i = i h, the very double the
// step loop computes), so an event's rows are [first, end): from the first row whose own torque
// is non-zero to one past the last. A contact's rows are those with the contact flag.
// Estimate rows: an observer's estimate in row k is scored against the truth of row k - lag.
#pragma once

#include <string>
#include <vector>

#include "runner/record.h"
#include "runner/run_view.h"

namespace armbench {

struct RowEvent {
  double onset = 0;    // [s] the scheduled onset (contacts: t of their first row)
  long first = 0;      // first truth row with this event's own torque non-zero
  long end = 0;        // one past its last such row
  int joint = -1;      // the joint a joint torque acts on; -1: from the ground truth
  std::string source;  // "disturbances[i]", "disturbances[i].k", "contact.k"
  // Its own true torque per truth row in [first, end) and joint (row-major, n per row): a joint
  // event's profile on its joint (an impact's of unit height); a contact's or wrench's the
  // ground truth less every joint_torque entry's (not the impacts': their drawn sizes are the
  // disturbance set's), so a scheduled torque inside a contact does not lend it its joint.
  std::vector<double> own;
};

// In order of `first` (ties: scheduled before contact, then as declared).
std::vector<RowEvent> RowEvents(const RunView& run, const Record& r);

}  // namespace armbench
