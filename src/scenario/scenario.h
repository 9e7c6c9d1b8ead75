// A scenario, parsed and validated once (Drake-style plain config structs with defaults).
// Every field, its type, default and meaning is declared in schema.cc; docs/scenario.md
// documents the same list (a test checks they agree).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "disturbances/disturbance_config.h"
#include "model/friction.h"

namespace armbench {

// The model an observer or controller believes in (observer paper, Remark 1).
struct NominalConfig {
  std::string model;                       // MJCF path; "" = the plant's model
  double mass_scale = 1.0;                 // link masses and inertias x this
  double armature_scale = 1.0;             // joint armature x this (issue 8: honest mismatch)
  double friction_scale = 1.0;             // friction parameters x this
  std::optional<FrictionParams> friction;  // eq. (2) parameters; unset = the plant's
};

struct PluginConfig {
  std::string kind;       // registry name
  std::string id;         // column prefix / label (observers); defaults to kind
  nlohmann::json params;  // the plugin's own fields, validated against its ParamSpec list
  NominalConfig nominal;
};

struct ReferenceConfig {
  std::string kind;
  nlohmann::json params;
};

struct VideoConfig {
  double fps = 30;
  int width = 640, height = 480;
  std::string camera;  // "" = free camera
};

// ensemble.setpoints: (q0, q_d) drawn uniformly per joint, from its own seeded generator.
struct SetpointDraws {
  int draws = 0;  // 0 = none
  std::uint64_t seed = 1;
  Eigen::VectorXd q0_low, q0_high, qd_low, qd_high;
};

struct Scenario {
  std::string file;          // scenario file as given (for messages)
  nlohmann::json raw;        // the document after --set overrides
  std::string name;          // scenario `name`; a variant/sweep child's is "<parent>.<label>"
  std::string metrics_name;  // the `name` metrics.json records; "" = name (see ChildScenario)
  std::string description;
  std::string model;  // resolved path of the plant MJCF
  double duration = 0;
  long steps = 0;  // lround(duration / timestep), in [2, kMaxSteps]
  std::uint64_t seed = 1;
  double timestep = 1e-3;
  std::string integrator = "euler";
  int control_period_steps = 1;
  Eigen::VectorXd q0, qd0;
  bool start_on_reference = false;
  // plant
  std::string torque_limit = "clamp";  // "clamp" | "ignore"
  FrictionParams friction;
  // sensors
  double noise_std = 0;   // Gaussian angle noise [rad]
  double resolution = 0;  // encoder quantisation step [rad]; 0 = none
  ReferenceConfig reference;
  PluginConfig controller;
  std::vector<PluginConfig> observers;
  int log_every = 1;
  double metrics_from = 0.5;
  double settle_tolerance = 0.02;
  double precision_band = 1e-3;
  int torque_lag = 1;                     // observer scoring lag [steps] (runner/metrics.h)
  double exclude_after_torque_steps = 0;  // [s] after each reference-velocity reversal; 0 = off
  std::string report = "none";
  VideoConfig video;
  // ensemble (runner/ensemble.h): replicate k uses seed first_seed + k - 1
  bool ensemble = false;  // an `ensemble` section (or --seeds) was given
  int seeds = 1;
  std::uint64_t first_seed = 1;
  SetpointDraws setpoint_draws;
  std::string pair_baseline = "linear", pair_proposed = "stsmo";  // observer ids (Table 2)
  // disturbances / detection (disturbances/disturbance_config.h); empty = a contact-free run
  std::vector<DisturbanceConfig> disturbances;
  nlohmann::json disturbances_resolved, detection_resolved;  // as scenario.json records them
  DetectionConfig detection;
  nlohmann::json variants;  // array or null
  nlohmann::json sweep;     // object or null
  int n = 0;                // joints of the plant model (known after loading it)
};

// Reads `file`, applies `overrides` (PATH=JSON strings, as given to --set), validates
// everything (including the model it names and every plugin's parameters) and returns the
// scenario. Throws InputError with one line "<file>: <field path>: <what was expected>".
Scenario LoadScenario(const std::string& file, const std::vector<std::string>& overrides = {});

// Same, from an in-memory document; `file` is used for messages and for resolving relative
// model paths (its directory).
Scenario ParseScenario(const nlohmann::json& doc, const std::string& file);

// The directory label of value k of a sweep axis: its `labels` entry, else the value (a
// string as is, anything else as JSON) mapped into the name alphabet (names.h).
std::string SweepValueLabel(const nlohmann::json& axis, size_t k);

// Columns of the run's record before the controller's signals; and the check that steps x
// columns x 8 bytes stays within kMaxRecordBytes (InputError naming `duration`).
long RecordColumnsWithoutSignals(const Scenario& s);
void CheckRecordFits(const Scenario& s, long columns);

// The fully resolved scenario (every default filled in, model paths absolute): the
// scenario.json a run writes, which `armbench run` accepts as is.
nlohmann::json ResolvedScenarioJson(const Scenario& s);

}  // namespace armbench
