// Text from input (labels, tokens of data files, names on the command line)
// shown in messages: every message that echoes such text passes it through
// printable(), so no raw control character or binary byte reaches a terminal
// and a NUL byte cannot cut a message short.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace mh {

// `text` with control characters (C0, DEL and the C1 range U+0080-U+009F)
// written as \n, \t, \r, \0 or \xNN, bytes that are not valid UTF-8 as \xNN, and backslashes as they are; valid
// UTF-8 (e.g. a label in Greek) is kept. Cut to about `max_chars`
// characters with "..." and the length, so a huge token stays a short message.
inline std::string printable(std::string_view text, std::size_t max_chars = 120) {
    std::string out;
    auto hex = [&](unsigned char c) {
        static constexpr char digits[] = "0123456789abcdef";
        out += "\\x";
        out += digits[c >> 4];
        out += digits[c & 15];
    };
    std::size_t i = 0;
    for (; i < text.size() && out.size() < max_chars; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else if (c == '\r') out += "\\r";
        else if (c == 0) out += "\\0";
        else if (c < 0x20 || c == 0x7f) hex(c);
        else if (c < 0x80) out += static_cast<char>(c);
        else {
            // a UTF-8 sequence: lead byte, then 1-3 continuation bytes (no overlongs, no surrogates)
            const std::size_t n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
            bool ok = n > 0 && i + n <= text.size();
            for (std::size_t k = 1; ok && k < n; ++k) ok = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
            if (ok && n == 2 && c == 0xc2 && static_cast<unsigned char>(text[i + 1]) < 0xa0) ok = false;  // C1 controls (CSI...)
            if (ok && n == 3) {
                const auto c1 = static_cast<unsigned char>(text[i + 1]);
                ok = !(c == 0xe0 && c1 < 0xa0) && !(c == 0xed && c1 >= 0xa0);
            }
            if (ok && n == 4) {
                const auto c1 = static_cast<unsigned char>(text[i + 1]);
                ok = !(c == 0xf0 && c1 < 0x90) && !(c == 0xf4 && c1 >= 0x90);
            }
            if (!ok) {
                hex(c);
                continue;
            }
            out.append(text.substr(i, n));
            i += n - 1;
        }
    }
    if (i < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
    return out;
}

}  // namespace mh
