// Internal to the engine: reading scene YAML (a yaml_doc.hpp Document), with every problem
// recorded as a Diagnostic carrying file, 1-based line and column, and the element; and writing
// numbers so that they read back bit for bit. Public headers must not include this file.
#pragma once

#include "engine/model/graph.hpp"
#include "engine/model/yaml_doc.hpp"


#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rs::yamlutil {

/// Source mark of a node in `file` (no line for no node).
SourceMark markOf(const Node& node, const std::string& file);

/// Shortest decimal text that reads back as exactly x (std::to_chars); ".inf"/"-.inf"/".nan".
std::string formatNumber(double x);
/// formatNumber(x) written into `buf` (no allocation); the view is valid while `buf` is.
std::string_view formatNumberInto(double x, char (&buf)[32]);

/// Parses a YAML scalar as a number: decimal with optional sign, or .inf/-.inf; nullopt otherwise.
std::optional<double> parseNumber(const std::string& text);

/// Degrees to radians, x·π/180.
inline double degToRad(double deg) { return deg * (std::numbers::pi / 180.0); }

/// Reads values from one file, recording problems instead of throwing.
class Reader {
 public:
  /// Records diagnostics for `file` into `errors`.
  Reader(std::string file, std::vector<Diagnostic>& errors) : file_(std::move(file)), errors_(errors) {}

  /// The file being read.
  const std::string& file() const { return file_; }
  /// Records an error at `at`.
  void error(const Node& at, const std::string& element, const std::string& message);
  /// Mark of a node in this file.
  SourceMark mark(const Node& node) const { return markOf(node, file_); }
  /// Count of errors recorded so far (by every reader sharing the list).
  size_t errorCount() const { return errors_.size(); }

  /// A string scalar; error "WHAT must be a string" otherwise. (Its bytes are UTF-8: the loader
  /// checks the file's text, and Document::parse an escape's code point.)
  std::optional<std::string> string(const Node& node, const std::string& what, const std::string& element);
  /// A number; infinities only when allowed; error "WHAT must be a number" otherwise.
  std::optional<double> number(const Node& node, const std::string& what, const std::string& element,
                               bool allow_infinite = false);
  /// An angle in radians: a number, or {deg: x}; `deg` true reads a bare number as degrees.
  std::optional<double> angle(const Node& node, const std::string& what, const std::string& element,
                              bool deg = false, bool allow_infinite = false);
  /// A list of exactly n numbers.
  std::optional<std::vector<double>> numbers(const Node& node, size_t n, const std::string& what,
                                             const std::string& element);
  /// Three numbers [x, y, z].
  std::optional<Vec3> vec3(const Node& node, const std::string& what, const std::string& element);
  /// A point [x, y, z] in metres, each |x| ≤ kMaxCoordinate (engine/model/text_check.hpp).
  std::optional<Vec3> position(const Node& node, const std::string& what, const std::string& element);
  /// Three angles: [a, b, c] whose entries may be {deg: x}, or {deg: [a, b, c]}; `deg` reads bare numbers as degrees.
  std::optional<Vec3> angles3(const Node& node, const std::string& what, const std::string& element,
                              bool deg = false);

 private:
  std::string file_;
  std::vector<Diagnostic>& errors_;
};

/// The entries of a YAML map, checked once against the keys allowed there: unknown keys (with
/// a did-you-mean hint) and repeated keys are errors.
class MapView {
 public:
  /// Checks `map` (an error when it is not a map) as the `context` ("link 'L2'") of `element`.
  MapView(Reader& reader, const Node& map, const std::vector<std::string>& allowed, const std::string& context,
          const std::string& element);
  /// True when `map` was a map.
  bool ok() const { return ok_; }
  /// True when the key is present.
  bool has(const std::string& key) const { return find(key) != nullptr; }
  /// The value of a key, or nullptr.
  const Node* find(const std::string& key) const;
  /// The map node itself, for marks.
  const Node& node() const { return map_; }

 private:
  Node map_;
  bool ok_ = false;
  std::vector<std::pair<const std::string*, Node>> entries_;  // keys point into the document
};

}  // namespace rs::yamlutil
