// SPDX-License-Identifier: MIT
#include "runner/initial_perturbation.h"

#include "runner/encoder_model.h"

namespace armbench {

namespace {

// Steele, Lea, Flood's splitmix64 finaliser: a bijection of 64-bit words that mixes every bit.
std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t PerturbationSeed(std::uint64_t seed, int draw) {
  constexpr std::uint64_t kStream = 0x696E69742D716B30ull;  // "init-qk0": this stream's tag
  return SplitMix64(SplitMix64(seed ^ kStream) + static_cast<std::uint64_t>(draw));
}

void PerturbInitialAngles(const Scenario& s, double* qpos) {
  if (!(s.initial_perturbation > 0)) return;
  // The encoder's polar-method normal deviates (fully specified), on this stream's generator.
  EncoderModel normal(1.0, 0.0, s.n, PerturbationSeed(s.seed, s.perturbation_draw));
  for (int j = 0; j < s.n; ++j) qpos[j] += s.initial_perturbation * normal.StandardNormal();
}

}  // namespace armbench
