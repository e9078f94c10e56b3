// Per-plan random streams (../shared/specs/uav.md section 1.4): the optimizer
// of UAV u at step t is seeded with
//   seed(base, u, t) = mix64(base ^ mix64(0x9E3779B97F4A7C15 (u+1)) ^ mix64(0xD1B54A32D192ED03 (t+1)))
// (products mod 2^64), so a UAV's stream never depends on how many other UAVs
// were planned before it. mix64 is the SplitMix64 output function of
// optimizers/rng.hpp.
#pragma once

#include <cstdint>

#include "optimizers/rng.hpp"

namespace mh::uav {

inline constexpr std::uint64_t kStreamUavMultiplier = 0x9E3779B97F4A7C15ULL;
inline constexpr std::uint64_t kStreamStepMultiplier = 0xD1B54A32D192ED03ULL;

constexpr std::uint64_t plan_seed(std::uint64_t base, std::uint64_t uav, std::uint64_t step) noexcept {
    return mix64(base ^ mix64(kStreamUavMultiplier * (uav + 1)) ^ mix64(kStreamStepMultiplier * (step + 1)));
}

}  // namespace mh::uav
