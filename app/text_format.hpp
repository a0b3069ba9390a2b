// Plain-text formatting for command output: numbers and aligned tables.
#pragma once

#include <string>
#include <vector>

namespace rs::app {

/// A number with `digits` significant digits, "-0" printed as "0".
std::string number(double value, int digits = 6);

/// Rows of cells printed as a left-aligned table with two spaces between columns.
std::string table(const std::vector<std::vector<std::string>>& rows);

}  // namespace rs::app
