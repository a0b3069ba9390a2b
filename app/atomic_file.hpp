// Writing an output file so that a failure loses nothing: a temporary file in the same
// directory, renamed over the target only once it is complete.
#pragma once

#include <string>

namespace rs::app {

/// Writes `contents` to `path` atomically. Throws std::runtime_error naming the file.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace rs::app
