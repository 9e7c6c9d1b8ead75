// SPDX-License-Identifier: MIT
#include "video/mp4_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/cpu.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cctype>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "core/error.h"

namespace armbench::video {
namespace {

// Encoder preference. libx264 (GPL-2.0+) gives the best quality per bit and is fast with the
// "veryfast" preset; libopenh264 (BSD-2-Clause) is the fallback for an FFmpeg built without it.
// Licence: Debian 12's libavcodec is itself built with --enable-gpl (avcodec_license() says
// "GPL version 2 or later") and links libx264, so a distributed armbench binary linked against
// it is GPL-2.0+ whichever encoder is chosen; an LGPL FFmpeg with libopenh264 would avoid that.
constexpr const char* kEncoderPreference[] = {"libx264", "libopenh264"};

// libx264 settings: constant quality 20 (clean edges on rendered lines and text at 640x480,
// ~0.5-2 Mbit/s for these scenes) with a preset that encodes several hundred 640x480 frames/s.
constexpr const char* kX264Preset = "veryfast";
constexpr const char* kX264Crf = "20";
// libopenh264 has no constant-quality mode: bits per pixel per frame for its bitrate.
constexpr double kOpenH264BitsPerPixel = 0.12;
// A keyframe every 2 s keeps seeking in players responsive.
constexpr double kKeyframeInterval = 2.0;
// libx264's AVX-512 code (Debian 12, x264 0.164) makes its output depend on what ran before in
// the process: at 200x150 and 426x240 (a side not a multiple of 16) a clip encoded after an
// encoder of another size had other bytes (every frame, same input; also with one thread,
// deterministic=1 and padding to whole macroblocks; never with its assembly off or limited to
// AVX2: measured, tests/video/test_video.cc SameTracksGiveIdenticalBytes). On a CPU with AVX-512 the
// encoder is told to use up to AVX2 (every AVX-512 CPU has AVX2, BMI2 and FMA3; Cache64 keeps
// the cache-line tuning auto-detection would set); elsewhere it detects the CPU itself.
constexpr const char* kX264AsmWithoutAvx512 = "asm=AVX2,Cache64";

std::string AvError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = "";
  av_strerror(code, buf, sizeof(buf));
  return buf;
}

const AVCodec* FindH264Encoder() {
  for (const char* name : kEncoderPreference)
    if (const AVCodec* codec = avcodec_find_encoder_by_name(name)) return codec;
  return nullptr;
}

// FFmpeg's and libx264's info lines ("using cpu capabilities", stats) would clutter stderr.
void QuietFfmpegLog() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_level(AV_LOG_ERROR); });
}

}  // namespace

std::string ContainerForPath(const std::string& path) {
  const size_t dot = path.find_last_of("./");
  if (dot == std::string::npos || path[dot] != '.') return "";
  std::string ext = path.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == "mp4") return "mp4";
  if (ext == "mkv") return "matroska";
  if (ext == "mov") return "mov";
  return "";
}

std::string H264EncoderName() {
  const AVCodec* codec = FindH264Encoder();
  return codec ? codec->name : "";
}

struct Mp4Encoder::Impl {
  std::string path;
  int width = 0, height = 0;
  const AVCodec* codec = nullptr;
  AVFormatContext* format = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  bool header_written = false;
  bool finished = false;
  int64_t next_pts = 0;

  ~Impl() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&encoder);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  [[noreturn]] void Fail(const std::string& what, int code) const {
    throw std::runtime_error(path + ": " + what + ": " + AvError(code));
  }
  // A failure to write the file (disk full, I/O error): the run failed, exit 3.
  [[noreturn]] void FailWrite(const std::string& what, int code) const {
    throw WriteFailed(path + ": cannot write: " + what + ": " + AvError(code));
  }

  // Moves every packet the encoder has ready into the file.
  void WritePackets() {
    for (;;) {
      int rc = avcodec_receive_packet(encoder, packet);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      if (rc < 0) Fail("encoding", rc);
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_interleaved_write_frame(format, packet);  // takes the packet's reference
      if (rc < 0) FailWrite("writing", rc);
    }
  }
};

Mp4Encoder::Mp4Encoder(const std::string& path, int width, int height, double fps)
    : impl_(std::make_unique<Impl>()) {
  QuietFfmpegLog();
  Impl& I = *impl_;
  I.path = path;
  I.width = width;
  I.height = height;
  I.codec = FindH264Encoder();
  if (!I.codec)
    throw std::runtime_error(path +
                             ": this FFmpeg (libavcodec) has no H.264 encoder "
                             "(libx264 or libopenh264)");

  const std::string container = ContainerForPath(path);
  if (container.empty())
    throw std::runtime_error(path + ": expected a .mp4, .mkv or .mov file name");
  int rc = avformat_alloc_output_context2(&I.format, nullptr, container.c_str(), path.c_str());
  if (rc < 0 || !I.format) I.Fail("cannot set up the " + container + " muxer", rc);
  I.encoder = avcodec_alloc_context3(I.codec);
  if (!I.encoder) throw std::runtime_error(path + ": cannot allocate the H.264 encoder");

  const AVRational rate = av_d2q(fps, 1 << 16);  // 30 -> 30/1, 29.97 -> 2997/100
  AVCodecContext* e = I.encoder;
  e->width = width;
  e->height = height;
  e->pix_fmt = AV_PIX_FMT_YUV420P;
  e->framerate = rate;
  e->time_base = av_inv_q(rate);
  e->sample_aspect_ratio = AVRational{1, 1};
  e->gop_size = std::max(1, static_cast<int>(std::lround(kKeyframeInterval * fps)));
  e->thread_count = 0;  // encoder's choice (all cores)
  // The colour conversion below is swscale's default BT.601 limited range; label it so.
  e->colorspace = AVCOL_SPC_SMPTE170M;
  e->color_primaries = AVCOL_PRI_SMPTE170M;
  e->color_trc = AVCOL_TRC_SMPTE170M;
  e->color_range = AVCOL_RANGE_MPEG;
  if (std::string(I.codec->name) == "libx264") {
    av_opt_set(e->priv_data, "preset", kX264Preset, 0);
    av_opt_set(e->priv_data, "crf", kX264Crf, 0);
    if (av_get_cpu_flags() & AV_CPU_FLAG_AVX512)
      av_opt_set(e->priv_data, "x264-params", kX264AsmWithoutAvx512, 0);
  } else {
    e->bit_rate = static_cast<int64_t>(kOpenH264BitsPerPixel * width * height * fps);
    e->max_b_frames = 0;
  }
  if (I.format->oformat->flags & AVFMT_GLOBALHEADER) e->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  rc = avcodec_open2(e, I.codec, nullptr);
  if (rc < 0) I.Fail(std::string("cannot open the ") + I.codec->name + " encoder", rc);

  I.stream = avformat_new_stream(I.format, nullptr);
  if (!I.stream) throw std::runtime_error(path + ": cannot add a video stream");
  I.stream->time_base = e->time_base;
  I.stream->avg_frame_rate = rate;
  rc = avcodec_parameters_from_context(I.stream->codecpar, e);
  if (rc < 0) I.Fail("cannot set stream parameters", rc);

  rc = avio_open(&I.format->pb, path.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) I.FailWrite("cannot open", rc);
  AVDictionary* muxer_options = nullptr;
  // MP4/MOV: moov atom first, players can start before the whole file is read (rewrites the
  // file once). Matroska has its index up front anyway.
  if (container != "matroska") av_dict_set(&muxer_options, "movflags", "+faststart", 0);
  rc = avformat_write_header(I.format, &muxer_options);
  av_dict_free(&muxer_options);
  if (rc < 0) I.FailWrite("cannot write the header", rc);
  I.header_written = true;

  I.frame = av_frame_alloc();
  I.packet = av_packet_alloc();
  if (!I.frame || !I.packet) throw std::runtime_error(path + ": out of memory");
  I.frame->format = AV_PIX_FMT_YUV420P;
  I.frame->width = width;
  I.frame->height = height;
  rc = av_frame_get_buffer(I.frame, 0);
  if (rc < 0) I.Fail("cannot allocate a frame", rc);
  I.sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P,
                         SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!I.sws) throw std::runtime_error(path + ": cannot set up the RGB -> YUV conversion");
}

Mp4Encoder::~Mp4Encoder() = default;

void Mp4Encoder::Encode(const unsigned char* rgb, bool bottom_up) {
  Impl& I = *impl_;
  int rc = av_frame_make_writable(I.frame);  // the encoder may still reference the last one
  if (rc < 0) I.Fail("cannot reuse the frame", rc);
  const int stride = 3 * I.width;
  // A bottom-up image is read top-down by starting at its last row with a negative stride.
  const uint8_t* src[1] = {bottom_up ? rgb + static_cast<size_t>(I.height - 1) * stride : rgb};
  const int src_stride[1] = {bottom_up ? -stride : stride};
  sws_scale(I.sws, src, src_stride, 0, I.height, I.frame->data, I.frame->linesize);
  I.frame->pts = I.next_pts++;
  rc = avcodec_send_frame(I.encoder, I.frame);
  if (rc < 0) I.Fail("encoding", rc);
  I.WritePackets();
}

void Mp4Encoder::Finish() {
  Impl& I = *impl_;
  if (I.finished) return;
  int rc = avcodec_send_frame(I.encoder, nullptr);  // flush
  if (rc < 0) I.Fail("encoding", rc);
  I.WritePackets();
  rc = av_write_trailer(I.format);
  if (rc < 0) I.FailWrite("cannot write the trailer", rc);
  rc = avio_closep(&I.format->pb);
  if (rc < 0) I.FailWrite("cannot close", rc);
  I.finished = true;
}

const char* Mp4Encoder::encoder_name() const { return impl_->codec->name; }
int Mp4Encoder::frames() const { return static_cast<int>(impl_->next_pts); }

}  // namespace armbench::video
