// One colour per observer and per controller, used by every figure, the report page and the
// clips' overlays, so a reader learns it once. Okabe-Ito colours (distinguishable with the
// common colour-vision deficiencies); the truth is black, joints within one run are neutral.
// Okabe-Ito has seven colours besides black and there are nine ids, so the two families share
// hues: every observer differs from every other observer, every controller from every other
// controller (test_figures checks both), and no figure, page or clip shows observers' and
// controllers' colours together. Observers: orange, blue, reddish purple (no blue-green next
// to the blue: at 1 px the two read as one blue).
#pragma once

#include <cstring>
#include <string>

namespace armbench::figures {

struct Colour {
  const char* hex;  // "#rrggbb" for gnuplot and HTML
  float r, g, b;    // 0..1 for OpenGL overlays
};

struct NamedColour {
  const char* id;  // observer kind/id or controller kind
  Colour colour;
};

inline constexpr NamedColour kPalette[] = {
    // observers
    {"linear", {"#E69F00", 0.902f, 0.624f, 0.000f}},
    {"stsmo", {"#0072B2", 0.000f, 0.447f, 0.698f}},
    {"momentum", {"#CC79A7", 0.800f, 0.475f, 0.655f}},
    // controllers
    {"sofpd_s", {"#0072B2", 0.000f, 0.447f, 0.698f}},
    {"lopd_s", {"#D55E00", 0.835f, 0.369f, 0.000f}},
    {"sopd", {"#E69F00", 0.902f, 0.624f, 0.000f}},
    {"sopd_s", {"#009E73", 0.000f, 0.620f, 0.451f}},
    {"sofpd", {"#CC79A7", 0.800f, 0.475f, 0.655f}},
    {"pd_gravity", {"#56B4E9", 0.337f, 0.706f, 0.914f}},
    // signals that are not an observer or controller
    {"truth", {"#000000", 0.0f, 0.0f, 0.0f}},
    {"fd_raw", {"#9A9A9A", 0.604f, 0.604f, 0.604f}},
    {"fd_filtered", {"#D55E00", 0.835f, 0.369f, 0.000f}},  // Fig. 4 has no momentum line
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
  for (const auto& e : kPalette)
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
