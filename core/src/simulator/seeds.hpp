// SPDX-License-Identifier: MIT
// seeds.hpp — one independent, reproducible random engine seed per purpose.
#pragma once

#include <cstdint>

namespace odomice::sim {

// SplitMix64 of (seed, mouse, purpose). Purposes 0–3 of a mouse never
// collide with another mouse's (4 per mouse); 0–2 are the engines of the
// original models and must never change, or every recording would.
inline std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t mouse, std::uint64_t purpose) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (1 + mouse * 4 + purpose);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

enum class SeedPurpose : std::uint64_t {
  timing = 0,   // poll phase and jitter
  noise = 1,    // count noise
  dropout = 2,  // lost reports
  faults = 3,   // the root of the fault models' engines (fault_seed below)
};

inline std::uint64_t mouse_seed(std::uint64_t seed, std::uint64_t mouse, SeedPurpose purpose) {
  return mix_seed(seed, mouse, static_cast<std::uint64_t>(purpose));
}

// The fault models added later (issue 17) draw from engines of their own,
// derived from the unused purpose 3 so that adding one never shifts another.
enum class FaultStream : std::uint64_t { lift_offs = 0, stalls = 1 };

inline std::uint64_t fault_seed(std::uint64_t seed, std::uint64_t mouse, FaultStream stream) {
  return mix_seed(mouse_seed(seed, mouse, SeedPurpose::faults), 0, static_cast<std::uint64_t>(stream));
}

}  // namespace odomice::sim
