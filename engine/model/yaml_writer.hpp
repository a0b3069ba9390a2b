// Internal to the engine: writing YAML text into one string — block and flow maps and
// sequences with 2-space indentation; scalars plain when that reads back as the same string,
// else double-quoted with escapes. For the calls the scene emitter makes, the text is byte for
// byte what yaml-cpp 0.7's Emitter wrote (SetIndent(2)), so saved scenes stay as they were.
// Public headers must not include this file.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rs::yamlutil {

/// Writes one YAML document: open a map or a sequence, give keys and values, close it. A map
/// takes key, value, key, value...; a sequence takes values; a value is a scalar or a group.
/// Every call returns the writer, for chaining. Misuse (a value where a key is due, a close
/// that does not match) throws std::logic_error.
class Writer {
 public:
  /// Block (one entry a line, indented) or flow ({a: 1, b: [2, 3]}) layout of a group.
  enum class Style { Block, Flow };

  /// An empty document; `reserve` bytes of text set aside.
  explicit Writer(size_t reserve = 0);

  /// Opens a map (flow inside a flow group, whatever `style` says).
  Writer& beginMap(Style style = Style::Block);
  /// Closes the innermost group, which must be a map with a value for every key.
  Writer& endMap();
  /// Opens a sequence (flow inside a flow group, whatever `style` says).
  Writer& beginSeq(Style style = Style::Block);
  /// Closes the innermost group, which must be a sequence.
  Writer& endSeq();
  /// A key of the innermost map, written as a scalar.
  Writer& key(std::string_view k);
  /// A scalar value: plain when plain(s, flow) holds, else double-quoted.
  Writer& value(std::string_view s);
  /// A number as the shortest text that reads back bit for bit (yamlutil::formatNumber's).
  Writer& number(double x);
  /// An integer in decimal.
  Writer& integer(long long n);
  /// An empty line before the next line of the text.
  Writer& blankLine();

  /// Open groups: 0 before the document's group and after it closed, 1 inside it.
  size_t depth() const { return groups_.size(); }
  /// The text so far; whole, ending in a newline, once the document's group is closed.
  const std::string& text() const { return out_; }
  /// Moves the text out, leaving the writer empty.
  std::string take();

  /// True when `s` written unquoted reads back as `s`, in a flow group when `flow`: yaml-cpp's
  /// rule (no leading indicator, no ": " or " #", no control character, no trailing space, not
  /// empty or a null spelling), also quoting every control character and document markers.
  static bool plain(std::string_view s, bool flow);

 private:
  struct Group {
    bool flow;        // flow layout
    bool map;         // a map (else a sequence)
    bool after_dash;  // a block map that is a block sequence's item: its first key follows "- "
    size_t indent;    // column of a block group's entries
    size_t count;     // nodes written in it (keys and values of a map)
  };

  // Writes what comes before the next node and counts it in its group: a key when `as_key`,
  // else a value, which opens a block group when `block_group`.
  void place(bool block_group, bool as_key);
  // A line break with the innermost block group's indentation (none at the text's start).
  void newline(size_t indent);
  // Opens a group placed as the next node.
  Writer& open(bool map, Style style);
  // Closes the innermost group, a map when `map`.
  Writer& close(bool map);
  // Appends `s` double-quoted, with escapes.
  void quoted(std::string_view s);
  // Appends a scalar's text that needs no check (numbers).
  Writer& raw(std::string_view s);

  std::string out_;
  std::vector<Group> groups_;
  bool blank_ = false;  // an empty line is due before the next line
};

}  // namespace rs::yamlutil
