// SPDX-License-Identifier: MIT
// The colours of figures, the report page and the clips' overlays: each observer's and
// controller's own (plugins/plugin_colours.h), the signals that are not one (the truth is
// black), a run's joints (neutral), limits and the clip's furniture.
#pragma once

#include <cstring>
#include <string>

#include "plugins/plugin_colours.h"

namespace armbench::figures {

struct Colour {
  const char* hex;  // "#rrggbb" for gnuplot and HTML
  float r, g, b;    // 0..1 for OpenGL overlays
};

struct NamedColour {
  const char* id;
  Colour colour;
};

// Signals that are not an observer or controller.
inline constexpr NamedColour kSignalColours[] = {
    {"truth", {"#000000", 0.0f, 0.0f, 0.0f}},
    {"fd_raw", {"#9A9A9A", 0.604f, 0.604f, 0.604f}},
    {"fd_filtered", {"#D55E00", 0.835f, 0.369f, 0.000f}},  // beside two observers only (Fig. 4)
};

// Lines of one run's joints (position/sync errors, torques of joint 1..n).
inline constexpr Colour kJointColours[] = {{"#000000", 0, 0, 0},
                                           {"#D55E00", 0.835f, 0.369f, 0.0f},
                                           {"#56B4E9", 0.337f, 0.706f, 0.914f},
                                           {"#009E73", 0.0f, 0.62f, 0.451f},
                                           {"#CC79A7", 0.8f, 0.475f, 0.655f},
                                           {"#E69F00", 0.902f, 0.624f, 0.0f}};

// Limits drawn into torque plots (tau_max) and the a-priori bound of eq. (22).
inline constexpr Colour kLimitColour = {"#C00000", 0.75f, 0.0f, 0.0f};
inline constexpr Colour kBoundColour = {"#606060", 0.376f, 0.376f, 0.376f};

// Clips: the tiles' background (mid grey-blue: contrast with the dark floor and the links, not
// black), the ghost target (yellow, unlike every link and the palette's blues), and the torque
// of a joint whose command exceeds tau_max.
inline constexpr Colour kClipBackground = {"#5B6B7C", 0.357f, 0.420f, 0.486f};
inline constexpr Colour kGhostColour = {"#F0E442", 0.941f, 0.894f, 0.259f};
// The ghost's outline in clips: dark brown, unlike the background, the links and the panel.
inline constexpr Colour kGhostOutlineColour = {"#3C2A08", 0.235f, 0.165f, 0.031f};
inline constexpr Colour kOverLimitColour = {"#FF3030", 1.0f, 0.19f, 0.19f};
inline constexpr Colour kPanelColour = {"#1E2329", 0.118f, 0.137f, 0.161f};  // overlay panel

// The colour of an observer/controller id; unknown ids get a stable colour from a small
// fallback set (by a hash of the name), so a user's own plugin is still consistent everywhere.
inline Colour ColourOf(const std::string& id) {
  for (const auto& e : kPluginColours)
    if (id == e.id) return {e.hex, e.r, e.g, e.b};
  for (const auto& e : kSignalColours)
    if (id == e.id) return e.colour;
  static constexpr Colour kFallback[] = {{"#56B4E9", 0.337f, 0.706f, 0.914f},
                                         {"#8C564B", 0.549f, 0.337f, 0.294f},
                                         {"#7F7F7F", 0.498f, 0.498f, 0.498f},
                                         {"#BCBD22", 0.737f, 0.741f, 0.133f}};
  unsigned h = 0;
  for (char c : id) h = h * 31u + static_cast<unsigned char>(c);
  return kFallback[h % (sizeof(kFallback) / sizeof(kFallback[0]))];
}

inline Colour JointColour(int j) { return kJointColours[j % 6]; }

}  // namespace armbench::figures
