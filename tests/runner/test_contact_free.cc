// SPDX-License-Identifier: MIT
// Collision detection is skipped only where no contact is possible, and skipping it changes no
// number: every committed scenario's run is bit for bit the same with MuJoCo's collision
// detection switched back on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "build_info.h"
#include "core/error.h"
#include "model/arm_model.h"
#include "model/contact_free.h"
#include "model/model_cache.h"
#include "runner/batch.h"
#include "runner/runner.h"
#include "scenario/scenario.h"
#include "studies/study.h"

namespace armbench::test_contact_free {
namespace {

const std::string kRoot = ARMBENCH_SOURCE_DIR;

MjModelPtr FromXml(const std::string& bodies) {
  return LoadMjcfString("<mujoco><worldbody>" + bodies + "</worldbody></mujoco>");
}

// The papers' arms declare contype = conaffinity = 0 on every geom: nothing can collide.
TEST(ContactFree, PapersArmsCannotCollide) {
  for (const char* name : {"er3", "arm3"}) {
    MjModelPtr m = LoadMjcf(kRoot + "/models/" + name + ".xml", name);
    EXPECT_FALSE(AnyGeomPairCanCollide(m.get())) << name;
  }
}

// Matching bits on two bodies can collide; on one body they never do; zero bits never do.
TEST(ContactFree, FollowsContactBitsAndBodies) {
  const std::string two_bodies =
      "<body><geom size='.1' contype='1' conaffinity='0'/></body>"
      "<body pos='1 0 0'><geom size='.1' contype='0' conaffinity='1'/></body>";
  EXPECT_TRUE(AnyGeomPairCanCollide(FromXml(two_bodies).get()));
  const std::string one_body =
      "<body><geom size='.1' contype='1' conaffinity='1'/>"
      "<geom pos='1 0 0' size='.1' contype='1' conaffinity='1'/></body>";
  EXPECT_FALSE(AnyGeomPairCanCollide(FromXml(one_body).get()));
  const std::string mismatched =
      "<body><geom size='.1' contype='1' conaffinity='1'/></body>"
      "<body pos='1 0 0'><geom size='.1' contype='2' conaffinity='2'/></body>";
  EXPECT_FALSE(AnyGeomPairCanCollide(FromXml(mismatched).get()));
}

// An explicit <pair> collides whatever the bits say.
TEST(ContactFree, ExplicitPairCanCollide) {
  MjModelPtr m = LoadMjcfString(
      "<mujoco><worldbody><body><geom name='a' size='.1' contype='0' conaffinity='0'/></body>"
      "<body pos='1 0 0'><geom name='b' size='.1' contype='0' conaffinity='0'/></body>"
      "</worldbody><contact><pair geom1='a' geom2='b'/></contact></mujoco>");
  EXPECT_TRUE(AnyGeomPairCanCollide(m.get()));
  EXPECT_FALSE(DisableCollisionWhereNothingCollides(m.get()));
  EXPECT_FALSE(m->opt.disableflags & mjDSBL_CONTACT);
}

std::vector<std::string> CommittedScenarios() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(kRoot + "/scenarios"))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

Record RunFirstChild(const Scenario& s, bool collision_on) {
  PreparedRun run = PrepareRun(ChildScenario(s, ExpandChildren(s).front()));
  if (collision_on) {
    MjModelPtr copy = CopyModel(run.model.get());
    copy->opt.disableflags &= ~mjDSBL_CONTACT;
    run.model = std::shared_ptr<const mjModel>(std::move(copy));
  }
  return ExecuteRun(run).record;
}

// The first 2 s of the scenario, or all of it where its events need longer.
Scenario ShortOrAsCommitted(const std::string& file) {
  try {
    return LoadScenario(file, {"duration=2"}, RegisteredStudyCatalog());
  } catch (const InputError&) {
    return LoadScenario(file, {}, RegisteredStudyCatalog());
  }
}

// Every committed scenario (first variant or combination, first 2 s where it allows): identical
// records with collision detection skipped and with it on; the papers' plants do skip it.
TEST(ContactFree, CommittedScenariosBitForBit) {
  int skipped = 0;
  for (const std::string& file : CommittedScenarios()) {
    SCOPED_TRACE(file);
    const Scenario s = ShortOrAsCommitted(file);
    const Record fast = RunFirstChild(s, false), full = RunFirstChild(s, true);
    ASSERT_EQ(fast.data.size(), full.data.size());
    ASSERT_GT(fast.rows, 0);
    EXPECT_EQ(0, std::memcmp(fast.data.data(), full.data.data(), fast.data.size() * 8));
    PreparedRun probe = PrepareRun(ChildScenario(s, ExpandChildren(s).front()));
    skipped += (probe.model->opt.disableflags & mjDSBL_CONTACT) != 0;
  }
  EXPECT_GT(skipped, 0);
}

}  // namespace
}  // namespace armbench::test_contact_free
