// SPDX-License-Identifier: MIT
// Studies sized to the arm and honest outputs on other arms:
// - the relative reference kinds (excitation, range_setpoint) and initial.range_fraction fit
//   any arm: scenarios/ur5e_*.json run unchanged on a 7-joint arm (the controller study with
//   one more field, its alternating-sign setpoint);
// - a trajectory the motors cannot follow (inverse dynamics beyond a torque limit) is bad input
//   at load, naming the joint;
// - paper values and claims appear only where the plant is the paper's model by content: a
//   byte-identical copy elsewhere is the paper's setup, an edited copy is not.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.h"
#include "references/excitation_terms.h"
#include "scenario/model_files.h"
#include "studies/paper_setup.h"

namespace armbench::test_arm_sizing {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::ScratchDir;

std::string Source(const std::string& rel) { return std::string(ARMBENCH_SOURCE_DIR) + "/" + rel; }
std::string Quote(const std::string& s) { return "'" + s + "'"; }

// A 7-joint arm (alternating z/y hinges, 0.2 m links of 1 kg, ranges +-2 rad, 100 N m motors);
// joint 3 is named `weak` and given `weak_limit` N m.
std::string SevenJointArm(double weak_limit) {
  std::string bodies, closing, motors;
  for (int j = 1; j <= 7; ++j) {
    const std::string name = j == 3 ? "weak" : "j" + std::to_string(j);
    bodies += "<body pos='0 0 " + std::string(j == 1 ? "0" : "0.2") + "'><joint name='" + name +
              "' axis='" + (j % 2 ? "0 0 1" : "0 1 0") +
              "' range='-2 2' limited='true'/><geom type='capsule' fromto='0 0 0 0.2 0 0.2' "
              "size='0.03' mass='1' contype='0' conaffinity='0'/>";
    closing += "</body>";
    const double limit = j == 3 ? weak_limit : 100;
    motors += "<motor joint='" + name + "' gear='1' ctrllimited='true' ctrlrange='" +
              std::to_string(-limit) + " " + std::to_string(limit) + "'/>";
  }
  return "<mujoco><compiler angle='radian'/><option timestep='0.001'/><worldbody>" + bodies +
         closing + "</worldbody><actuator>" + motors + "</actuator></mujoco>";
}

json Metrics(const std::string& dir) {
  return json::parse(testing::ReadFile(dir + "/metrics.json"));
}

// A short run into dir/out; its result.
testing::CliResult RunShort(const std::string& scenario, const ScratchDir& dir,
                            const std::string& sets) {
  return testing::RunArmbench("run " + Quote(scenario) + " --set duration=2 " + sets +
                              " --no-series --quiet --out " + Quote(dir / "out"));
}

// The excitation's terms: amplitudes sum to the fraction of the half-range unless the speed
// limit scales them down, and the peak speed never exceeds the limit.
TEST(Excitation, AmplitudesFitRangeAndSpeed) {
  for (double half : {0.5, 2.0, 3.14159}) {
    for (double limit : {0.1, 1.0, 100.0}) {
      const ExcitationTerms e = ExcitationFor(1, half, 0.25, limit, 0.1);
      double sum = 0, speed = 0;
      for (int k = 0; k < kExcitationTerms; ++k) {
        sum += e.amplitude[k];
        speed += 2 * M_PI * e.frequency_hz[k] * e.amplitude[k];
      }
      EXPECT_LE(sum, 0.25 * half * (1 + 1e-12));
      EXPECT_LE(speed, limit * (1 + 1e-12));
      if (limit == 100.0) {  // no scaling needed
        EXPECT_NEAR(sum, 0.25 * half, 1e-12);
      }
    }
  }
}

// Both UR5e scenarios run on the UR5e and, unchanged but for the model (and the controller
// study's per-joint setpoint signs), on a 7-joint arm.
TEST(ArmSizing, RunsOnSixAndSevenJoints) {
  ScratchDir dir;
  testing::WriteFile(dir / "seven.xml", SevenJointArm(100));
  struct Case {
    const char* scenario;
    std::string sets;
    int n;
  };
  for (const Case& c :
       {Case{"scenarios/ur5e_table2.json", "", 6}, Case{"scenarios/ur5e_controller.json", "", 6},
        Case{"scenarios/ur5e_table2.json", "--set model=" + Quote(dir / "seven.xml"), 7},
        Case{"scenarios/ur5e_controller.json",
             "--set model=" + Quote(dir / "seven.xml") + " --set reference.fraction=0.25", 7}}) {
    std::filesystem::remove_all(dir / "out");
    const auto r = RunShort(Source(c.scenario), dir, c.sets);
    ASSERT_EQ(r.exit_code, 0) << c.scenario << " " << c.sets << ": " << r.err;
    const json resolved = json::parse(testing::ReadFile(dir / "out/scenario.json"));
    EXPECT_EQ(resolved["initial"].value("q", json::array()).size(), static_cast<size_t>(c.n));
  }
}

// initial.range_fraction and range_setpoint: q(0) at the centre of each range, q_d a quarter of
// the half-range away (the 7-joint arm's ranges are +-2 rad: centre 0, half-range 2).
TEST(ArmSizing, RangeFractionsPerJoint) {
  ScratchDir dir;
  testing::WriteFile(dir / "seven.xml", SevenJointArm(100));
  const auto r = RunShort(Source("scenarios/ur5e_controller.json"), dir,
                          "--set model=" + Quote(dir / "seven.xml") +
                              " --set reference.fraction=0.25 --set initial.range_fraction=-0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json s = json::parse(testing::ReadFile(dir / "out/sofpd_s/scenario.json"));
  for (int j = 0; j < 7; ++j) EXPECT_DOUBLE_EQ(s["initial"]["q"][j].get<double>(), -1.0);
  const auto bad =
      testing::RunArmbench("validate " + Quote(Source("scenarios/ur5e_controller.json")) +
                           " --set reference.fraction=1.5");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err,
              HasSubstr("reference.fraction[0]: expected a fraction of the half-range in [-1, 1]"));
}

// A trajectory whose inverse dynamics exceed a torque limit: exit 2 at load, the joint by name
// and 1-based index; the same with the limits ignored runs (they are only recorded then).
TEST(ArmSizing, BeyondTorqueLimitIsBadInput) {
  ScratchDir dir;
  testing::WriteFile(dir / "weak.xml", SevenJointArm(0.5));
  const std::string model = " --set model=" + Quote(dir / "weak.xml");
  const auto r =
      testing::RunArmbench("validate " + Quote(Source("scenarios/ur5e_table2.json")) + model);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr(": reference: expected a trajectory the motors can follow"));
  EXPECT_THAT(r.err, HasSubstr("joint 'weak' (3)"));
  EXPECT_THAT(r.err, HasSubstr("beyond its torque limit 0.5 N m"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const auto ignored =
      testing::RunArmbench("validate " + Quote(Source("scenarios/ur5e_table2.json")) + model +
                           " --set plant.torque_limit=ignore");
  EXPECT_EQ(ignored.exit_code, 0) << ignored.err;
}

// The hashes the studies recognise are those of the shipped paper models (editing one of them on
// purpose means updating studies/paper_setup.h: this names the new hash).
TEST(PaperSetup, HashesAreShippedModels) {
  EXPECT_EQ(Sha256OfFile(Source("models/er3.xml"), "test"), kObserverPaperModelSha256);
  EXPECT_EQ(Sha256OfFile(Source("models/arm3.xml"), "test"), kControllerPaperModelSha256);
}

// Observer study: the paper's columns and claims on models/er3.xml and on a byte-identical copy
// of it elsewhere; none on a copy with one mass changed (the same joint count).
TEST(PaperSetup, ObserverValuesOnPaperModel) {
  ScratchDir dir;
  const std::string er3 = testing::ReadFile(Source("models/er3.xml"));
  testing::WriteFile(dir / "copy.xml", er3);
  std::string edited = er3;
  const std::string mass = "mass=\"7.0\"";
  ASSERT_NE(edited.find(mass), std::string::npos);
  edited.replace(edited.find(mass), mass.size(), "mass=\"7.5\"");
  testing::WriteFile(dir / "edited.xml", edited);
  for (const auto& [model, paper] :
       {std::pair{Source("models/er3.xml"), true}, std::pair{dir / "copy.xml", true},
        std::pair{dir / "edited.xml", false}}) {
    std::filesystem::remove_all(dir / "out");
    const auto r =
        RunShort(Source("scenarios/er3_table2.json"), dir, "--set model=" + Quote(model));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json t = Metrics(dir / "out")["table2"];
    EXPECT_EQ(t.contains("paper"), paper) << model;
    EXPECT_EQ(t["claims"].empty(), !paper) << model;
    EXPECT_EQ(t.contains("comparisons"), !paper) << model;
    const std::string report = testing::ReadFile(dir / "out/report.txt");
    if (paper) {
      EXPECT_THAT(report, HasSubstr("[paper] beside ours"));
      EXPECT_THAT(report, HasSubstr("Claims ledger (observer paper"));
    } else {
      EXPECT_THAT(report, Not(HasSubstr("[paper]")));
      EXPECT_THAT(report, Not(HasSubstr("Claims ledger")));
      EXPECT_THAT(report, HasSubstr("not the paper's setup"));
      EXPECT_THAT(report, Not(HasSubstr("reproduced")));
    }
  }
}

// Controller study: claims and the paper's kappa_g on models/arm3.xml only; on the UR5e
// comparisons, with no paper value and no "reproduced" / "not reproduced" verdicts.
TEST(PaperSetup, ControllerClaimsOnPaperModel) {
  ScratchDir dir;
  auto run = [&](const std::string& scenario) {
    std::filesystem::remove_all(dir / "out");
    const auto r = RunShort(Source(scenario), dir, "");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return Metrics(dir / "out")["report"];
  };
  const json paper = run("scenarios/arm3_sim1.json");
  EXPECT_FALSE(paper["claims"].empty());
  EXPECT_TRUE(paper.contains("kappa_g_paper"));
  EXPECT_FALSE(paper.contains("comparisons"));
  const json other = run("scenarios/ur5e_controller.json");
  EXPECT_TRUE(other["claims"].empty());
  EXPECT_FALSE(other.contains("kappa_g_paper"));
  ASSERT_FALSE(other["comparisons"].empty());
  for (const json& c : other["comparisons"]) {
    EXPECT_EQ(c["paper"], "(not the paper's setup)") << c.dump();
    EXPECT_NE(c["verdict"], "reproduced") << c.dump();
    EXPECT_NE(c["verdict"], "not reproduced") << c.dump();
  }
  const std::string report = testing::ReadFile(dir / "out/report.txt");
  EXPECT_THAT(report, Not(HasSubstr("Claims ledger")));
  EXPECT_THAT(report, HasSubstr("not the paper's setup"));
}

}  // namespace
}  // namespace armbench::test_arm_sizing
