// SPDX-License-Identifier: MIT
// Collision-detection and external-torque figures of one run with disturbances
// (metrics.json -> "collision"; docs/outputs.md "Collision metrics"), scored as the field
// scores collision detection (Haddadin, De Luca, Albu-Schaeffer, IEEE T-RO 2017): thresholds
// set on collision-free motion, delay and false alarms over collision-free trials, isolation
// as finding the contact link.
//
// Rows (collision_events.h): an event's truth rows [first, end) are those carrying its own
// torque; the estimate in row k is scored against the truth of row k - lag (runner/metrics.h),
// so its estimate rows are [first + lag, end + lag) and its detection window runs on to
// end + lag + guard, cut at the next event's first estimate row (never before its own end).
// Thresholds thr_j per observer and joint: detection.threshold, or from the collision-free
// calibration runs (collision_free_runs.h), never from the scored run.
// Acting joints of an event: those where its own peak |tau_ext_j| >= act_fraction x its largest
// (a joint torque: its joint). An event whose acting joints all belong to an event still acting
// at its first row is "masked": no alarm could tell it apart; it is listed, not scored.
// Detection at scale c: the first row of the window with |estimate_j| > c thr_j on an acting
// joint; delay = t_k - onset (includes the lag). Detection rate over the scored events.
// False alarms at scale c: the collision-free test runs cut into disjoint blocks of the
// events' median window length; a block whose score max_k max_j |estimate_j| / thr_j exceeds c
// is one false alarm; per minute of test time, with a 95 % Wilson interval on the block rate.
// The operating curve: per scale c of kThresholdScales, detection rate, mean delay, mean delay
// with each miss counted at its window's end (non-decreasing in c), false alarms per minute
// (non-increasing in c).
// ROC/AUC: positives the scored events' window scores, negatives the test blocks' (the same
// length); AUC = P(positive > negative), ties 1/2 (Mann-Whitney), exact.
// Isolation: "largest joint" (the joint of largest |estimate| in the window is the joint of
// largest own |tau_ext|) and "contact link" (J^T of a force on link L reaches joints 1..L of a
// serial chain only: the true link is the last acting joint, the estimated one the last joint
// whose |estimate| exceeds its threshold in the window).
// External-torque error: estimate - tau_ext over the union of the events' estimate rows (a row
// inside two events counts once), per joint.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "runner/record.h"
#include "runner/run_view.h"
#include "studies/collision/collision_free_runs.h"

namespace armbench {

// The threshold scales of the operating curve.
const std::vector<double>& ThresholdScales();

// Runs the collision-free calibration and test runs, then scores the run.
nlohmann::json CollisionMetrics(const RunView& run, const Record& record);
// Scores the run against given collision-free runs (tests pass their own).
nlohmann::json CollisionMetrics(const RunView& run, const Record& record,
                                const CollisionFreeRuns& free);
// The block length of the false-alarm trials: the median detection-window length [rows].
long EventBlockRows(const RunView& run, const Record& record);

}  // namespace armbench
