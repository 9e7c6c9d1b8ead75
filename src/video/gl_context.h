// SPDX-License-Identifier: MIT
// The process's offscreen OpenGL: one OSMesa (software, llvmpipe) context made current on the
// calling thread. MuJoCo renders into its own framebuffer object (mjFB_OFFSCREEN), so the
// OSMesa drawable itself is only a small buffer that is never read.
#pragma once

#include <memory>
#include <string>

namespace armbench::video {

// Largest frame the GL stack can render and read back.
struct GlLimits {
  int max_width = 0;   // min(GL_MAX_RENDERBUFFER_SIZE, GL_MAX_VIEWPORT_DIMS[0], OSMESA_MAX_WIDTH)
  int max_height = 0;  // min(GL_MAX_RENDERBUFFER_SIZE, GL_MAX_VIEWPORT_DIMS[1], OSMESA_MAX_HEIGHT)
  int max_renderbuffer = 0;
  int max_viewport[2] = {0, 0};
  int osmesa_max[2] = {0, 0};
  std::string renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

  // "16384x16384 (GL_MAX_RENDERBUFFER_SIZE 16384, GL_MAX_VIEWPORT_DIMS 16384x16384,
  // OSMESA_MAX_WIDTH/HEIGHT 16384x16384)"
  std::string Describe() const;
};

// RAII owner of an OSMesa RGBA context (depth 24, stencil 8) current on this thread. Throws
// std::runtime_error if OSMesa cannot create it, or if the process also has a GLX or EGL
// loader (MuJoCo 2.2's GL loader would pick that one instead of OSMesa; see gl_context.cc).
class OsMesaContext {
 public:
  OsMesaContext();
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Makes this context current on the calling thread again (after another context was).
  void MakeCurrent();
  // Queries the limits of this (current) context.
  GlLimits QueryLimits() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Limits of the GL context current on this thread.
GlLimits QueryCurrentLimits();

// Limits of this machine's OSMesa, queried once per process with a temporary context (so that
// options can be validated before a run, without keeping a context alive).
const GlLimits& MachineGlLimits();

}  // namespace armbench::video
