// Collision-detection and external-torque figures of one run with disturbances
// (metrics.json -> "collision"; docs/outputs.md "Collision metrics").
//
// Alignment: as Table 2's scoring (runner/metrics.h, kObserverTorqueLag), the estimate in row k
// (after the observer consumed q(t_k)) is compared with the ground truth tau_ext of row k - 1,
// the external torque that acted over [t_{k-1}, t_k].
// Events: every scheduled disturbance window (disturbance_set.h) and every stretch of active
// contact (gaps under 100 ms merged). Event-free time: rows from metrics.from on outside every
// [onset, end + detection.guard).
// Thresholds per observer and joint: detection.threshold, or the detection.quantile of
// |estimate_j| over the event-free rows (so observers are compared at an equal per-sample
// false-alarm rate; in-sample, on the same run).
// Alarm in row k: |estimate_j| > threshold_j on some joint j. An event is detected at its first
// alarm row inside [onset, end + guard); delay = t_k - onset (includes the one-step lag).
// False alarm: an alarm rising edge in event-free time, per minute of event-free time.
// ROC: score_k = max_j |estimate_j| / threshold_j; an event's score is its maximum over
// [onset, end + guard); TPR(c) = events scoring > c, FPR(c) = event-free rows scoring > c;
// AUC = P(event score > event-free score) (ties 1/2), exact (Mann-Whitney).
// Isolation: the joint with the largest |estimate| in the event's detection window equals the
// joint with the largest |tau_ext| in its window.
// External-torque error: estimate - tau_ext over the rows inside event windows, per joint.
#pragma once

#include <nlohmann/json.hpp>

#include "runner/record.h"
#include "runner/run_view.h"

namespace armbench {

nlohmann::json CollisionMetrics(const RunView& run, const Record& record);

}  // namespace armbench
