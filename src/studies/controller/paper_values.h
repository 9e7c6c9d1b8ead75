// SPDX-License-Identifier: MIT
// The controller paper's published numbers (Wang, Ji, Zhai 2023, section 4), printed beside
// ours and read by the claims (studies/controller/study.cc). Never used in any computation of
// a run.
#pragma once

namespace armbench::paper {

inline constexpr double kSofpdSSettle = 0.8;               // s, all three joints (C1, C3-C6)
inline constexpr double kSopdSettle[3] = {2.0, 2.4, 3.0};  // s, joints 1-3 (C4)
inline constexpr double kSopdSSettle = 1.0;                // s (C5)
inline constexpr double kKappaG[3] = {0.0, 3.085, 0.990};  // N m, eq. (8)
inline constexpr double kTauMax[3] = {50.0, 30.0, 30.0};   // N m (C1)

}  // namespace armbench::paper
