// Task seeds: every run of a study gets its seed from the study seed and the
// run's identity (algorithm label, problem label, dimension, run index) alone,
// so results do not depend on threads, shards or the order of execution.
// The derivation is documented in docs/reproducibility.md; tests pin values.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "optimizers/rng.hpp"

namespace mh {

//   seed = mix64( study_seed
//               ^ mix64(fnv1a64(algorithm_label))
//               ^ mix64(fnv1a64(problem_label) + dim)
//               ^ mix64(0xD1B54A32D192ED03 * (run + 1)) )
// with unsigned 64-bit wrap-around arithmetic throughout.
constexpr std::uint64_t task_seed(std::uint64_t study_seed, std::string_view algorithm_label,
                                  std::string_view problem_label, int dim, int run) noexcept {
    return mix64(study_seed ^ mix64(fnv1a64(algorithm_label)) ^
                 mix64(fnv1a64(problem_label) + static_cast<std::uint64_t>(dim)) ^
                 mix64(0xD1B54A32D192ED03ULL * (static_cast<std::uint64_t>(run) + 1)));
}

// "0x0123456789abcdef": 16 hexadecimal digits, so no JSON reader rounds a seed.
std::string seed_to_hex(std::uint64_t seed);
// Parses seed_to_hex() output (also accepts decimal); throws std::invalid_argument.
std::uint64_t seed_from_text(std::string_view text);

}  // namespace mh
