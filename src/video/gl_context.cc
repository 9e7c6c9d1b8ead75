// SPDX-License-Identifier: MIT
#include "video/gl_context.h"

// OSMesa declares the GL entry points; include it before anything else that could pull GL in.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <vector>

#ifndef GL_MAX_RENDERBUFFER_SIZE
#define GL_MAX_RENDERBUFFER_SIZE 0x84E8
#endif

namespace armbench::video {
namespace {

// The OSMesa drawable is never rendered to (MuJoCo draws into its own FBO); it only has to
// exist for OSMesaMakeCurrent.
constexpr int kDrawableSize = 16;

// MuJoCo 2.2.2's GL loader (glad, src/render/glad/glad.c) resolves GL functions through the
// first of glXGetProcAddressARB, eglGetProcAddress, OSMesaGetProcAddress that it finds already
// loaded in the process (dlsym(RTLD_DEFAULT, ...), verified with LD_DEBUG=bindings); only if none
// is loaded does it dlopen libGLX/libGL/libEGL/libOSMesa itself. With libOSMesa linked and no
// libGL/libEGL in the process it therefore uses OSMesa's entry points, which is what renders
// into our context. If a GLX or EGL loader is also present, MuJoCo would bind GL calls to it and
// draw nothing into the OSMesa context, so refuse early with a clear message.
void CheckNoCompetingGlLoader() {
  for (const char* symbol : {"glXGetProcAddressARB", "eglGetProcAddress"}) {
    if (dlsym(RTLD_DEFAULT, symbol) != nullptr)
      throw std::runtime_error(
          std::string("headless rendering: ") + symbol +
          " is loaded in this process (libGL/libEGL linked); MuJoCo's GL loader would use it "
          "instead of OSMesa. Link armbench against libOSMesa only.");
  }
}

}  // namespace

std::string GlLimits::Describe() const {
  return std::to_string(max_width) + "x" + std::to_string(max_height) +
         " (GL_MAX_RENDERBUFFER_SIZE " + std::to_string(max_renderbuffer) +
         ", GL_MAX_VIEWPORT_DIMS " + std::to_string(max_viewport[0]) + "x" +
         std::to_string(max_viewport[1]) + ", OSMESA_MAX_WIDTH/HEIGHT " +
         std::to_string(osmesa_max[0]) + "x" + std::to_string(osmesa_max[1]) + ")";
}

struct OsMesaContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> drawable =
      std::vector<unsigned char>(kDrawableSize * kDrawableSize * 4);
};

OsMesaContext::OsMesaContext() : impl_(std::make_unique<Impl>()) {
  CheckNoCompetingGlLoader();
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->context)
    throw std::runtime_error("headless rendering: OSMesaCreateContextExt failed");
  try {
    MakeCurrent();
  } catch (...) {
    OSMesaDestroyContext(impl_->context);
    throw;
  }
}

OsMesaContext::~OsMesaContext() {
  if (OSMesaGetCurrentContext() == impl_->context) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(impl_->context);
}

void OsMesaContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->drawable.data(), GL_UNSIGNED_BYTE, kDrawableSize,
                         kDrawableSize))
    throw std::runtime_error("headless rendering: OSMesaMakeCurrent failed");
}

GlLimits OsMesaContext::QueryLimits() const { return QueryCurrentLimits(); }

GlLimits QueryCurrentLimits() {
  GlLimits limits;
  GLint renderbuffer = 0;
  GLint viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &limits.osmesa_max[0]);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &limits.osmesa_max[1]);
  limits.max_renderbuffer = renderbuffer;
  limits.max_viewport[0] = viewport[0];
  limits.max_viewport[1] = viewport[1];
  auto smallest = [](int a, int b, int c) { return std::min(a, std::min(b, c)); };
  limits.max_width = smallest(renderbuffer, viewport[0], limits.osmesa_max[0]);
  limits.max_height = smallest(renderbuffer, viewport[1], limits.osmesa_max[1]);
  const GLubyte* renderer = glGetString(GL_RENDERER);
  limits.renderer = renderer ? reinterpret_cast<const char*>(renderer) : "";
  return limits;
}

const GlLimits& MachineGlLimits() {
  static GlLimits limits;
  static std::once_flag once;
  std::call_once(once, [] {
    if (OSMesaGetCurrentContext() != nullptr) {
      // A context is already current on this thread: query it rather than replacing it.
      limits = QueryCurrentLimits();
    } else {
      OsMesaContext context;
      limits = context.QueryLimits();
    }
  });
  return limits;
}

}  // namespace armbench::video
