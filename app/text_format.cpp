// Plain-text formatting for command output.
#include "app/text_format.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rs::app {

std::string number(double value, int digits) {
  if (value == 0.0 || std::abs(value) < 1e-15) return "0";
  std::ostringstream s;
  s.precision(digits);
  s << value;
  return s.str();
}

namespace {

/// Characters of a UTF-8 string as printed ("N·m" is 3, not 4): the bytes that do not
/// continue a multi-byte sequence (10xxxxxx).
size_t printedWidth(const std::string& text) {
  return static_cast<size_t>(std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

}  // namespace

std::string table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<size_t> width;
  for (const auto& row : rows)
    for (size_t c = 0; c < row.size(); ++c) {
      if (width.size() <= c) width.push_back(0);
      width[c] = std::max(width[c], printedWidth(row[c]));
    }
  std::ostringstream s;
  for (const auto& row : rows) {
    std::string line;
    for (size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(width[c] - printedWidth(row[c]) + 2, ' ');
    }
    s << line << "\n";
  }
  return s.str();
}

}  // namespace rs::app
