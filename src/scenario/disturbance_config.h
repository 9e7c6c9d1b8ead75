// SPDX-License-Identifier: MIT
// The scenario's `disturbances` list, parsed and validated at load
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
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenario/field.h"
#include "scenario/schema.h"
#include "scenario/time_profile.h"

struct mjModel_;

namespace armbench {

// In the order of the `kind` choices below (an enum field's name is choices[value]).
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
  std::string joint;                  // joint_torque: MJCF joint name
  std::string body, site;             // wrench: one of them
  std::vector<double> force, torque;  // wrench: 3 numbers each; empty = 0
  // impacts
  int count = 0;
  std::optional<std::uint64_t> seed;  // default: derived from the scenario's seed
  nlohmann::json joint_names;         // as given; null = every joint
  std::vector<int> joints;            // 0-based joint indices (from joint_names)
  double amplitude_min = 0;           // |peak| uniform in [amplitude_min, amplitude], random sign
  double from = 0, to = 0;            // onsets inside [from, to - duration]
  ObstacleConfig obstacle;

  // The fields of one entry, once (scenario/field.h); `For` names the kinds that have a field.
  // Values the parser derives or checks itself (from/to, pos/size ...) are written back as
  // resolved.
  template <class Archive>
  void Serialize(Archive* a) {
    using R = ParamRule;
    const std::vector<std::string> scheduled = {"joint_torque", "wrench"};
    const std::vector<std::string> impacts = {"impacts"};
    const std::vector<std::string> obstacle_kind = {"obstacle"};
    a->Section("disturbances[]",
               "external disturbances acting on the plant (ground truth tau_ext; collision "
               "metrics)");
    a->Visit("kind", &kind, OneOf({"joint_torque", "wrench", "impacts", "obstacle"}).Required(),
             "joint_torque | wrench | impacts | obstacle (required)");
    a->Visit("shape", &profile.shape,
             OneOf({"step", "ramp", "pulse", "half_sine", "sinusoid"}).For(scheduled),
             "time course (joint_torque, wrench): step | ramp | pulse | half_sine | sinusoid");
    a->Visit("joint", &joint, Rule().For({"joint_torque"}), "joint_torque: MJCF joint name");
    a->Visit("body", &body, Rule().For({"wrench"}),
             "wrench: MJCF body name (force at its centre of mass)");
    a->Visit("site", &site, Rule().For({"wrench"}), "wrench: MJCF site name (force at the site)");
    a->Visit("start", &profile.start, Rule(R::kNonNegative).For(scheduled),
             "onset [s], before the end of the run");
    a->Visit("duration", &profile.duration,
             Rule(R::kNonNegative).For({"joint_torque", "wrench", "impacts"}),
             "[s]: ramp rise time, pulse/half_sine width (> 0); step/sinusoid: 0 = until the end; "
             "impacts: width of each half-sine (> 0)");
    a->Visit("amplitude", &profile.amplitude, Rule().For({"joint_torque", "wrench", "impacts"}),
             "joint_torque: peak [N m]; wrench: scale of force/torque; impacts: largest |peak| [N "
             "m]");
    a->Visit("frequency", &profile.frequency, Rule(R::kPositive).For(scheduled),
             "sinusoid frequency [Hz]");
    a->Visit("force", &force, Rule().For({"wrench"}),
             "wrench: [fx, fy, fz] world frame [N]; default 0");
    a->Visit("torque", &torque, Rule().For({"wrench"}),
             "wrench: [tx, ty, tz] world frame [N m]; default 0");
    a->Visit("count", &count, Rule(R::kNonNegativeInt).Max(10000).For(impacts),
             "impacts: number of impacts");
    a->Visit("seed", &seed, Rule(R::kNonNegativeInt).Max(kMaxSeed).Derived().For(impacts),
             "impacts: seed of their own generator; default: derived from the scenario's seed (so "
             "each ensemble replicate draws its own)");
    a->Visit("joints", &joint_names, Rule().For(impacts),
             "impacts: array of MJCF joint names drawn from; default: every joint");
    a->Visit("amplitude_min", &amplitude_min, Rule(R::kNonNegative).For(impacts),
             "impacts: smallest |peak| [N m]; |peak| uniform in [amplitude_min, amplitude], random "
             "sign");
    a->Visit("from", &from, Rule(R::kNonNegative).Derived().For(impacts),
             "impacts: earliest onset [s]; default metrics.from");
    a->Visit("to", &to, Rule(R::kPositive).Derived().For(impacts),
             "impacts: latest end [s]; default the run's end; one onset per equal slot");
    a->Visit("name", &obstacle.name, Rule().For(obstacle_kind), "obstacle: geom name");
    a->Visit("geom", &obstacle.geom,
             OneOf({"box", "sphere", "capsule", "cylinder"}).For(obstacle_kind),
             "obstacle: geom type");
    a->Visit("pos", &obstacle.pos, Rule().For(obstacle_kind),
             "obstacle: [x, y, z] in the world [m]");
    a->Visit("size", &obstacle.size, Rule().For(obstacle_kind),
             "obstacle: MJCF size (box: 3 half-lengths; sphere: radius; capsule/cylinder: radius, "
             "half-length) [m]");
    a->Visit("solref", &obstacle.solref, Rule().For(obstacle_kind),
             "obstacle: MuJoCo solref [timeconst, dampratio]; default MuJoCo's [0.02, 1]");
    a->Visit("solimp", &obstacle.solimp, Rule().For(obstacle_kind),
             "obstacle: MuJoCo solimp (5 numbers); default MuJoCo's [0.9, 0.95, 0.001, 0.5, 2]");
  }
};

// Parses doc["disturbances"] (absent = none) against the plant model `m`; `duration` bounds
// the events. Throws InputError.
std::vector<DisturbanceConfig> ParseDisturbances(const nlohmann::json& doc, const std::string& file,
                                                 const mjModel_* m, double duration,
                                                 double metrics_from);
// The list as scenario.json records it (every default filled in).
nlohmann::json DisturbancesJson(const std::vector<DisturbanceConfig>& list);

}  // namespace armbench
