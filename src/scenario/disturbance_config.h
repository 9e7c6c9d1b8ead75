// The scenario's `disturbances` list and `detection` section, parsed and validated at load
// (names resolved against the plant model). Kinds:
//   joint_torque  a torque on one joint (qfrc_applied), shaped in time (time_profile.h)
//   wrench        a world-frame force/torque on a named body (at its centre of mass) or site
//                 (at the site), through xfrc_applied, shaped in time
//   impacts       `count` random half-sine joint impacts from a seeded generator (one onset per
//                 equal slot of [from, to], joint and amplitude drawn): expanded per run, so
//                 each replicate of an ensemble (its own seed) gets its own events
//   obstacle      a geom added to the plant's worldbody; MuJoCo computes the contact
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/time_profile.h"

struct mjModel_;

namespace armbench {

enum class DisturbanceKind { kJointTorque, kWrench, kImpacts, kObstacle };

struct ObstacleConfig {
  std::string name = "obstacle";
  std::string geom = "box";  // box | sphere | capsule | cylinder (MJCF geom type)
  std::vector<double> pos, size, solref, solimp;
};

struct DisturbanceConfig {
  DisturbanceKind kind = DisturbanceKind::kJointTorque;
  std::string path;  // "disturbances[i]", for messages
  TimeProfile profile;
  std::string joint;       // joint_torque: MJCF joint name
  std::string body, site;  // wrench: one of them
  std::array<double, 3> force{}, torque{};
  // impacts
  int count = 0;
  bool has_seed = false;
  std::uint64_t seed = 0;    // default: derived from the scenario's seed
  std::vector<int> joints;   // 0-based joint indices; default all
  double amplitude_min = 0;  // |peak| uniform in [amplitude_min, amplitude], random sign
  double from = 0, to = 0;   // onsets inside [from, to - duration]
  ObstacleConfig obstacle;
};

// detection: how residuals are turned into alarms (studies/collision/).
struct DetectionConfig {
  Eigen::VectorXd threshold;  // per joint [N m]; size 0 = from `quantile`
  double quantile = 0.9999;   // of |residual| over event-free samples, per joint
  double guard = 0.3;         // [s] after each event window excluded from event-free time
};

// Parses doc["disturbances"] (absent = none) against the plant model `m`; `duration` bounds
// the events. Fills `resolved` with the list as scenario.json records it. Throws InputError.
std::vector<DisturbanceConfig> ParseDisturbances(const nlohmann::json& doc, const std::string& file,
                                                 const mjModel_* m, double duration,
                                                 double metrics_from, nlohmann::json* resolved);
DetectionConfig ParseDetection(const nlohmann::json& doc, const std::string& file, int n,
                               nlohmann::json* resolved);

}  // namespace armbench
