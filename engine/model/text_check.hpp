// Checks on the text of input files that every reader applies (scene YAML, URDF): UTF-8 is
// valid, and coordinates lie within the range RStation accepts.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rs {

/// Largest coordinate accepted in a file, |x| ≤ 1e6 m (1000 km): far beyond any robot, and
/// small enough that a pose composed of a few of them keeps a millimetre in a double.
inline constexpr double kMaxCoordinate = 1e6;

/// Offset of the first byte of `text` that is not part of well-formed UTF-8 (RFC 3629: no
/// overlong forms, no surrogates, nothing past U+10FFFF), or std::string_view::npos.
inline size_t firstInvalidUtf8(std::string_view text) {
  const auto byte = [&](size_t i) { return static_cast<unsigned char>(text[i]); };
  size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = byte(i);
    size_t n = 0;                   // continuation bytes
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
      if (c == 0xE0) lo = 0xA0;  // overlong
      if (c == 0xED) hi = 0x9F;  // U+D800..U+DFFF surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
      if (c == 0xF0) lo = 0x90;  // overlong
      if (c == 0xF4) hi = 0x8F;  // past U+10FFFF
    } else {
      return i;  // a continuation byte first, C0/C1 (overlong), or F5..FF
    }
    if (i + n >= text.size()) return i;  // cut short by the end of the text
    if (byte(i + 1) < lo || byte(i + 1) > hi) return i;
    for (size_t k = 2; k <= n; ++k)
      if ((byte(i + k) & 0xC0) != 0x80) return i;
    i += n + 1;
  }
  return std::string_view::npos;
}

/// 1-based line and column of byte `offset` in `text` (the column counts bytes).
struct TextPosition {
  int line = 1;    ///< 1-based line
  int column = 1;  ///< 1-based byte column
};
inline TextPosition positionOf(std::string_view text, size_t offset) {
  TextPosition p;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

/// "byte 0xC3" for the message about an invalid byte.
inline std::string describeByte(unsigned char b) {
  const char* digits = "0123456789ABCDEF";
  return std::string("byte 0x") + digits[b >> 4] + digits[b & 15];
}

}  // namespace rs
