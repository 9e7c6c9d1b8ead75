// SPDX-License-Identifier: MIT
// One colour per built-in observer and controller, used by every figure, the report page and the
// clips' overlays (through figures::ColourOf), so a reader learns it once. Kept beside the
// plugins, not in figures/, so that figures/ names no plugin. Okabe-Ito colours (distinguishable
// with the common colour-vision deficiencies); the truth is black, joints within one run are
// neutral (figures/palette.h). Okabe-Ito has seven colours besides black and there are nine ids,
// so the two families share hues: every observer differs from every other observer, every
// controller from every other controller (test_figures checks both), and no figure, page or
// clip shows observers' and controllers' colours together. Observers: orange, blue, reddish
// purple (no blue-green next to the blue: at 1 px the two read as one blue).
#pragma once

namespace armbench {

struct PluginColour {
  const char* id;   // observer kind/id or controller kind
  const char* hex;  // "#rrggbb" for gnuplot and HTML
  float r, g, b;    // 0..1 for OpenGL overlays
};

inline constexpr PluginColour kPluginColours[] = {
    // observers
    {"linear", "#E69F00", 0.902f, 0.624f, 0.000f},
    {"stsmo", "#0072B2", 0.000f, 0.447f, 0.698f},
    {"momentum", "#CC79A7", 0.800f, 0.475f, 0.655f},
    // controllers
    {"sofpd_s", "#0072B2", 0.000f, 0.447f, 0.698f},
    {"lopd_s", "#D55E00", 0.835f, 0.369f, 0.000f},
    {"sopd", "#E69F00", 0.902f, 0.624f, 0.000f},
    {"sopd_s", "#009E73", 0.000f, 0.620f, 0.451f},
    {"sofpd", "#CC79A7", 0.800f, 0.475f, 0.655f},
    {"pd_gravity", "#56B4E9", 0.337f, 0.706f, 0.914f},
};

}  // namespace armbench
