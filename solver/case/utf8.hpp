#pragma once
// A case file is UTF-8 text (TOML requires it). The text is checked before the TOML parser sees
// it: the parser reads a multi-byte sequence by its lead byte, and a malformed one inside an
// unterminated string made it read past the end of its buffer (found by fuzzing, regression
// input verification/fuzz/corpus/parse_case/invalid_utf8_in_literal_string).
#include <cstddef>
#include <string>
#include <string_view>

namespace particula {

struct Utf8Error {
  std::size_t line = 0, column = 0;  // 1-based; line 0: the text is valid
  unsigned char byte = 0;
};

// The first byte that does not start or continue a well-formed UTF-8 sequence (RFC 3629: no
// overlong forms, no surrogates, nothing above U+10FFFF), or line 0 if there is none.
inline Utf8Error find_invalid_utf8(std::string_view s) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    std::size_t len = 0;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (b < 0x80) len = 1;
    else if (b >= 0xC2 && b <= 0xDF) len = 2;
    else if (b == 0xE0) { len = 3; lo = 0xA0; }
    else if (b >= 0xE1 && b <= 0xEC) len = 3;
    else if (b == 0xED) { len = 3; hi = 0x9F; }
    else if (b >= 0xEE && b <= 0xEF) len = 3;
    else if (b == 0xF0) { len = 4; lo = 0x90; }
    else if (b >= 0xF1 && b <= 0xF3) len = 4;
    else if (b == 0xF4) { len = 4; hi = 0x8F; }
    else return {line, col, b};
    if (i + len > s.size()) return {line, col, b};
    for (std::size_t k = 1; k < len; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      const unsigned l = k == 1 ? lo : 0x80, h = k == 1 ? hi : 0xBF;
      if (c < l || c > h) return {line, col, b};
    }
    if (b == '\n') { ++line; col = 1; }
    else ++col;
    i += len;
  }
  return {};
}

}  // namespace particula
