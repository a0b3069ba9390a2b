// Internal to the engine: a YAML text parsed by libfyaml's event parser into a read-only tree
// of nodes, each with its source line and column. The scene, motion-profile, catalogue and
// duty-cycle readers walk it (through yaml_util.hpp's Reader and MapView). Nodes are small
// handles into their Document, which must outlive them. Public headers must not include this.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rs::yamlutil {

namespace detail {
struct DocumentData;
}

class EntryRange;

/// One node of a parsed Document: null, a scalar, a map or a sequence; or no node at all (a
/// key that is absent, an index past the end), which is false in a boolean context.
class Node {
 public:
  /// No node.
  Node() = default;
  /// True when this refers to a node of a document.
  explicit operator bool() const { return doc_ != nullptr; }
  /// A null value: `~`, `null`, `Null`, `NULL` or nothing at all, unquoted.
  bool isNull() const;
  /// A scalar (a null is not one).
  bool isScalar() const;
  /// A map of keys and values.
  bool isMap() const;
  /// A sequence of items.
  bool isSequence() const;
  /// A scalar's text, escapes resolved; empty for every other node.
  const std::string& scalar() const;
  /// True for a scalar written in single or double quotes.
  bool quoted() const;
  /// The entries of a map or the items of a sequence; 0 for every other node.
  size_t size() const;
  /// Item i of a sequence; no node past the end or when this is no sequence.
  Node operator[](size_t i) const;
  /// The value of the first key `key` of a map; no node when absent or when this is no map.
  Node operator[](std::string_view key) const;
  /// The key and value pairs of a map, in the order written (empty for every other node).
  EntryRange entries() const;
  /// 1-based line of the node's first character; 0 for no node.
  int line() const;
  /// 1-based column of the node's first character; 0 for no node.
  int column() const;
  /// 0-based byte offset of the node's first character in the text (a quoted scalar's quote).
  size_t offset() const;

 private:
  friend class Document;
  friend class EntryIterator;
  Node(const detail::DocumentData* doc, uint32_t index) : doc_(doc), index_(index) {}

  const detail::DocumentData* doc_ = nullptr;
  uint32_t index_ = 0;
};

/// One key and its value in a map.
struct Entry {
  Node first;   ///< the key
  Node second;  ///< the value
};

/// Walks a map's entries in order.
class EntryIterator {
 public:
  /// The entry at position `at` of the children list of `doc`.
  EntryIterator(const detail::DocumentData* doc, size_t at) : doc_(doc), at_(at) {}
  /// The current key and value.
  Entry operator*() const;
  /// The next entry.
  EntryIterator& operator++() {
    at_ += 2;
    return *this;
  }
  /// Same position.
  bool operator!=(const EntryIterator& o) const { return at_ != o.at_; }

 private:
  const detail::DocumentData* doc_;
  size_t at_;
};

/// A map's entries, for range-for.
class EntryRange {
 public:
  /// Entries [begin, end) of the children list of `doc`.
  EntryRange(const detail::DocumentData* doc, size_t begin, size_t end) : doc_(doc), begin_(begin), end_(end) {}
  /// The first entry.
  EntryIterator begin() const { return {doc_, begin_}; }
  /// Past the last entry.
  EntryIterator end() const { return {doc_, end_}; }

 private:
  const detail::DocumentData* doc_;
  size_t begin_, end_;
};

/// A YAML syntax error at a 1-based line and column.
class ParseError : public std::runtime_error {
 public:
  /// The parser's message at (line, column).
  ParseError(int line, int column, const std::string& message)
      : std::runtime_error(message), line(line), column(column) {}
  int line;    ///< 1-based; 0 when the parser gave none
  int column;  ///< 1-based; 0 when the parser gave none
};

/// A parsed YAML text (its one document): the owner of the nodes.
class Document {
 public:
  /// Parses `text`. An empty text (or one of comments only) has a null root. Throws ParseError
  /// at a syntax error, at an alias of an unknown anchor or of a collection that contains it,
  /// and at a second document in the text.
  static Document parse(std::string_view text);
  /// The top node.
  Node root() const;

  Document(Document&&) noexcept;
  Document& operator=(Document&&) noexcept;
  ~Document();

 private:
  Document();
  std::unique_ptr<detail::DocumentData> data_;
};

}  // namespace rs::yamlutil
