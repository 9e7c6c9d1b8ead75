// SPDX-License-Identifier: MIT
// A scenario, parsed and validated once (Drake-style plain config structs with defaults).
// Every field is declared once, in its struct's Serialize(Archive*) (scenario/field.h): name,
// member (whose initialiser is the default), rule and meaning. The validator, the resolved
// scenario.json, `armbench list --schema` and docs/scenario.md (checked by a test) all come
// from these lists.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "model/friction.h"
#include "model/model_cache.h"
#include "scenario/disturbance_config.h"
#include "scenario/field.h"
#include "scenario/schema.h"
#include "scenario/study_catalog.h"

namespace armbench {

// Eq. (2) parameters, in plant.friction and nominal.friction.
template <class Archive>
void SerializeFriction(Archive* a, FrictionParams* f) {
  using R = ParamRule;
  a->Visit("coulomb", &f->coulomb, Rule(R::kNonNegative), "f_c, Coulomb friction [N m]");
  a->Visit("viscous", &f->viscous, Rule(R::kNonNegative), "f_v, viscous friction [N m s/rad]");
  a->Visit("offset", &f->offset, Rule(), "f_b, friction offset [N m]");
}

// The model an observer or controller believes in (observer paper, Remark 1).
struct NominalConfig {
  std::string model;                       // MJCF path (resolved); "" = the plant's model
  double mass_scale = 1.0;                 // link masses and inertias x this
  double armature_scale = 1.0;             // joint armature x this (mismatch of the whole M(q))
  double friction_scale = 1.0;             // friction parameters x this
  std::optional<FrictionParams> friction;  // eq. (2) parameters; unset = the plant's

  template <class Archive>
  void Serialize(Archive* a) {
    using R = ParamRule;
    a->Section("nominal",
               "controller.nominal / observers[].nominal: the plugin's own model of the arm "
               "(Remark 1)",
               {"controller", "observers[]"});
    a->Visit("model", &model, Rule(), "MJCF path relative to the scenario; default: the plant's");
    a->Visit("mass_scale", &mass_scale, Rule(R::kPositive), "link masses and inertias x this");
    a->Visit("armature_scale", &armature_scale, Rule(R::kPositive).OmitDefault(),
             "joint armature (reflected rotor inertia) x this; equal to mass_scale, the whole M(q) "
             "scales");
    a->Visit("friction_scale", &friction_scale, Rule(R::kNonNegative),
             "friction parameters x this");
    a->VisitOptional("nominal.friction",
                     "eq. (2) parameters of the nominal model; default: the plant's (then x "
                     "friction_scale)",
                     &friction, [a](FrictionParams* f) { SerializeFriction(a, f); });
  }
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
  std::string size = "640x480";  // as written; width and height are parsed from it
  int width = 640, height = 480;
  std::string camera;  // "" = free camera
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
  // initial.range_fraction: q(0) = centre + this x half-range per joint (model/arm_envelope.h)
  std::optional<Eigen::VectorXd> q0_range_fraction;
  // initial.perturbation (runner/initial_perturbation.h): q(0) += this x N(0, 1) per joint,
  // from a generator of its own seeded by (seed, perturbation_draw); 0 = off, bit for bit.
  double initial_perturbation = 0;  // [rad]
  int perturbation_draw = 0;
  // plant
  std::string torque_limit = "clamp";  // "clamp" | "ignore"
  FrictionParams friction;
  // sensors
  Eigen::VectorXd noise_std;   // Gaussian angle noise [rad], per joint
  Eigen::VectorXd resolution;  // encoder quantisation step [rad] per joint; 0 = none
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
  // disturbances (scenario/disturbance_config.h); empty = a contact-free run
  std::vector<DisturbanceConfig> disturbances;
  // The sections studies own (scenario/study_section.h: ensemble.setpoints, pair, ...), each
  // read by its study with SectionOf<T>(scenario); absent: that section's defaults.
  StudySectionValues study_sections;
  nlohmann::json variants;  // array or null
  nlohmann::json sweep;     // object or null
  int n = 0;                // joints of the plant model (known after loading it)
  // Every MJCF this scenario names, compiled once per process and shared (model/model_cache.h).
  std::shared_ptr<ModelCache> models;
  // The studies it was loaded against (scenario/study_catalog.h); its children are parsed
  // against the same. Null in a default-constructed scenario: `report` then has no choices.
  std::shared_ptr<const StudyCatalog> studies;
  // The observer and controller kinds it may name: the catalog's plus its `plugins` field's
  // libraries (plugin_host/catalog.h). Null in a default-constructed scenario: the built-ins.
  std::shared_ptr<const PluginCatalog> plugins;

  // Every field of the document, once. Sections are declared in document order; a section's
  // fields are parsed (ParseParams) and copied in (ReadArchive) by ParseScenario, which adds
  // what no single field can say (paths resolved, cross-field checks, derived defaults).
  template <class Archive>
  void Serialize(Archive* a) {
    SerializeTopLevel(a);
    SerializeInitialPlantSensors(a);
    SerializePlugins(a);
    SerializeScoring(a);
    SerializeRuns(a);
    a->template Include<DisturbanceConfig>();  // parsed per entry (scenario/disturbance_config.h)
    // The sections the studies of the catalog own, in the table's order (StudyCatalog::sections).
    a->StudySections(this);
  }

  // The top-level fields.
  template <class Archive>
  void SerializeTopLevel(Archive* a) {
    using R = ParamRule;
    using K = ParamKind;
    a->Section("", "top level");
    a->Visit("name", &name, Rule(),
             "run name, a name (see Names) of up to 200 characters; default output directory "
             "results/runs/<name>; default: the file name without .json, mapped into the name "
             "alphabet");
    a->Visit("description", &description, Rule(), "free text");
    a->Visit("model", &model, Required(),
             "plant MJCF path, relative to the scenario file (required)");
    a->Visit("duration", &duration, Rule(R::kPositive).Required(), "simulated time [s] (required)");
    a->Visit("seed", &seed, Rule(R::kNonNegativeInt).Max(kMaxSeed),
             "seed of the sensor-noise generator (an integer a double holds exactly)");
    a->Visit("timestep", &timestep, Rule(R::kPositive), "physics step [s]; the studies use 1 ms");
    a->Visit("integrator", &integrator, OneOf({"euler", "implicit"}),
             "euler | implicit (RK4 is rejected: it calls mjcb_control 4x per step)");
    a->Visit("control_period_steps", &control_period_steps, Rule(R::kPositiveInt).Max(kMaxSteps),
             "physics steps per control tick (sample-and-hold in between)");
    // `report` names a study of the catalog the scenario is loaded against (none: no choices).
    const StudyCatalog no_studies;
    const StudyCatalog& catalog = studies ? *studies : no_studies;
    const std::string report_meaning =
        "study report printed after the run: " + catalog.NamesText(" | ");
    a->Visit("report", &report, OneOf(catalog.Names()), report_meaning.c_str());
    a->Visit("plugins", DocOnly{K::kJson}, Rule(),
             "array of plugin library paths (shared libraries built against "
             "include/armbench/plugin.h), relative to the scenario file; their observer and "
             "controller kinds may be named like built-ins (docs/plugins-sdk.md)");
  }

  // The initial state, the plant beyond its MJCF, the sensors.
  template <class Archive>
  void SerializeInitialPlantSensors(Archive* a) {
    using R = ParamRule;
    a->Section("initial", "initial state of the plant");
    a->Visit("q", &q0, Rule(), "initial joint angles [rad]");
    a->Visit("qd", &qd0, Rule(), "initial joint velocities [rad/s]");
    a->Visit("range_fraction", &q0_range_fraction, Rule().Derived(),
             "initial joint angles as fractions of each joint's range: q = centre + this x "
             "half-range (an unlimited joint: 0 and pi), each in [-1, 1]; overrides q");
    a->Visit("on_reference", &start_on_reference, Rule(),
             "start on the reference (q = q_ref(0), qd = qd_ref(0)); overrides q and qd");
    a->Visit("perturbation", &initial_perturbation, Rule(R::kNonNegative).OmitDefault(),
             "std [rad] of a seeded round-off-sized offset added to each initial joint angle, at "
             "most 1e-6 (generator seeded by seed and perturbation_draw, not the sensor's); 0 = "
             "off");
    a->Visit("perturbation_draw", &perturbation_draw,
             Rule(R::kNonNegativeInt).Max(kMaxPerturbationDraw).OmitDefault(),
             "which draw of the perturbation generator for this seed (the round-off check's "
             "copy i uses draw i)");
    a->Section("plant", "the simulated arm beyond its MJCF");
    a->Visit("torque_limit", &torque_limit, OneOf({"clamp", "ignore"}),
             "clamp: actuators saturate at the MJCF ctrlrange; ignore: limits are only recorded");
    a->Section("plant.friction",
               "joint friction of observer paper eq. (2), added to the MJCF's own passive forces");
    SerializeFriction(a, &friction);
    a->Section("sensors", "what the controller and observers measure");
    a->Section("sensors.position", "joint encoders: q_meas = quantise(q + noise)");
    // Per joint (a real arm has different encoders and gears per joint); one scalar is every
    // joint and is written back as that scalar.
    a->Visit("noise_std", &noise_std, Rule(R::kNonNegative).ScalarWhenUniform(),
             "Gaussian angle noise std [rad]");
    a->Visit("resolution", &resolution, Rule(R::kNonNegative).ScalarWhenUniform(),
             "encoder quantisation step [rad]; 0 = none");
  }

  // The plugin sections (their own fields come from each plugin's ParamSpec list).
  template <class Archive>
  void SerializePlugins(Archive* a) {
    using K = ParamKind;
    // Plugin sections: `kind` (and an observer's `id`) are the engine's; every other field is
    // the plugin's own, declared in its ParamSpec list (plugins/params.h).
    a->Section("reference",
               "the reference trajectory; other fields are the kind's parameters (armbench list)");
    a->Visit("kind", DocOnly{K::kString}, Required(),
             "reference kind (required): see armbench list");
    a->Section("controller", "the controller; other fields are its parameters (armbench list)");
    a->Visit("kind", DocOnly{K::kString}, Required(),
             "controller kind (required): see armbench list");
    a->Section("observers[]",
               "each torque observer riding on the run; other fields are its parameters");
    a->Visit("kind", DocOnly{K::kString}, Required(),
             "observer kind (required): see armbench list");
    a->Visit("id", DocOnly{K::kString}, Rule(),
             "label and CSV column prefix, a name (see Names); default: the kind (ids must be "
             "unique)");
    a->template Include<NominalConfig>();
  }

  // The time series, the scoring window and rules, the clip defaults.
  template <class Archive>
  void SerializeScoring(Archive* a) {
    using R = ParamRule;
    a->Section("log", "the time series");
    a->Visit("every", &log_every, Rule(R::kPositiveInt).Max(kMaxSteps),
             "write every k-th step to timeseries.csv");
    a->Section("metrics", "scoring");
    a->Visit("from", &metrics_from, Rule(R::kNonNegative), "start of the metrics window [s]");
    a->Visit("settle_tolerance", &settle_tolerance, Rule(R::kOpenUnit),
             "settling band as a fraction of |e_i(0)| (setpoint runs)");
    a->Visit("precision_band", &precision_band, Rule(R::kPositive),
             "absolute error band [rad] of the 'reaches and stays' stability check (setpoint "
             "runs)");
    a->Visit("torque_lag", &torque_lag, Rule(R::kNonNegativeInt).Max(100).OmitDefault(),
             "observer scoring lag [steps]: tau_hat of row k against tau of row k - lag");
    a->Visit("exclude_after_torque_steps", &exclude_after_torque_steps,
             Rule(R::kNonNegative).OmitDefault(),
             "observer errors skip this long [s] after each friction torque step (a sign change "
             "of any joint's reference velocity); 0 = off");
    a->Section("video", "defaults for --video / --frame");
    a->Visit("fps", &video.fps, Rule(R::kPositive), "frames per simulated second");
    a->Visit("size", &video.size, Rule(), "WIDTHxHEIGHT in pixels, both even");
    a->Visit("camera", &video.camera, Rule(),
             "MJCF camera name, or \"shared\" (one free camera framing every tile of a "
             "comparison); default: a free camera framing the arm");
  }

  // The runs of one document: variants, a sweep, an ensemble.
  template <class Archive>
  void SerializeRuns(Archive* a) {
    using R = ParamRule;
    using K = ParamKind;
    // variants and sweep are checked by their own code (scenario.cc) and kept as JSON.
    a->Section("variants[]", "named runs of this scenario, each with overrides; one run per entry");
    a->Visit("name", DocOnly{K::kString}, Required(),
             "run label and output subdirectory, a name (see Names) (required)");
    a->Visit("set", DocOnly{K::kJson}, Required(),
             "object {PATH: JSON value} of overrides, as --set (required)");
    a->Section("sweep", "every combination of the axes' values is run; one summary row each");
    a->Section("sweep.axes[]", "one axis of the sweep");
    a->Visit("name", DocOnly{K::kString}, Required(),
             "axis label, a name (see Names), unique among the axes (required)");
    a->Visit("paths", DocOnly{K::kJson}, Required(),
             "array of field paths this axis sets (required)");
    a->Visit("values", DocOnly{K::kJson}, Required(),
             "array of values; each a JSON value for every path, or an array with one value per "
             "path (required)");
    a->Visit("labels", DocOnly{K::kJson}, Rule().Derived(),
             "array of names (see Names), one per value, for reports and directory names; "
             "default: each value (a string as is, else its JSON) mapped into the name alphabet");
    a->Section("ensemble",
               "paired replicates of the run: replicate k uses seed first_seed + k - 1; every "
               "observer rides on the same replicate");
    a->Visit("seeds", &seeds, Rule(R::kPositiveInt), "number of seeds (replicates); --seeds N");
    a->Visit("first_seed", &first_seed, Rule(R::kNonNegativeInt).Derived(),
             "seed of replicate 1; default: the scenario's seed");
  }
};

// Reads `file`, applies `overrides` (PATH=JSON strings, as given to --set), validates
// everything (including the model it names, every plugin's parameters and, by `studies`, the
// study it asks for) and returns the scenario. Throws InputError with one line
// "<file>: <field path>: <what was expected>".
Scenario LoadScenario(const std::string& file, const std::vector<std::string>& overrides,
                      std::shared_ptr<const StudyCatalog> studies);

// Same, from an in-memory document; `file` is used for messages and for resolving relative
// model paths (its directory). Models are compiled into `models` (the process's cache,
// ProcessModelCache, when null), so each file is compiled once per process.
Scenario ParseScenario(const nlohmann::json& doc, const std::string& file,
                       std::shared_ptr<const StudyCatalog> studies,
                       std::shared_ptr<ModelCache> models = nullptr);

// The directory label of value k of a sweep axis: its `labels` entry, else the value (a
// string as is, anything else as JSON) mapped into the name alphabet (names.h).
std::string SweepValueLabel(const nlohmann::json& axis, size_t k);

// The check that a kept record (steps x columns x 8 bytes) stays within kMaxRecordBytes
// (InputError naming `duration`). Made by ExecuteRun when the run keeps its record (a written
// series, a clip, a study reading it), never at load: a metrics-only run streams.
void CheckRecordFits(const Scenario& s, long columns);

// The fully resolved scenario (every default filled in, model paths absolute): the
// scenario.json a run writes, which `armbench run` accepts as is.
nlohmann::json ResolvedScenarioJson(const Scenario& s);

}  // namespace armbench
