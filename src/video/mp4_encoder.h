// SPDX-License-Identifier: MIT
// H.264 (yuv420p) in MP4, Matroska or QuickTime (chosen by the file's extension: .mp4, .mkv,
// .mov) with libavformat/libavcodec/libswscale; no external ffmpeg program.
// Encoder: libx264 if this libavcodec has it, else libopenh264 (see mp4_encoder.cc for why).
#pragma once

#include <memory>
#include <string>

namespace armbench::video {

class Mp4Encoder {
 public:
  // Opens `path` (its container from its extension, see ContainerForPath) for width x height
  // frames (even) at fps frames per second: time base 1/fps, frame k has pts k. Throws
  // WriteFailed when the file cannot be written (disk full), std::runtime_error otherwise.
  Mp4Encoder(const std::string& path, int width, int height, double fps);
  ~Mp4Encoder();  // without Finish(): frees everything, the file is left incomplete
  Mp4Encoder(const Mp4Encoder&) = delete;
  Mp4Encoder& operator=(const Mp4Encoder&) = delete;

  // Encodes one RGB24 frame of width x height, tightly packed; bottom_up: rows as OpenGL
  // returns them (the flip is folded into the colour conversion). Throws std::runtime_error.
  void Encode(const unsigned char* rgb, bool bottom_up);
  // Drains the encoder, writes the MP4 trailer and closes the file.
  void Finish();

  const char* encoder_name() const;  // "libx264" or "libopenh264"
  int frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// libavformat's muxer for the extension of `path` (case-insensitive): "mp4" (.mp4), "matroska"
// (.mkv), "mov" (.mov); "" for any other extension.
std::string ContainerForPath(const std::string& path);

// Name of the H.264 encoder Mp4Encoder will use, or "" if this libavcodec has none.
std::string H264EncoderName();

}  // namespace armbench::video
