// SPDX-License-Identifier: MIT
// Headless clips: write MP4s and PNGs of synthetic tracks, decode them back with
// libavformat/libavcodec and libpng, and check what a viewer would see.
#include <gtest/gtest.h>
#include "build_info.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}
#include <png.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/atomic_output.h"
#include "core/error.h"
#include "model/arm_model.h"
#include "video/camera.h"
#include "video/clip.h"
#include "video/layout.h"
#include "video/progress.h"
#include "video/render_context.h"

namespace armbench::video::test_video {
namespace {

namespace fs = std::filesystem;

// A 3-link arm over a finite, saturated green floor with nothing else in the scene: the
// background (no skybox) renders black, so "green at the bottom, dark at the top" means upright.
constexpr const char* kTestArm = R"(
<mujoco model="test_arm">
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <camera name="side" pos="0 -2.5 0.6" xyaxes="1 0 0 0 0.2 1"/>
    <geom name="floor" type="plane" size="1.5 1.5 0.1" rgba="0.1 0.8 0.1 1"/>
    <body name="l1" pos="0 0 0.05">
      <joint name="j1" type="hinge" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.4" size="0.05" rgba="0.9 0.3 0.3 1"/>
      <body name="l2" pos="0 0 0.4">
        <joint name="j2" type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.35 0 0" size="0.04" rgba="0.3 0.3 0.9 1"/>
        <body name="l3" pos="0.35 0 0">
          <joint name="j3" type="hinge" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.035" rgba="0.9 0.9 0.3 1"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="j1"/><motor joint="j2"/><motor joint="j3"/>
  </actuator>
</mujoco>)";

constexpr double kFps = 30;
constexpr double kSeconds = 2;

// Every joint moves: q_i = A_i sin(2 pi f_i t + phase_i) with incommensurate frequencies, so the
// arm never stands still. The overlay table shows q and q/2 if `with_table`.
Track SineTrack(const mjModel* m, const std::string& label, double phase, bool with_table) {
  Track track;
  track.model = m;
  track.label = label;
  track.subtitle = "controller test";
  if (with_table) track.columns = {"q [rad]", "q/2"};
  const int frames = static_cast<int>(std::lround(kSeconds * kFps));
  for (int k = 0; k < frames; ++k) {
    Frame f;
    f.t = k / kFps;
    for (int i = 0; i < m->nq; ++i) {
      const double q = (0.6 + 0.2 * i) * std::sin(2 * M_PI * (0.5 + 0.2 * i) * f.t + phase + i);
      f.qpos.push_back(q);
      if (with_table) f.values.insert(f.values.end(), {q, q / 2});
    }
    track.frames.push_back(f);
  }
  return track;
}

class TempDir {
 public:
  TempDir() {
    char pattern[] = "/tmp/armbench_video_XXXXXX";
    path_ = mkdtemp(pattern);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }
  std::vector<std::string> Entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename());
    return names;
  }

 private:
  std::string path_;
};

// An RGB24 image, rows top-down.
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* At(int x, int y) const { return &rgb[(size_t(y) * width + x) * 3]; }
};

struct Video {
  std::string codec;
  int width = 0, height = 0;
  AVPixelFormat pix_fmt = AV_PIX_FMT_NONE;
  double fps = 0;
  std::vector<Image> frames;
};

// Decodes every frame to RGB24 with libavformat/libavcodec/libswscale.
Video Decode(const std::string& path) {
  Video v;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return v;
  avformat_find_stream_info(format, nullptr);
  const int s = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s < 0) {
    avformat_close_input(&format);
    return v;
  }
  const AVCodecParameters* par = format->streams[s]->codecpar;
  v.codec = avcodec_get_name(par->codec_id);
  v.width = par->width;
  v.height = par->height;
  v.pix_fmt = static_cast<AVPixelFormat>(par->format);
  v.fps = av_q2d(format->streams[s]->avg_frame_rate);
  const AVCodec* codec = avcodec_find_decoder(par->codec_id);
  AVCodecContext* decoder = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(decoder, par);
  avcodec_open2(decoder, codec, nullptr);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  auto drain = [&] {
    while (avcodec_receive_frame(decoder, frame) == 0) {
      sws = sws_getCachedContext(
          sws, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format), frame->width,
          frame->height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
      Image image;
      image.width = frame->width;
      image.height = frame->height;
      // swscale's SIMD writes whole blocks of pixels: past a row's end at widths like 200 or 426
      // (into the next row, converted after it, and past the last one: the slack).
      constexpr size_t kSlack = 3 * 64;
      image.rgb.resize(size_t(image.width) * image.height * 3 + kSlack);
      uint8_t* dst[1] = {image.rgb.data()};
      int dst_stride[1] = {3 * image.width};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, dst_stride);
      image.rgb.resize(size_t(image.width) * image.height * 3);
      v.frames.push_back(std::move(image));
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == s) avcodec_send_packet(decoder, packet);
    av_packet_unref(packet);
    drain();
  }
  avcodec_send_packet(decoder, nullptr);
  drain();
  sws_freeContext(sws);
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&decoder);
  avformat_close_input(&format);
  return v;
}

// Reads an 8-bit RGB PNG with libpng (simplified API). Empty image on failure.
Image ReadPng(const std::string& path) {
  Image image;
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) return image;
  EXPECT_EQ(png.format & PNG_FORMAT_FLAG_COLOR, PNG_FORMAT_FLAG_COLOR);
  png.format = PNG_FORMAT_RGB;
  image.width = png.width;
  image.height = png.height;
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) return Image{};
  return image;
}

double Luma(const unsigned char* p) { return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]; }

// Luma variance over the columns [x0, x1) of the image.
double LumaVariance(const Image& im, int x0, int x1) {
  double sum = 0, sum2 = 0, n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = x0; x < x1; ++x) {
      const double l = Luma(im.At(x, y));
      sum += l;
      sum2 += l * l;
      ++n;
    }
  return sum2 / n - (sum / n) * (sum / n);
}
double LumaVariance(const Image& im) { return LumaVariance(im, 0, im.width); }

// Mean |luma difference| over rows [y0, height): below the top-left caption.
double MeanLumaDifference(const Image& a, const Image& b, int y0) {
  double sum = 0, n = 0;
  for (int y = y0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x, ++n) sum += std::fabs(Luma(a.At(x, y)) - Luma(b.At(x, y)));
  return sum / n;
}

// Mean "greenness" G - max(R, B) over rows [y0, y1): large on the test floor, ~0 on the black
// background and on the red/blue/yellow arm.
double Greenness(const Image& im, int y0, int y1) {
  double sum = 0, n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < im.width; ++x, ++n) {
      const unsigned char* p = im.At(x, y);
      sum += p[1] - std::max(p[0], p[2]);
    }
  return sum / n;
}

// Upright: the floor (green) is in the lower half of the scene (above the overlay panel at
// the bottom of the tile), the top rows show more of the grey-blue background. A flipped image
// (rows bottom-up) would put the floor in the upper half. Holds for the free camera looking
// down at -20 to -40 deg (the framing may fill the top rows with floor too, but less of it).
void ExpectUpright(const Image& im) {
  double lower = -1e9;  // the greenest eighth of the rows below the top quarter
  for (int k = 2; k < 8; ++k)
    lower = std::max(lower, Greenness(im, im.height * k / 8, im.height * (k + 1) / 8));
  const double top = Greenness(im, 0, im.height / 8);
  EXPECT_GT(lower, top + 20) << "the floor should be below the background";
}

class VideoTest : public ::testing::Test {
 protected:
  void SetUp() override { arm_ = LoadMjcfString(kTestArm); }
  MjModelPtr arm_;
  TempDir dir_;
};

// A clip of a moving arm decodes as 320x240 yuv420p H.264 at 30 fps with the expected frame
// count, upright (floor below background), changing every frame; no temporary file left.
TEST_F(VideoTest, MovingArmClipIsUprightH264) {
  ClipOptions options;
  options.width = 320;
  options.height = 240;
  options.fps = kFps;
  const std::vector<Track> tracks = {SineTrack(arm_.get(), "sine", 0, /*with_table=*/false)};
  const std::string path = dir_ / "clip.mp4";
  WriteClip(tracks, options, path);
  EXPECT_EQ(dir_.Entries(), std::vector<std::string>{"clip.mp4"});  // no temporary left

  const Video v = Decode(path);
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.width, 320);
  EXPECT_EQ(v.height, 240);
  EXPECT_EQ(v.pix_fmt, AV_PIX_FMT_YUV420P);
  EXPECT_NEAR(v.fps, kFps, 1e-6);
  ASSERT_NEAR(static_cast<double>(v.frames.size()), kSeconds * kFps, 1);
  EXPECT_GT(LumaVariance(v.frames.front()), 100);
  EXPECT_GT(LumaVariance(v.frames.back()), 100);
  ExpectUpright(v.frames.front());
  ExpectUpright(v.frames.back());
  // The arm moves every frame: mean |luma difference| between consecutive frames, below the
  // caption (whose time changes every frame). Measured: smallest 0.18 levels per pixel; the
  // same clip with the arm standing still gives 0.00.
  double smallest = 1e9;
  for (size_t k = 1; k < v.frames.size(); ++k)
    smallest = std::min(smallest, MeanLumaDifference(v.frames[k - 1], v.frames[k], 240 * 3 / 10));
  EXPECT_GT(smallest, 0.05);
  // Rendering used a copy of the model: the caller's offscreen size is untouched.
  EXPECT_EQ(arm_->vis.global.offwidth, 640);
}

// Two tracks side by side: both halves are non-blank and upright in the first and last
// frames, and they show different poses (mean luma difference over 2 levels).
TEST_F(VideoTest, SideBySideShowsEveryTrack) {
  ClipOptions options;
  options.width = 320;
  options.height = 240;
  // Track 2 uses a second copy of the model (its own render context) and has a ghost.
  MjModelPtr other = LoadMjcfString(kTestArm);
  std::vector<Track> tracks = {SineTrack(arm_.get(), "left", 0, true),
                               SineTrack(other.get(), "right", 2.0, true)};
  tracks[1].ghost_qpos = {0.5, -0.5, 0.5};
  const std::string path = dir_ / "pair.mp4";
  WriteClip(tracks, options, path);
  const Video v = Decode(path);
  ASSERT_NEAR(static_cast<double>(v.frames.size()), kSeconds * kFps, 1);
  for (const Image* im : {&v.frames.front(), &v.frames.back()}) {
    EXPECT_GT(LumaVariance(*im, 0, 160), 100) << "left viewport blank";
    EXPECT_GT(LumaVariance(*im, 160, 320), 100) << "right viewport blank";
    ExpectUpright(*im);
  }
  // The two halves show different poses.
  double difference = 0;
  const Image& im = v.frames[v.frames.size() / 2];
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < 160; ++x)
      difference += std::fabs(Luma(im.At(x, y)) - Luma(im.At(x + 160, y)));
  EXPECT_GT(difference / (160.0 * 240), 2);
}

// llvmpipe renders deterministically, and libx264 runs without its AVX-512 code (mp4_encoder.cc),
// so the same recording gives the same bytes whatever ran before it. With AVX-512, 426x240 (and
// 200x150 in a smaller program) gave other bytes after an encoder of another size had run.
TEST_F(VideoTest, SameTracksGiveIdenticalBytes) {
  const std::vector<Track> tracks = {SineTrack(arm_.get(), "same", 0, true)};
  ClipOptions other;
  other.width = 320;
  other.height = 240;
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  for (const auto& [w, h] : {std::pair{200, 150}, std::pair{426, 240}}) {
    ClipOptions options;
    options.width = w;
    options.height = h;
    const std::string a = dir_ / ("a" + std::to_string(w) + ".mp4"),
                      b = dir_ / ("b" + std::to_string(w) + ".mp4");
    WriteClip(tracks, options, a);
    WriteClip(tracks, other, dir_ / "other.mp4");  // an encoder of another size in between
    WriteClip(tracks, options, b);
    EXPECT_GT(bytes(a).size(), 1000u);
    EXPECT_TRUE(bytes(a) == bytes(b)) << w << "x" << h;
    // Every decoded frame has the requested size.
    const Video v = Decode(a);
    EXPECT_EQ(v.width, w);
    EXPECT_EQ(v.height, h);
    ASSERT_FALSE(v.frames.empty());
    EXPECT_EQ(v.frames[0].width, w);
    EXPECT_EQ(v.frames[0].height, h);
  }
}

// A still is a 256x192 PNG as requested, not blank and upright, and the only file written.
TEST_F(VideoTest, StillIsUprightPngOfSize) {
  ClipOptions options;
  options.width = 256;
  options.height = 192;
  const std::vector<Track> tracks = {SineTrack(arm_.get(), "still", 0, true)};
  const std::string path = dir_ / "still.png";
  WriteStill(tracks, options, 1.0, path);
  EXPECT_EQ(dir_.Entries(), std::vector<std::string>{"still.png"});
  const Image im = ReadPng(path);
  ASSERT_EQ(im.width, 256);
  ASSERT_EQ(im.height, 192);
  EXPECT_GT(LumaVariance(im), 100);
  ExpectUpright(im);
}

// A still through the model's named camera ("side") renders at the requested size, not blank.
TEST_F(VideoTest, NamedCameraRenders) {
  ClipOptions options;
  options.width = 160;
  options.height = 120;
  options.camera = "side";
  const std::vector<Track> tracks = {SineTrack(arm_.get(), "side", 0, false)};
  WriteStill(tracks, options, 0.5, dir_ / "side.png");
  const Image im = ReadPng(dir_ / "side.png");
  ASSERT_EQ(im.width, 160);
  EXPECT_GT(LumaVariance(im), 100);
}

// A 15-frame ER3 clip with a value table through its front camera decodes as 640x480 with 15
// frames, not blank.
TEST_F(VideoTest, Er3ClipWithTableAndFrontCamera) {
  const std::string er3 = std::string(ARMBENCH_SOURCE_DIR) + "/models/er3.xml";
  if (!fs::exists(er3)) GTEST_SKIP() << er3 << " not present";
  MjModelPtr m = LoadMjcf(er3, "test");
  ClipOptions options;  // 640x480 at 30 fps
  options.camera = mj_name2id(m.get(), mjOBJ_CAMERA, "front") >= 0 ? "front" : "";
  Track track;
  track.model = m.get();
  track.label = "er3";
  track.columns = {"e [rad]", "tau"};
  for (int k = 0; k < 15; ++k) {
    Frame f;
    f.t = k / 30.0;
    for (int i = 0; i < m->nq; ++i) {
      f.qpos.push_back(0.5 * std::sin(2 * M_PI * f.t + i));
      f.values.insert(f.values.end(), {0.01 * i, -10.0 * i});
    }
    track.frames.push_back(f);
  }
  WriteClip({track}, options, dir_ / "er3.mp4");
  const Video v = Decode(dir_ / "er3.mp4");
  EXPECT_EQ(v.width, 640);
  EXPECT_EQ(v.height, 480);
  ASSERT_EQ(v.frames.size(), 15u);
  EXPECT_GT(LumaVariance(v.frames.front()), 100);
}

// Runs f, expects an InputError whose message contains every needle, and no file in dir.
template <class F>
void ExpectInputError(F f, const std::vector<std::string>& needles, const TempDir& dir) {
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    for (const std::string& needle : needles)
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
          << "'" << e.what() << "' lacks '" << needle << "'";
  }
  EXPECT_TRUE(dir.Entries().empty()) << "left " << dir.Entries().front();
}

// An odd size, a bad frame rate, an unknown camera or a size above the GL limit is an
// InputError saying what was expected and what was got, and no file is left.
TEST_F(VideoTest, BadOptionsLeaveNoFile) {
  const std::vector<Track> tracks = {SineTrack(arm_.get(), "bad", 0, false)};
  const std::string path = dir_ / "bad.mp4";
  ClipOptions odd;
  odd.width = 641;
  ExpectInputError([&] { WriteClip(tracks, odd, path); },
                   {"expected even width and height (H.264 yuv420p), got 641x480"}, dir_);
  ExpectInputError([&] { WriteStill(tracks, odd, 0, dir_ / "bad.png"); }, {"641x480"}, dir_);
  for (double fps : {0.0, -30.0, std::nan("")}) {
    ClipOptions bad_fps;
    bad_fps.fps = fps;
    ExpectInputError([&] { WriteClip(tracks, bad_fps, path); },
                     {"expected a frame rate in [0.01, 1000]"}, dir_);
  }
  ClipOptions camera;
  camera.camera = "nope";
  ExpectInputError([&] { WriteClip(tracks, camera, path); },
                   {"camera 'nope' not found in model 'test_arm'; valid cameras: side"}, dir_);
  ClipOptions huge;
  huge.width = 40000;
  ExpectInputError([&] { WriteClip(tracks, huge, path); },
                   {"expected a size of at most", "GL_MAX_RENDERBUFFER_SIZE", "got 40000x480"},
                   dir_);
  // The origin prefixes ValidateClipOptions' messages.
  ExpectInputError([&] { ValidateClipOptions(odd, {arm_.get()}, "--video"); },
                   {"--video: expected even width"}, dir_);
}

// A missing or unwritable directory or a directory as the output is an InputError naming the
// path, raised before rendering, and nothing is left behind.
TEST_F(VideoTest, UnwritableOutputFailsFirst) {
  const std::vector<Track> tracks = {SineTrack(arm_.get(), "bad", 0, false)};
  const std::string missing_dir = dir_ / "no/such/dir/clip.mp4";
  ExpectInputError([&] { WriteClip(tracks, ClipOptions{}, missing_dir); },
                   {missing_dir + ": cannot write: No such file or directory"}, dir_);
  ExpectInputError([&] { WriteClip(tracks, ClipOptions{}, "/proc/x/y.mp4"); },
                   {"/proc/x/y.mp4: cannot write:"}, dir_);
  fs::create_directory(dir_ / "sub");
  try {
    WriteStill(tracks, ClipOptions{}, 0, dir_ / "sub");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(dir_.Entries(), std::vector<std::string>{"sub"});
  EXPECT_TRUE(fs::is_empty(dir_ / "sub"));
}

// The temporary is <path>.tmp-<pid>-... with <path>'s extension; destroyed without Commit it
// leaves nothing, committed it becomes <path> with the content.
TEST(AtomicOutput, RemovesTemporaryUnlessCommitted) {
  TempDir dir;
  const std::string path = dir / "out.bin";
  {
    AtomicOutput output(path);
    const std::string prefix = path + ".tmp-" + std::to_string(getpid()) + "-";
    EXPECT_EQ(output.temp_path().rfind(prefix, 0), 0u) << output.temp_path();
    EXPECT_EQ(fs::path(output.temp_path()).filename(), "out.bin");  // same extension
    EXPECT_TRUE(fs::is_directory(fs::path(output.temp_path()).parent_path()));
    EXPECT_FALSE(fs::exists(path));
  }  // a failure: destroyed without Commit
  EXPECT_TRUE(dir.Entries().empty());
  {
    AtomicOutput output(path);
    std::FILE* f = std::fopen(output.temp_path().c_str(), "w");
    std::fputs("new", f);
    std::fclose(f);
    output.Commit();
  }
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"out.bin"});
  EXPECT_EQ(fs::file_size(path), 3u);
}

// kBesidePath: the temporary is a file in <path>'s own directory (relative paths inside it
// resolve as at <path>), removed unless committed; committed, it is <path> with the content.
TEST(AtomicOutput, BesidePathTemporaryIsASibling) {
  TempDir dir;
  const std::string path = dir / "model.xml";
  {
    AtomicOutput output(path, AtomicOutput::Temporary::kBesidePath);
    EXPECT_EQ(fs::path(output.temp_path()).parent_path(), fs::path(path).parent_path());
    EXPECT_TRUE(fs::is_regular_file(output.temp_path()));
    output.Write("<mujoco/>");
  }  // a failure: destroyed without Commit
  EXPECT_TRUE(dir.Entries().empty());
  {
    AtomicOutput output(path, AtomicOutput::Temporary::kBesidePath);
    output.Write("<mujoco/>");
    output.Commit();
  }
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"model.xml"});
  EXPECT_EQ(fs::file_size(path), 9u);
}

// TileViewports: 2 tracks side by side, 4 in a 2x2 grid with track 0 top-left, 5 as 3 over a
// centred 2, no empty tile and no overlap.
TEST(Layout, TilesTheFrame) {
  auto two = TileViewports(2, 640, 480);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ((std::vector<int>{two[0].left, two[0].bottom, two[0].width, two[0].height}),
            (std::vector<int>{0, 0, 320, 480}));
  EXPECT_EQ((std::vector<int>{two[1].left, two[1].bottom, two[1].width, two[1].height}),
            (std::vector<int>{320, 0, 320, 480}));
  // 4 tracks: 2x2 grid, track 0 top-left (OpenGL y points up: bottom = 240).
  auto four = TileViewports(4, 640, 480);
  EXPECT_EQ((std::vector<int>{four[0].left, four[0].bottom}), (std::vector<int>{0, 240}));
  EXPECT_EQ((std::vector<int>{four[3].left, four[3].bottom}), (std::vector<int>{320, 0}));
  // 5 tracks: 3 over 2 in a 100x50 frame, widths 33/33/34, the bottom row centred, no empty
  // tile and no overlap.
  auto five = TileViewports(5, 100, 50);
  ASSERT_EQ(five.size(), 5u);
  EXPECT_EQ(five[2].width, 34);
  EXPECT_EQ(five[3].bottom, 0);
  EXPECT_EQ(five[3].left, 16);                  // (3 - 2) * 100 / 6
  EXPECT_EQ(five[4].left + five[4].width, 82);  // 16 + 2 * 100 / 3
  EXPECT_EQ(five[3].left + five[3].width, five[4].left);
}

// A clip's shadow map keeps a single 640x480 tile's texels per pixel of a tile: smaller tiles
// (five in a 640x480 clip are 213x240) get a smaller map, larger ones no larger than 1024.
TEST(RenderContext, ShadowMapFollowsTheTileSize) {
  EXPECT_EQ(FastShadowSize(640), kFastShadowSize);
  EXPECT_EQ(FastShadowSize(1280), kFastShadowSize);
  EXPECT_EQ(FastShadowSize(480), 1024);  // two or three tiles side by side
  EXPECT_EQ(FastShadowSize(240), 512);   // five tiles
  EXPECT_EQ(FastShadowSize(150), 256);
  for (int side : {100, 213, 240, 333, 480, 640})
    EXPECT_GE(FastShadowSize(side), kShadowTexelsPerPixel * side) << side;
}

// FramingCamera fits a cube's corners to kFramingFill of a 90 deg view (distance 1 + 1 / fill,
// looking at the centre, to 1e-12) or 1 + 2 / fill in a half-width viewport, stays centred on
// a shifted cube and backs off for an added ball.
TEST(Camera, FramingDistanceFitsTheBoxCorners) {
  // Corners of a cube of half-side 1 at the origin seen head-on (azimuth 0, elevation 0) with a
  // 90 deg field of view, filled to kFramingFill: the near corners (depth D - 1) need
  // 1 <= kFramingFill (D - 1), so D = 1 + 1 / kFramingFill, looking at the centre.
  std::vector<Sphere> corners;
  for (int c = 0; c < 8; ++c)
    corners.push_back(Sphere{{c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0}, 0});
  const mjvCamera cam = FramingCamera(corners, 90, 1, 0, 0);
  EXPECT_EQ(cam.type, mjCAMERA_FREE);
  EXPECT_NEAR(cam.distance, 1 + 1 / kFramingFill, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(cam.lookat[i], 0, 1e-12);
  // A viewport half as wide: horizontal tan halves, D = 1 + 1 / (kFramingFill / 2).
  EXPECT_NEAR(FramingCamera(corners, 90, 0.5, 0, 0).distance, 1 + 2 / kFramingFill, 1e-12);
  // Shifted by 3 m sideways and with a ball of radius 0.5 added on top: still centred sideways,
  // and the camera moves back so the ball fits.
  for (auto& c : corners) c.centre[1] += 3;
  const mjvCamera shifted = FramingCamera(corners, 90, 1, 0, 0);
  EXPECT_NEAR(shifted.lookat[1], 3, 1e-12);
  corners.push_back(Sphere{{0, 3, 2}, 0.5});
  EXPECT_GT(FramingCamera(corners, 90, 1, 0, 0).distance, shifted.distance);
}

// The progress line at 30 of 60 frames after 1 s shows the bar half full, 50 %, the counts,
// 30.0 fps and an ETA of 0:01.
TEST(Progress, LineShowsPercentCountsAndEta) {
  const std::string line = ProgressBar::Line("clip.mp4", 30, 60, 1.0);
  EXPECT_NE(line.find("clip.mp4 [##########..........]"), std::string::npos) << line;
  EXPECT_NE(line.find(" 50%  30/60 frames  30.0 fps  ETA 0:01"), std::string::npos) << line;
}

}  // namespace
}  // namespace armbench::video::test_video
