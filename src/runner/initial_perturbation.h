// SPDX-License-Identifier: MIT
// The declared, seeded round-off perturbation of a run's initial joint angles (scenario field
// initial.perturbation [rad], default 0 = off): q_j(0) += perturbation * z_j, z_j standard
// normal from a generator of its own, seeded by (seed, initial.perturbation_draw), so the
// sensor-noise stream of the same seed is untouched.
//
// Physical meaning: none on purpose. At ~1e-12 rad it is five orders of magnitude below the
// ER3's encoder count (4e-7 rad) and ~10^4 ulps of an angle of 1 rad: the size of the
// difference a change of floating-point evaluation order makes after a few steps. It exists so
// that replicates that would otherwise be bit-identical (noise-free seeds) and the round-off
// check's copies differ the way round-off makes runs differ, and chaotic amplification of it
// shows up as spread instead of as a decided difference.
#pragma once

#include <cstdint>

#include "scenario/scenario.h"

namespace armbench {

// The generator seed of (seed, draw): both mixed by splitmix64, so neighbouring seeds and draws
// give unrelated streams and none equals the sensor's mt19937_64(seed).
std::uint64_t PerturbationSeed(std::uint64_t seed, int draw);

// Adds the perturbation to qpos[0..n-1]; does nothing (not even a draw) when it is 0.
void PerturbInitialAngles(const Scenario& s, double* qpos);

}  // namespace armbench
