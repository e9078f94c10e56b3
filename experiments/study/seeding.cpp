#include "experiments/study/seeding.hpp"

#include <cctype>
#include <stdexcept>

#include <fmt/format.h>

namespace mh {

std::string seed_to_hex(std::uint64_t seed) { return fmt::format("0x{:016x}", seed); }

std::uint64_t seed_from_text(std::string_view text) {
    std::string t(text);
    int base = 10;
    if (t.size() > 2 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X')) {
        t = t.substr(2);
        base = 16;
    }
    if (t.empty() || t.size() > 20) throw std::invalid_argument(fmt::format("'{}' is not a seed", text));
    std::size_t used = 0;
    unsigned long long v = 0;
    try {
        v = std::stoull(t, &used, base);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != t.size() || std::isxdigit(static_cast<unsigned char>(t[0])) == 0)
        throw std::invalid_argument(fmt::format("'{}' is not a seed (a non-negative integer or 0x-hexadecimal)", text));
    return v;
}

}  // namespace mh
