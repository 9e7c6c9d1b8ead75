// SPDX-License-Identifier: MIT
// Clip tracks come from each finished run's own view (video/run_track.h), through one labelling
// function for `run` and `compare`: after a failed child, the next tile is captioned with its
// own controller, and its frames are the record's rows every 1/fps s.
#include <gtest/gtest.h>

#include <map>
#include <mutex>

#include "build_info.h"
#include "runner/batch.h"
#include "scenario/scenario.h"
#include "studies/study.h"
#include "video/run_track.h"

namespace armbench::test_track_labels {
namespace {

// When the first child (sofpd_s, absurd gains) fails, the second's track is captioned with its
// own controller (sopd), has its own columns, limits and ghost, and frames every 1/30 s.
TEST(TrackLabels, CaptionAfterFailedChild) {
  // sofpd_s with absurd gains diverges at the first step; sopd runs.
  const Scenario s =
      LoadScenario(std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/arm3_sim2.json",
                   {"duration=0.2", "variants[0].set.controller.kp=[1e300,1e300,1e300]"},
                   RegisteredStudyCatalog());
  std::mutex mutex;
  std::map<size_t, video::Track> tracks;
  BatchOptions o;
  o.quiet = true;
  o.jobs = 2;
  o.post_run.push_back([&](const RunView& run, RunAnalysis&) {
    video::Track t = video::TrackOfRun(run, s.name, 30);
    std::lock_guard<std::mutex> lock(mutex);
    tracks.emplace(run.index, std::move(t));
  });
  ResultTree out;
  const BatchResult b = RunBatch(s, o, out);
  ASSERT_EQ(b.children.size(), 2u);
  EXPECT_FALSE(b.children[0].failure.empty()) << "the first child was meant to fail";
  ASSERT_TRUE(b.children[1].failure.empty()) << b.children[1].failure;
  ASSERT_EQ(tracks.size(), 1u);
  ASSERT_EQ(tracks.count(1), 1u);
  const video::Track& t = tracks.at(1);
  EXPECT_EQ(t.label, "arm3_sim2 / sopd");
  EXPECT_EQ(t.subtitle, "controller sopd");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"e [rad]", "tau [N m]"}));
  EXPECT_EQ(t.limit_column, 1);
  EXPECT_EQ(t.limits, (std::vector<double>{50, 30, 30}));
  EXPECT_EQ(t.ghost_qpos.size(), 3u);  // a set-point run: the ghost at q_d
  ASSERT_NE(t.model, nullptr);
  EXPECT_EQ(t.model_holder.get(), t.model);  // the track keeps the plant it renders alive
  // t = 0, 1/30, ..., 5/30 s: the frame at t = 0.2 s would be step 200 of a 200-step run.
  ASSERT_EQ(t.frames.size(), 6u);
  for (size_t i = 0; i < t.frames.size(); ++i) EXPECT_NEAR(t.frames[i].t, i / 30.0, 1e-3);
}

}  // namespace
}  // namespace armbench::test_track_labels
