#include "scenario/schema.h"

#include "core/error.h"

namespace armbench {

const std::vector<SchemaSection>& ScenarioSchema() {
  using K = ParamKind;
  using R = ParamRule;
  static const std::vector<SchemaSection> schema = {
      {"",
       "top level",
       {
           {"name", K::kString, "", R::kAny, "run name; default: the file name without .json"},
           {"description", K::kString, "", R::kAny, "free text"},
           {"model", K::kString, nullptr, R::kAny,
            "plant MJCF path, relative to the scenario file (required)"},
           {"duration", K::kNumber, nullptr, R::kPositive, "simulated time [s] (required)"},
           {"seed", K::kNumber, 1, R::kNonNegativeInt, "seed of the sensor-noise generator"},
           {"timestep", K::kNumber, 0.001, R::kPositive, "physics step [s]; the studies use 1 ms"},
           {"integrator",
            K::kString,
            "euler",
            R::kAny,
            "euler | implicit (RK4 is rejected: it calls mjcb_control 4x per step)",
            {"euler", "implicit"}},
           {"control_period_steps", K::kNumber, 1, R::kPositiveInt,
            "physics steps per control tick (sample-and-hold in between)"},
           {"report",
            K::kString,
            "none",
            R::kAny,
            "study report printed after the run: none | observer_table2 | controller_study | sweep",
            {"none", "observer_table2", "controller_study", "sweep"}},
       },
       {"initial", "plant", "sensors", "reference", "controller", "observers", "log", "metrics",
        "video", "variants", "sweep"}},
      {"initial",
       "initial state of the plant",
       {
           {"q", K::kVector, 0.0, R::kAny, "initial joint angles [rad]"},
           {"qd", K::kVector, 0.0, R::kAny, "initial joint velocities [rad/s]"},
           {"on_reference", K::kBool, false, R::kAny,
            "start on the reference (q = q_ref(0), qd = qd_ref(0)); overrides q and qd"},
       },
       {}},
      {"plant",
       "the simulated arm beyond its MJCF",
       {
           {"torque_limit",
            K::kString,
            "clamp",
            R::kAny,
            "clamp: actuators saturate at the MJCF ctrlrange; ignore: limits are only recorded",
            {"clamp", "ignore"}},
       },
       {"friction"}},
      {"plant.friction",
       "joint friction of observer paper eq. (2), added to the MJCF's own passive forces",
       {
           {"coulomb", K::kVector, 0.0, R::kNonNegative, "f_c, Coulomb friction [N m]"},
           {"viscous", K::kVector, 0.0, R::kNonNegative, "f_v, viscous friction [N m s/rad]"},
           {"offset", K::kVector, 0.0, R::kAny, "f_b, friction offset [N m]"},
       },
       {}},
      {"sensors", "what the controller and observers measure", {}, {"position"}},
      {"sensors.position",
       "joint encoders: q_meas = quantise(q + noise)",
       {
           {"noise_std", K::kNumber, 0.0, R::kNonNegative, "Gaussian angle noise std [rad]"},
           {"resolution", K::kNumber, 0.0, R::kNonNegative,
            "encoder quantisation step [rad]; 0 = none"},
       },
       {}},
      {"reference",
       "the reference trajectory; other fields are the kind's parameters (armbench list)",
       {{"kind", K::kString, nullptr, R::kAny, "reference kind (required): see armbench list"}},
       {}},
      {"controller",
       "the controller; other fields are its parameters (armbench list)",
       {{"kind", K::kString, nullptr, R::kAny, "controller kind (required): see armbench list"}},
       {"nominal"}},
      {"observers[]",
       "each torque observer riding on the run; other fields are its parameters",
       {{"kind", K::kString, nullptr, R::kAny, "observer kind (required): see armbench list"},
        {"id", K::kString, "", R::kAny,
         "label and CSV column prefix; default: the kind (ids must be unique)"}},
       {"nominal"}},
      {"nominal",
       "controller.nominal / observers[].nominal: the plugin's own model of the arm (Remark 1)",
       {
           {"model", K::kString, "", R::kAny,
            "MJCF path relative to the scenario; default: the plant's"},
           {"mass_scale", K::kNumber, 1.0, R::kPositive, "link masses and inertias x this"},
           {"friction_scale", K::kNumber, 1.0, R::kNonNegative, "friction parameters x this"},
       },
       {"friction"}},
      {"nominal.friction",
       "eq. (2) parameters of the nominal model; default: the plant's (then x friction_scale)",
       {
           {"coulomb", K::kVector, 0.0, R::kNonNegative, "f_c [N m]"},
           {"viscous", K::kVector, 0.0, R::kNonNegative, "f_v [N m s/rad]"},
           {"offset", K::kVector, 0.0, R::kAny, "f_b [N m]"},
       },
       {}},
      {"log",
       "the time series",
       {{"every", K::kNumber, 1, R::kPositiveInt, "write every k-th step to timeseries.csv"}},
       {}},
      {"metrics",
       "scoring",
       {
           {"from", K::kNumber, 0.5, R::kNonNegative, "start of the metrics window [s]"},
           {"settle_tolerance", K::kNumber, 0.02, R::kOpenUnit,
            "settling band as a fraction of |e_i(0)| (setpoint runs)"},
           {"precision_band", K::kNumber, 1e-3, R::kPositive,
            "absolute error band [rad] of the 'reaches and stays' stability check (setpoint runs)"},
       },
       {}},
      {"video",
       "defaults for --video / --frame",
       {
           {"fps", K::kNumber, 30, R::kPositive, "frames per simulated second"},
           {"size", K::kString, "640x480", R::kAny, "WIDTHxHEIGHT in pixels, both even"},
           {"camera", K::kString, "", R::kAny,
            "MJCF camera name; default: a free camera framing the arm"},
       },
       {}},
      {"variants[]",
       "named runs of this scenario, each with overrides; one run per entry",
       {{"name", K::kString, nullptr, R::kAny, "run label and output subdirectory (required)"},
        {"set", K::kJson, nullptr, R::kAny,
         "object {PATH: JSON value} of overrides, as --set (required)"}},
       {}},
      {"sweep", "every combination of the axes' values is run; one summary row each", {}, {"axes"}},
      {"sweep.axes[]",
       "one axis of the sweep",
       {{"name", K::kString, nullptr, R::kAny, "axis label (required)"},
        {"paths", K::kJson, nullptr, R::kAny, "array of field paths this axis sets (required)"},
        {"values", K::kJson, nullptr, R::kAny,
         "array of values; each a JSON value for every path, or an array with one value per path "
         "(required)"},
        {"labels",
         K::kJson,
         nullptr,
         R::kAny,
         "array of strings naming the values in reports and directory names; default: the values",
         {},
         true}},
       {}},
  };
  return schema;
}

const SchemaSection& SchemaFor(const std::string& path) {
  for (const auto& s : ScenarioSchema())
    if (s.path == path) return s;
  ARMBENCH_DEMAND(false && "unknown schema section");
  return ScenarioSchema().front();
}

}  // namespace armbench
