// Bad input of every kind gets one clear line on stderr naming the file, the field and what was
// expected, exit code 2 (3 for a failed run), and leaves no results behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "build_info.h"

#include <filesystem>

#include "cli_support.h"

namespace armbench {
namespace {

using armbench::testing::CliResult;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using ::testing::HasSubstr;

const std::string kModels = std::string(ARMBENCH_SOURCE_DIR) + "/models";

// A valid arm3 scenario body with one field replaced or added by `extra` (raw JSON members).
std::string Scenario(const std::string& extra, bool with_duration = true) {
  return std::string("{\"model\": \"") + kModels + "/arm3.xml\"," +
         (with_duration ? "\"duration\": 0.1," : "") +
         "\"reference\": {\"kind\": \"setpoint\", \"q\": [1, 1, 1]}," + extra + "}";
}

struct Case {
  const char* name;
  std::string scenario;  // file content ("" = do not write a file)
  std::string args;      // after "run <file>"
  std::string expected;  // substring of the one stderr line
  int code = 2;
};

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, OneLineAndExitCode) {
  const Case& c = GetParam();
  ScratchDir dir;
  const std::string file = dir / "x.json";
  if (!c.scenario.empty()) WriteFile(file, c.scenario);
  const std::string out = dir / "out";
  CliResult r = RunArmbench("run " + file + " --out " + out + " " + c.args);
  EXPECT_EQ(r.exit_code, c.code) << r.err;
  EXPECT_THAT(r.err, HasSubstr(c.expected));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "a failed run must not leave results";
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

const std::string kCtl = "\"controller\": {\"kind\": \"sofpd_s\"}";

INSTANTIATE_TEST_SUITE_P(
    Scenarios, BadInput,
    ::testing::Values(
        Case{"unknown_top_field", Scenario(kCtl + ", \"duraton\": 3"), "",
             "x.json: duraton: unknown field; expected one of: name,"},
        Case{"negative_gain",
             Scenario("\"controller\": {\"kind\": \"sofpd_s\", \"kp\": [10, 6, -1]}"), "",
             "x.json: controller.kp[2]: expected a number > 0, got -1"},
        Case{"unknown_controller", Scenario("\"controller\": {\"kind\": \"pid\"}"), "",
             "x.json: controller.kind: unknown controller 'pid'; expected one of: lopd_s, "
             "pd_gravity, sofpd, sofpd_s, sopd, sopd_s"},
        Case{"missing_duration", Scenario(kCtl, false), "",
             "x.json: duration: required field is missing"},
        Case{"rk4_rejected", Scenario(kCtl + ", \"integrator\": \"RK4\""), "",
             "x.json: integrator: expected one of: euler, implicit; got \"RK4\""},
        Case{"invalid_json", "{\"model\": ", "", "x.json: invalid JSON"},
        Case{"missing_model", "{\"model\": \"nope.xml\", \"duration\": 1}", "",
             "x.json: model: cannot load model"},
        Case{"wrong_length_gain",
             Scenario("\"controller\": {\"kind\": \"sofpd_s\", \"kd\": [1, 2]}"), "",
             "x.json: controller.kd: expected 3 values (one per joint) or one scalar, got 2"},
        Case{"unknown_nested_field",
             Scenario(kCtl + ", \"sensors\": {\"position\": {\"noise\": 1}}"), "",
             "x.json: sensors.position.noise: unknown field; expected one of: noise_std, "
             "resolution"},
        Case{"negative_noise",
             Scenario(kCtl + ", \"sensors\": {\"position\": {\"noise_std\": -1}}"), "",
             "x.json: sensors.position.noise_std: expected a number >= 0, got -1"},
        Case{"unknown_observer", Scenario(kCtl + ", \"observers\": [{\"kind\": \"kalman\"}]"), "",
             "x.json: observers[0].kind: unknown observer 'kalman'; expected one of: linear, "
             "momentum, stsmo"},
        Case{"duplicate_observer_id",
             Scenario(kCtl + ", \"observers\": [{\"kind\": \"stsmo\"}, {\"kind\": \"stsmo\"}]"), "",
             "x.json: observers[1].id: duplicate observer id \"stsmo\""},
        Case{"nan_like_gain", Scenario("\"controller\": {\"kind\": \"sofpd_s\", \"a1\": 1.5}"), "",
             "x.json: controller.a1: expected a number in (0, 1), got 1.5"},
        Case{"wrong_type", Scenario(kCtl + ", \"duration\": \"long\""), "",
             "x.json: duration: expected a number > 0, got \"long\""},
        Case{"set_unknown_path", Scenario(kCtl), "--set controler.kp=1",
             "--set controler.kp=1: controler: unknown field"},
        Case{"set_bad_syntax", Scenario(kCtl), "--set duration",
             "--set duration: expected PATH=JSON"},
        Case{"set_bad_value", Scenario(kCtl), "--set controller.kp=-3",
             "--set controller.kp=-3: controller.kp: expected a number > 0, got -3"},
        Case{"missing_file", "", "", "x.json: cannot open scenario file"},
        Case{"bad_jobs", Scenario(kCtl), "--jobs 0", "command line: --jobs"},
        Case{"unknown_flag", Scenario(kCtl), "--speed 3", "command line:"},
        Case{"diverged_run",
             Scenario("\"controller\": {\"kind\": \"pd_gravity\", \"kp\": 1e9, \"kd\": 1e7}, "
                      "\"plant\": {\"torque_limit\": \"ignore\"}"),
             "", "x.json: run failed at t = ", 3}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(BadModel, NotAnArm) {
  ScratchDir dir;
  WriteFile(
      dir / "slide.xml",
      "<mujoco><worldbody><body><joint name='s' type='slide'/><geom size='0.1'/></body></worldbody>"
      "<actuator><motor joint='s'/></actuator></mujoco>");
  WriteFile(dir / "x.json",
            "{\"model\": \"slide.xml\", \"duration\": 1, \"reference\": {\"kind\": \"setpoint\", "
            "\"q\": [0]},"
            "\"controller\": {\"kind\": \"pd_gravity\"}}");
  CliResult r = RunArmbench("validate " + (dir / "x.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("x.json: model"));
  EXPECT_THAT(r.err, HasSubstr("hinge"));
}

TEST(Validate, AcceptsEveryCommittedScenario) {
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(ARMBENCH_SOURCE_DIR) + "/scenarios")) {
    if (e.path().extension() != ".json") continue;
    CliResult r = RunArmbench("validate " + e.path().string());
    EXPECT_EQ(r.exit_code, 0) << e.path() << ": " << r.err;
    EXPECT_THAT(r.out, HasSubstr(": ok ("));
  }
}

TEST(List, ShowsEveryFamilyWithDefaults) {
  CliResult r = RunArmbench("list");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* name : {"sofpd_s", "lopd_s", "sopd", "sopd_s", "sofpd", "pd_gravity", "stsmo",
                           "linear", "momentum", "setpoint", "sinusoid"})
    EXPECT_THAT(r.out, HasSubstr(std::string("  ") + name + ": "));
  EXPECT_THAT(r.out, HasSubstr("1800"));  // stsmo k3 default
  CliResult s = RunArmbench("list --schema");
  EXPECT_EQ(s.exit_code, 0);
  EXPECT_THAT(s.out, HasSubstr("sensors.position"));
}

}  // namespace
}  // namespace armbench
