// SPDX-License-Identifier: MIT
// The observer paper's published numbers, printed beside ours and read by the claims
// (studies/observer/). Never used in any computation of a run.
#pragma once

namespace armbench::paper {

// Observer paper (Cong, Cheng, Hu 2022), Table 2, N m, joints 1-6.
inline constexpr double kMaxLinear[6] = {22.2890, 29.0495, 4.7695, 2.1740, 6.1091, 2.6147};
inline constexpr double kMaxSliding[6] = {6.9645, 18.1476, 4.6568, 2.1022, 3.9190, 1.8180};
inline constexpr double kMaxImprovementPrinted[6] = {68.75, 37.53, 2.36, 3.30, 35.85, 30.47};
inline constexpr double kRmsLinear[6] = {5.9239, 10.8568, 1.4951, 0.7629, 1.9525, 0.7924};
inline constexpr double kRmsSliding[6] = {2.7364, 9.1417, 1.4407, 0.6511, 0.8224, 0.3857};
inline constexpr double kRmsImprovementPrinted[6] = {57.70, 15.80, 3.64, 14.66, 6.66, 51.33};

}  // namespace armbench::paper
