// SPDX-License-Identifier: MIT
// The finite Fourier series of references/sinusoid.cc, for kinds that compute its terms
// (references/excitation.cc).
#pragma once

#include "references/reference.h"

namespace armbench {

// q_i(t) = offset_i + sum_k amplitude_ik sin(2 pi frequency_hz_ik t + phase_ik); rows = joints.
std::unique_ptr<Reference> MakeSinusoid(Eigen::VectorXd offset, Eigen::MatrixXd amplitude,
                                        Eigen::MatrixXd frequency_hz, Eigen::MatrixXd phase);

}  // namespace armbench
