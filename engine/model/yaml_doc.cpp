// Reading YAML into a document (yaml_doc.hpp) with libfyaml's event parser.
//
// The nodes live in one array, and each collection's children in one contiguous run of a
// second array (a map's as key, value, key, value …): a collection's children are known at its
// end event, so they wait on a stack until then. An alias is the index of its anchor's node,
// so a tree of aliases costs nothing to hold (no "billion laughs").
#include "engine/model/yaml_doc.hpp"

#include "engine/model/text_check.hpp"

#include <libfyaml.h>

#include <limits>
#include <unordered_map>

namespace rs::yamlutil {

namespace detail {

enum class Kind : uint8_t { Null, Scalar, Map, Sequence };

struct NodeData {
  Kind kind = Kind::Null;
  bool quoted = false;
  bool closed = false;  // its end event was read (an alias may refer to it)
  int line = 0, column = 0;
  size_t offset = 0;
  uint32_t first = 0;  // its children: children[first, first + count), two a map entry
  uint32_t count = 0;
  std::string text;    // a scalar's value
};

struct DocumentData {
  std::vector<NodeData> nodes;
  std::vector<uint32_t> children;
  uint32_t root = 0;
};

}  // namespace detail

using detail::Kind;

namespace {

const std::string kNoText;

// The plain scalars that mean null in YAML 1.2's core schema (and to yaml-cpp): ~, null, empty.
bool isNullWord(std::string_view s) { return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL"; }

// An event freed when it goes out of scope.
struct EventGuard {
  fy_parser* parser;
  fy_event* event;
  ~EventGuard() { fy_parser_event_free(parser, event); }
};

std::string_view tokenText(fy_token* t) {
  size_t len = 0;
  const char* s = t ? fy_token_get_text(t, &len) : nullptr;
  return s ? std::string_view(s, len) : std::string_view();
}

// The first error `diag` collected, as a ParseError (a collected error's line and column are
// 1-based, unlike the 0-based marks of events).
ParseError firstError(fy_diag* diag) {
  void* it = nullptr;
  if (fy_diag_error* e = fy_diag_errors_iterate(diag, &it))
    return ParseError(e->line, e->column, e->msg ? e->msg : "the text is not valid YAML");
  return ParseError(0, 0, "the text is not valid YAML");
}

// 1-based line and column of byte `at` of `text`.
std::pair<int, int> positionAt(std::string_view text, size_t at) {
  int line = 1;
  size_t start = 0;
  for (size_t i = 0; i < at; ++i)
    if (text[i] == '\n') {
      ++line;
      start = i + 1;
    }
  return {line, static_cast<int>(at - start) + 1};
}

}  // namespace

bool Node::isNull() const { return doc_ && doc_->nodes[index_].kind == Kind::Null; }
bool Node::isScalar() const { return doc_ && doc_->nodes[index_].kind == Kind::Scalar; }
bool Node::isMap() const { return doc_ && doc_->nodes[index_].kind == Kind::Map; }
bool Node::isSequence() const { return doc_ && doc_->nodes[index_].kind == Kind::Sequence; }
const std::string& Node::scalar() const { return isScalar() ? doc_->nodes[index_].text : kNoText; }
bool Node::quoted() const { return doc_ && doc_->nodes[index_].quoted; }
int Node::line() const { return doc_ ? doc_->nodes[index_].line : 0; }
int Node::column() const { return doc_ ? doc_->nodes[index_].column : 0; }
size_t Node::offset() const { return doc_ ? doc_->nodes[index_].offset : 0; }

size_t Node::size() const {
  if (!doc_) return 0;
  const detail::NodeData& n = doc_->nodes[index_];
  return n.kind == Kind::Map || n.kind == Kind::Sequence ? n.count : 0;
}

Node Node::operator[](size_t i) const {
  if (!isSequence() || i >= doc_->nodes[index_].count) return {};
  return {doc_, doc_->children[doc_->nodes[index_].first + i]};
}

Node Node::operator[](std::string_view key) const {
  for (const Entry e : entries())
    if (e.first.isScalar() && e.first.scalar() == key) return e.second;
  return {};
}

EntryRange Node::entries() const {
  if (!isMap()) return {doc_, 0, 0};
  const detail::NodeData& n = doc_->nodes[index_];
  return {doc_, n.first, n.first + 2 * static_cast<size_t>(n.count)};
}

Entry EntryIterator::operator*() const { return {Node(doc_, doc_->children[at_]), Node(doc_, doc_->children[at_ + 1])}; }

Document::Document() : data_(std::make_unique<detail::DocumentData>()) {}
Document::Document(Document&&) noexcept = default;
Document& Document::operator=(Document&&) noexcept = default;
Document::~Document() = default;

Node Document::root() const { return {data_.get(), data_->root}; }

Document Document::parse(std::string_view text) {
  Document doc;
  detail::DocumentData& d = *doc.data_;
  // libfyaml would end the text at a NUL byte, which YAML does not allow anywhere.
  if (const size_t nul = text.find('\0'); nul != std::string_view::npos) {
    const auto [line, column] = positionAt(text, nul);
    throw ParseError(line, column, "a NUL byte (0x00), which YAML text cannot hold");
  }
  // Errors are collected (for the first one's message and mark), never printed.
  fy_diag_cfg dcfg;
  fy_diag_cfg_default(&dcfg);
  dcfg.fp = nullptr;
  dcfg.output_fn = [](fy_diag*, void*, const char*, size_t) {};
  std::unique_ptr<fy_diag, decltype(&fy_diag_destroy)> diag(fy_diag_create(&dcfg), fy_diag_destroy);
  if (!diag) throw ParseError(0, 0, "the YAML parser could not be started");
  fy_diag_set_collect_errors(diag.get(), true);
  fy_parse_cfg cfg{};
  cfg.flags = FYPCF_QUIET;
  cfg.diag = diag.get();
  std::unique_ptr<fy_parser, decltype(&fy_parser_destroy)> parser(fy_parser_create(&cfg), fy_parser_destroy);
  fy_parser* p = parser.get();
  if (!p || fy_parser_set_string(p, text.data(), text.size()) != 0)
    throw ParseError(0, 0, "the YAML parser could not be started");

  std::vector<uint32_t> pending;            // children of the open collections, innermost last
  std::vector<std::pair<uint32_t, size_t>> open;  // open collection, where its children start in `pending`
  std::unordered_map<std::string, uint32_t> anchors;
  bool have_root = false;
  int documents = 0;
  fy_mark last{};  // the last mark read: an empty value has none, and takes its key's

  // A finished node goes to its collection, or is the root.
  auto place = [&](uint32_t index) {
    if (open.empty()) {
      if (!have_root) d.root = index;
      have_root = true;
    } else {
      pending.push_back(index);
    }
  };
  auto newNode = [&](fy_event* e, Kind kind) {
    if (d.nodes.size() >= std::numeric_limits<uint32_t>::max())
      throw ParseError(0, 0, "the text holds more YAML nodes than can be read");
    const uint32_t index = static_cast<uint32_t>(d.nodes.size());
    detail::NodeData& n = d.nodes.emplace_back();
    n.kind = kind;
    if (const fy_mark* m = fy_event_start_mark(e)) last = *m;
    n.line = last.line + 1;
    n.column = last.column + 1;
    n.offset = last.input_pos;
    if (const std::string_view anchor = tokenText(fy_event_get_anchor_token(e)); !anchor.empty())
      anchors[std::string(anchor)] = index;
    return index;
  };

  while (fy_event* e = fy_parser_parse(p)) {
    const EventGuard guard{p, e};
    switch (e->type) {
      case FYET_DOCUMENT_START:
        if (++documents > 1) {
          const fy_mark* m = fy_event_start_mark(e);
          throw ParseError(m ? m->line + 1 : 0, m ? m->column + 1 : 0,
                           "a second YAML document begins here; the file must hold one");
        }
        break;
      case FYET_SCALAR: {
        const std::string_view value = tokenText(fy_event_get_token(e));
        const fy_node_style style = fy_event_get_node_style(e);
        const bool quoted = style == FYNS_SINGLE_QUOTED || style == FYNS_DOUBLE_QUOTED;
        const bool plain = style == FYNS_PLAIN || style == FYNS_ANY;
        // The text is UTF-8 (the readers check it first), but an escape (\uD800) could make bytes that are not.
        if (style == FYNS_DOUBLE_QUOTED && firstInvalidUtf8(value) != std::string_view::npos) {
          const fy_mark* m = fy_event_start_mark(e);
          throw ParseError(m ? m->line + 1 : 0, m ? m->column + 1 : 0,
                           "an escape in this string is no Unicode character (a surrogate, or past U+10FFFF)");
        }
        const uint32_t index = newNode(e, plain && isNullWord(value) ? Kind::Null : Kind::Scalar);
        detail::NodeData& n = d.nodes[index];
        n.quoted = quoted;
        if (quoted && n.column > 1 && n.offset > 0) {  // libfyaml's mark is past the opening quote
          --n.column;
          --n.offset;
        }
        n.closed = true;
        if (n.kind == Kind::Scalar) n.text.assign(value);
        place(index);
        break;
      }
      case FYET_ALIAS: {
        const std::string name(tokenText(fy_event_get_token(e)));
        const fy_mark* m = fy_event_start_mark(e);
        const auto it = anchors.find(name);
        if (it == anchors.end())
          throw ParseError(m ? m->line + 1 : 0, m ? m->column + 1 : 0, "alias '*" + name + "' names no anchor before it");
        if (!d.nodes[it->second].closed)
          throw ParseError(m ? m->line + 1 : 0, m ? m->column + 1 : 0,
                           "alias '*" + name + "' is inside the collection it names");
        place(it->second);
        break;
      }
      case FYET_MAPPING_START:
      case FYET_SEQUENCE_START:
        open.emplace_back(newNode(e, e->type == FYET_MAPPING_START ? Kind::Map : Kind::Sequence), pending.size());
        break;
      case FYET_MAPPING_END:
      case FYET_SEQUENCE_END: {
        const auto [index, from] = open.back();
        open.pop_back();
        detail::NodeData& n = d.nodes[index];
        n.first = static_cast<uint32_t>(d.children.size());
        const size_t count = pending.size() - from;
        n.count = static_cast<uint32_t>(n.kind == Kind::Map ? count / 2 : count);
        d.children.insert(d.children.end(), pending.begin() + static_cast<std::ptrdiff_t>(from), pending.end());
        pending.resize(from);
        n.closed = true;
        place(index);
        break;
      }
      default:
        break;
    }
  }
  if (fy_parser_get_stream_error(p)) throw firstError(diag.get());
  if (!have_root) {  // no document, or an empty one: a null root
    d.root = static_cast<uint32_t>(d.nodes.size());
    d.nodes.emplace_back().closed = true;
  }
  return doc;
}

}  // namespace rs::yamlutil
