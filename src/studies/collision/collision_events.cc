// SPDX-License-Identifier: MIT
#include "studies/collision/collision_events.h"

#include <algorithm>
#include <cmath>

namespace armbench {
namespace {

// A scheduled window's time course, as the disturbance set applies it: a joint_torque's or
// wrench's is its entry's profile ("disturbances[i]"); an impact's ("disturbances[i].k") a
// half-sine of the entry's width from its drawn onset, of unit height (its sign and size were
// drawn and are not needed: only where it is non-zero and which joint it acts on).
TimeProfile ProfileOf(const EventWindow& w, const Scenario& s, bool* exact) {
  const size_t open = w.source.find('['), close = w.source.find(']');
  const size_t i = std::stoul(w.source.substr(open + 1, close - open - 1));
  const DisturbanceConfig& c = s.disturbances.at(i);
  *exact = c.kind != DisturbanceKind::kImpacts;
  if (*exact) return c.profile;
  return TimeProfile{PulseShape::kHalfSine, w.onset, c.profile.duration, 1.0, 1.0};
}

// The rows [first, end) where a profile is non-zero, searched from one row before the window's
// onset to one after its end (the row times are i h exactly as the runner's).
bool ScheduledRows(const EventWindow& w, const TimeProfile& p, double h, long rows, long* first,
                   long* end) {
  const long lo = std::max(0L, static_cast<long>(std::floor(w.onset / h)) - 1);
  const long hi = std::min(rows, static_cast<long>(std::ceil(w.end / h)) + 2);
  *first = -1;
  for (long i = lo; i < hi; ++i)
    if (p.At(static_cast<double>(i) * h) != 0) {
      if (*first < 0) *first = i;
      *end = i + 1;
    }
  return *first >= 0;
}

}  // namespace

std::vector<RowEvent> RowEvents(const RunView& run, const Record& r) {
  const RecordLayout& L = r.layout;
  const int n = L.n;
  const double h = run.scenario.timestep;
  std::vector<RowEvent> ev;
  std::vector<TimeProfile> profile;                      // per scheduled event
  std::vector<std::pair<int, TimeProfile>> exact_joint;  // joint torques of known size
  for (const EventWindow& w : run.disturbances.windows()) {
    RowEvent e;
    e.onset = w.onset, e.joint = w.joint, e.source = w.source;
    bool exact = false;
    const TimeProfile p = ProfileOf(w, run.scenario, &exact);
    if (!ScheduledRows(w, p, h, r.rows, &e.first, &e.end)) continue;  // never acts on the grid
    if (w.joint >= 0 && exact) exact_joint.push_back({w.joint, p});
    profile.push_back(p);
    ev.push_back(std::move(e));
  }
  const long merge = std::lround(0.1 / h);  // rebounds within 100 ms: the same collision
  long start = -1, last = -1;
  int count = 0;
  auto close_contact = [&]() {
    RowEvent e;
    e.onset = static_cast<double>(start) * h, e.first = start, e.end = last + 1;
    e.source = "contact." + std::to_string(++count);
    ev.push_back(std::move(e));
    start = -1;
  };
  for (long k = 0; k < r.rows; ++k) {
    if (!(r.At(k, L.contact) > 0.5)) continue;
    if (start >= 0 && k - last > merge) close_contact();
    if (start < 0) start = k;
    last = k;
  }
  if (start >= 0) close_contact();
  // Each event's own torque over its rows (an impact's of unit height).
  for (size_t k = 0; k < ev.size(); ++k) {
    RowEvent& e = ev[k];
    e.own.assign(static_cast<size_t>((e.end - e.first) * n), 0.0);
    for (long i = e.first; i < e.end; ++i) {
      double* own = e.own.data() + (i - e.first) * n;
      const double t = static_cast<double>(i) * h;
      if (e.joint >= 0) {
        own[e.joint] = profile[k].At(t);
        continue;
      }
      for (int j = 0; j < n; ++j) own[j] = r.At(i, L.tau_ext + j);
      for (const auto& [joint, p] : exact_joint) own[joint] -= p.At(t);
    }
  }
  std::stable_sort(ev.begin(), ev.end(),
                   [](const RowEvent& a, const RowEvent& b) { return a.first < b.first; });
  return ev;
}

}  // namespace armbench
