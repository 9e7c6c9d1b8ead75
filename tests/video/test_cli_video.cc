// SPDX-License-Identifier: MIT
// Clips through the CLI: rendering never changes the run's results, and bad video options are
// bad input (exit 2, one line, no partial file, no results).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "build_info.h"

#include <filesystem>

#include "cli_support.h"

namespace armbench::test_cli_video {
namespace {

using armbench::testing::CliResult;
using armbench::testing::ReadFile;
using armbench::testing::ReadResultFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kScenarios = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/";

// A run with --video and --frame writes a clip and a still, and its time series and
// metrics.json are byte-identical to the same run without them.
TEST(CliVideo, RenderingDoesNotChangeResults) {
  ScratchDir dir;
  const std::string base = "run " + kScenarios + "arm3_sim1.json --set duration=1 --quiet --out ";
  ASSERT_EQ(RunArmbench(base + (dir / "plain")).exit_code, 0);
  CliResult r = RunArmbench(base + (dir / "video") + " --video " + (dir / "clip.mp4") +
                            " --size 320x240 --frame 0.5 " + (dir / "still.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(fs::file_size(dir / "clip.mp4"), 1000u);
  EXPECT_GT(fs::file_size(dir / "still.png"), 1000u);
  for (const char* f :
       {"sofpd_s/timeseries.csv", "lopd_s/timeseries.csv", "sofpd_s/metrics.json", "metrics.json"})
    EXPECT_EQ(ReadResultFile(dir / (std::string("plain/") + f)),
              ReadResultFile(dir / (std::string("video/") + f)))
        << f;
}

// The observer study (er3_table2, 0.5 s) renders a clip through the front camera at 20 fps.
TEST(CliVideo, ObserverRunClip) {
  ScratchDir dir;
  CliResult r =
      RunArmbench("run " + kScenarios +
                  "er3_table2.json --set duration=0.5 --set metrics.from=0 --quiet --out " +
                  (dir / "o") + " --video " + (dir / "er3.mp4") + " --camera front --fps 20");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(fs::file_size(dir / "er3.mp4"), 1000u);
}

// The container follows the extension (libavformat's muxer for it), never an MP4 named .mkv.
TEST(CliVideo, ContainerFollowsTheExtension) {
  ScratchDir dir;
  const std::string base =
      "run " + kScenarios + "arm3_sim1.json --set duration=0.3 --quiet --size 64x48 --out ";
  ASSERT_EQ(RunArmbench(base + (dir / "a") + " --video " + (dir / "c.mkv")).exit_code, 0);
  ASSERT_EQ(RunArmbench(base + (dir / "b") + " --video " + (dir / "c.mov")).exit_code, 0);
  ASSERT_EQ(RunArmbench(base + (dir / "c") + " --video " + (dir / "c.MP4")).exit_code, 0);
  const std::string mkv = ReadFile(dir / "c.mkv"), mov = ReadFile(dir / "c.mov"),
                    mp4 = ReadFile(dir / "c.MP4");
  EXPECT_EQ(mkv.substr(0, 4), "\x1a\x45\xdf\xa3");  // EBML header
  EXPECT_EQ(mov.substr(4, 8), "ftypqt  ");          // QuickTime brand
  EXPECT_EQ(mp4.substr(4, 4), "ftyp");
  EXPECT_NE(mp4.substr(8, 4), "qt  ");
}

// `armbench validate` refuses a scenario's bad video.camera, video.fps or video.size: exit 2,
// one line naming the file and the video field.
TEST(CliVideo, ValidateChecksVideoFields) {
  for (const auto& [set, needle] : std::vector<std::pair<std::string, std::string>>{
           {"video.camera=nope", "camera 'nope' not found"},
           {"video.fps=1e-300", "expected a frame rate in [0.01, 1000]"},
           {"video.size=16384x16384", "expected at most 7680x4320"}}) {
    CliResult r = RunArmbench("validate " + kScenarios + "arm3_sim1.json --set " + set);
    EXPECT_EQ(r.exit_code, 2) << set << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(needle));
    EXPECT_THAT(r.err, HasSubstr("arm3_sim1.json: video"));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

struct BadVideo {
  const char* name;
  std::string args;
  std::string expected;
};

class CliBadVideo : public ::testing::TestWithParam<BadVideo> {};

// Each bad video option (size, fps, camera, container, frame time, strip, unwritable path) is
// bad input: exit 2, one line saying what was expected, and nothing written, not even results.
TEST_P(CliBadVideo, IsBadInputAndLeavesNothing) {
  ScratchDir dir;
  std::string args = GetParam().args;
  for (size_t p; (p = args.find("DIR")) != std::string::npos;)
    args.replace(p, 3, dir.path().string());
  CliResult r = RunArmbench("run " + kScenarios + "arm3_sim1.json --set duration=0.2 --out " +
                            (dir / "out") + " " + args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(GetParam().expected));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  for (const auto& e : fs::directory_iterator(dir.path()))
    ADD_FAILURE() << "left behind: " << e.path();
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadVideo,
    ::testing::Values(
        BadVideo{"odd_size", "--video DIR/a.mp4 --size 641x480", "expected even width and height"},
        BadVideo{"zero_fps", "--video DIR/a.mp4 --fps 0", "--fps"},
        BadVideo{"negative_fps", "--video DIR/a.mp4 --fps -5", "--fps"},
        BadVideo{"unknown_camera", "--video DIR/a.mp4 --camera nope", "nope"},
        BadVideo{"unwritable", "--video /nonexistent-dir/a.mp4", "cannot write"},
        BadVideo{"bad_size_syntax", "--video DIR/a.mp4 --size big", "expected WIDTHxHEIGHT"},
        BadVideo{"bad_frame_time", "--frame soon DIR/a.png", "--frame soon: expected a time"},
        BadVideo{"frame_beyond_duration", "--frame 5 DIR/a.png",
                 "--frame 5: expected a time within the run, at most 0.2 s"},
        BadVideo{"avi_container", "--video DIR/a.avi",
                 "a.avi: expected a file name "
                 "ending in .mp4, .mkv or .mov"},
        BadVideo{"no_extension", "--video DIR/clip", "expected a file name ending in .mp4"},
        BadVideo{"size_overflow", "--video DIR/a.mp4 --size 99999999999x2",
                 "--size 99999999999x2: expected WIDTHxHEIGHT"},
        BadVideo{"size_trailing", "--video DIR/a.mp4 --size 640x480x2", "--size 640x480x2"},
        BadVideo{"size_too_many_pixels", "--video DIR/a.mp4 --size 16384x16384",
                 "--size 16384x16384: expected at most 7680x4320"},
        BadVideo{"tiny_fps", "--video DIR/a.mp4 --fps 1e-300",
                 "--fps 1e-300: expected a frame rate in [0.01, 1000]"},
        BadVideo{"huge_fps", "--video DIR/a.mp4 --fps 1e400", "--fps 1e400: expected a number"},
        BadVideo{"nan_fps", "--video DIR/a.mp4 --fps nan", "--fps nan: expected a number"},
        BadVideo{"still_on_device", "--frame 0.1 /dev/full", "exists and is not a regular file"},
        BadVideo{"unknown_strip", "--video DIR/a.mp4 --strip speed",
                 "--strip speed: expected error or torque"},
        BadVideo{"strip_without_clip", "--strip error", "needs --video or --frame"}),
    [](const ::testing::TestParamInfo<BadVideo>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace armbench::test_cli_video
