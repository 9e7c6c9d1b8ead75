// SPDX-License-Identifier: MIT
#include "video/render_context.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/mujoco_hooks.h"

namespace armbench::video {

namespace {

void ReduceQuality(mjModel* m, int shadow_size) {
  m->vis.quality.offsamples = 0;
  // A reflective floor costs mjr_render a second, mirrored scene pass (the shipped floors'
  // reflectance of 0.05 shows the arm at a twentieth of its brightness).
  for (int i = 0; i < m->nmat; ++i) m->mat_reflectance[i] = 0;
  m->vis.quality.numstacks = std::min(m->vis.quality.numstacks, kFastStacks);
  m->vis.quality.shadowsize = std::min(m->vis.quality.shadowsize, shadow_size);
  bool shadow_kept = false;
  for (int i = 0; i < m->nlight; ++i) {
    if (!m->light_castshadow[i]) continue;
    if (shadow_kept) m->light_castshadow[i] = 0;
    shadow_kept = true;
  }
}

}  // namespace

ModelRenderContext::ModelRenderContext(const mjModel* model, int width, int height, int fontscale,
                                       RenderQuality quality, int fast_shadow_size,
                                       bool draws_shadows)
    : source_(model) {
  InstallMujocoHooks();
  copy_.reset(mj_copyModel(nullptr, model));
  if (!copy_) throw std::runtime_error("headless rendering: cannot copy the model");
  copy_->vis.global.offwidth = width;
  copy_->vis.global.offheight = height;
  if (quality == RenderQuality::kFast) ReduceQuality(copy_.get(), fast_shadow_size);
  if (!draws_shadows)
    copy_->vis.quality.shadowsize = std::min(copy_->vis.quality.shadowsize, kUnusedShadowSize);
  mjr_defaultContext(&con_);
  try {
    mjr_makeContext(copy_.get(), &con_, fontscale);
    mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  } catch (const MuJoCoError& e) {
    mjr_freeContext(&con_);
    throw std::runtime_error(std::string("headless rendering: ") + e.what());
  }
  if (con_.currentBuffer != mjFB_OFFSCREEN || con_.offWidth != width || con_.offHeight != height) {
    mjr_freeContext(&con_);
    throw std::runtime_error("headless rendering: cannot make a " + std::to_string(width) + "x" +
                             std::to_string(height) + " offscreen framebuffer");
  }
}

ModelRenderContext::~ModelRenderContext() { mjr_freeContext(&con_); }

void ModelRenderContext::Select() { mjr_setBuffer(mjFB_OFFSCREEN, &con_); }

void ModelRenderContext::SetFontScale(int fontscale) {
  if (con_.fontScale != fontscale) mjr_changeFont(fontscale, &con_);
}

int FastShadowSize(int tile_side) {
  int size = 1;
  while (size < kFastShadowSize && size < kShadowTexelsPerPixel * tile_side) size *= 2;
  return size;
}

int FontScaleForHeight(int height) {
  if (height < 800) return mjFONTSCALE_100;
  if (height < 1400) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

int SmallerFontScale(int fontscale) { return fontscale > mjFONTSCALE_50 ? fontscale - 50 : 0; }

}  // namespace armbench::video
