// Comment-preserving rewrite of a YAML file (see yaml_patch.hpp).
//
// The three texts are parsed with libfyaml's event parser, which gives the start and end of
// every scalar and flow collection; a block collection spans from its first child's start to
// its last child's end. The patch is a list of text edits on the original (replace a span,
// insert at a line start, delete whole lines), applied from the end of the text backwards.
#include "engine/model/yaml_patch.hpp"

#include <libfyaml.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

namespace rs {

namespace {

// One node of a parsed text.
struct YNode {
  enum class Kind { Scalar, Map, Seq, Other };
  Kind kind = Kind::Other;
  bool flow = false;        // a flow collection ({...} or [...])
  size_t start = 0, end = 0;  // [start, end) in its text; quoted scalars include their quotes
  std::string value;        // a scalar's value
  std::vector<YNode> keys;  // a map's keys
  std::vector<YNode> items; // a map's values (parallel to keys) or a sequence's items
};

// Parses `text` into its root node; `what` names the text in errors.
YNode parse(const std::string& text, const char* what) {
  // Syntax errors are reported by the exception, not on stderr.
  fy_diag_cfg dcfg;
  fy_diag_cfg_default(&dcfg);
  dcfg.fp = nullptr;
  dcfg.output_fn = [](fy_diag*, void*, const char*, size_t) {};
  std::unique_ptr<fy_diag, decltype(&fy_diag_destroy)> diag(fy_diag_create(&dcfg), fy_diag_destroy);
  fy_parse_cfg cfg{};
  cfg.flags = FYPCF_QUIET;
  cfg.diag = diag.get();
  std::unique_ptr<fy_parser, decltype(&fy_parser_destroy)> p(fy_parser_create(&cfg), fy_parser_destroy);
  if (!p || fy_parser_set_string(p.get(), text.data(), text.size()) != 0)
    throw std::runtime_error(std::string("cannot parse the ") + what);
  std::vector<YNode> open;  // collections being filled
  std::optional<YNode> root;
  auto add = [&](YNode n) {
    if (open.empty()) {
      if (!root) root = std::move(n);
      return;
    }
    YNode& c = open.back();
    if (c.kind == YNode::Kind::Map && c.keys.size() == c.items.size())
      c.keys.push_back(std::move(n));
    else
      c.items.push_back(std::move(n));
  };
  while (fy_event* e = fy_parser_parse(p.get())) {
    const fy_mark* a = fy_event_start_mark(e);
    const fy_mark* b = fy_event_end_mark(e);
    const fy_node_style style = fy_event_get_node_style(e);
    const fy_event_type type = e->type;
    if (type == FYET_SCALAR || type == FYET_ALIAS) {
      YNode n;
      n.kind = type == FYET_SCALAR ? YNode::Kind::Scalar : YNode::Kind::Other;
      n.start = a ? a->input_pos : 0;
      n.end = b ? b->input_pos : n.start;
      if (type == FYET_SCALAR) {
        size_t len = 0;
        const char* s = fy_token_get_text(fy_event_get_token(e), &len);
        if (s) n.value.assign(s, len);
        // The marks of a quoted scalar exclude its quotes.
        const bool quoted = style == FYNS_SINGLE_QUOTED || style == FYNS_DOUBLE_QUOTED;
        if (quoted && n.start > 0 && n.end < text.size()) {
          --n.start;
          ++n.end;
        }
      }
      add(std::move(n));
    } else if (type == FYET_MAPPING_START || type == FYET_SEQUENCE_START) {
      YNode n;
      n.kind = type == FYET_MAPPING_START ? YNode::Kind::Map : YNode::Kind::Seq;
      n.flow = style == FYNS_FLOW;
      n.start = a ? a->input_pos : 0;
      open.push_back(std::move(n));
    } else if ((type == FYET_MAPPING_END || type == FYET_SEQUENCE_END) && !open.empty()) {
      YNode n = std::move(open.back());
      open.pop_back();
      n.end = n.flow ? (b ? b->input_pos : n.start) : (n.items.empty() ? n.start : n.items.back().end);
      add(std::move(n));
    }
    fy_parser_event_free(p.get(), e);
  }
  if (fy_parser_get_stream_error(p.get()) || !root) throw std::runtime_error(std::string("the ") + what + " is not YAML");
  return std::move(*root);
}

size_t lineStart(const std::string& t, size_t pos) {
  const size_t nl = pos == 0 ? std::string::npos : t.rfind('\n', pos - 1);
  return nl == std::string::npos ? 0 : nl + 1;
}

// The position after the end of the line holding `pos` (after its '\n').
size_t lineEnd(const std::string& t, size_t pos) {
  const size_t nl = t.find('\n', pos);
  return nl == std::string::npos ? t.size() : nl + 1;
}

// True when t[from, to) holds only spaces (and '-' item indicators when `dash`).
bool blank(const std::string& t, size_t from, size_t to, bool dash = false) {
  for (size_t i = from; i < to; ++i)
    if (t[i] != ' ' && !(dash && t[i] == '-')) return false;
  return true;
}

// True when the rest of the line after `pos` holds only spaces and a comment.
bool restIsComment(const std::string& t, size_t pos) {
  for (size_t i = pos; i < t.size() && t[i] != '\n'; ++i) {
    if (t[i] == '#') return true;
    if (t[i] != ' ' && t[i] != '\r') return false;
  }
  return true;
}

// Shifts every line of `text` but the first (all lines when `first`) by `delta` columns.
std::string reindent(const std::string& text, long delta, bool first) {
  std::string out;
  size_t pos = 0;
  bool at_first = true;
  while (pos < text.size()) {
    const size_t e = lineEnd(text, pos);
    std::string line = text.substr(pos, e - pos);
    if ((first || !at_first) && line != "\n") {
      if (delta > 0) {
        line.insert(0, size_t(delta), ' ');
      } else {
        size_t k = 0;
        while (k < size_t(-delta) && k < line.size() && line[k] == ' ') ++k;
        line.erase(0, k);
      }
    }
    out += line;
    at_first = false;
    pos = e;
  }
  return out;
}

// A change to the original text.
struct Edit {
  size_t start, end;  // span replaced ([start, start) inserts)
  std::string text;
  size_t order;       // when it was made
};

// Applies the difference of `a` (in the old emission) and `b` (in the new) to `o` (in the
// original), as edits; see the file comment.
class Patcher {
 public:
  Patcher(const std::string& o, const std::string& a, const std::string& b) : O(o), A(a), B(b) {}

  // Makes `o` say what `b` says: patched in place, else re-emitted. false: neither can be
  // done here; the caller re-emits its own element.
  bool apply(const YNode& o, const YNode& a, const YNode& b) {
    if (same(a, b)) return true;
    const size_t mark = edits.size();
    if (patch(o, a, b)) return true;
    edits.resize(mark);
    return replace(o, b);
  }

  // The original with every edit made.
  std::string result() const {
    std::vector<Edit> sorted = edits;
    // From the end backwards; at one position spans go before insertions, later insertions first.
    std::sort(sorted.begin(), sorted.end(), [](const Edit& x, const Edit& y) {
      if (x.start != y.start) return x.start > y.start;
      const bool xi = x.end == x.start, yi = y.end == y.start;
      if (xi != yi) return !xi;
      return x.order > y.order;
    });
    std::string out = O;
    size_t limit = O.size();
    for (const Edit& e : sorted) {
      if (e.end > limit) throw std::runtime_error("overlapping YAML edits (a defect of the saver)");
      out.replace(e.start, e.end - e.start, e.text);
      limit = e.start;
    }
    return out;
  }

  const std::string &O, &A, &B;
  std::vector<Edit> edits;

 private:
  // Structural equality of a node of the old emission and one of the new.
  bool same(const YNode& a, const YNode& b) const {
    if (a.kind != b.kind || a.items.size() != b.items.size() || a.keys.size() != b.keys.size()) return false;
    if (a.kind == YNode::Kind::Scalar || a.kind == YNode::Kind::Other)
      return a.value == b.value && A.compare(a.start, a.end - a.start, B, b.start, b.end - b.start) == 0;
    for (size_t i = 0; i < a.keys.size(); ++i)
      if (a.keys[i].value != b.keys[i].value) return false;
    for (size_t i = 0; i < a.items.size(); ++i)
      if (!same(a.items[i], b.items[i])) return false;
    return true;
  }

  static int findKey(const YNode& m, const std::string& key) {
    for (size_t i = 0; i < m.keys.size(); ++i)
      if (m.keys[i].value == key) return int(i);
    return -1;
  }

  // The `name` of a sequence item that is a map, or nullopt.
  static std::optional<std::string> nameOf(const YNode& item) {
    if (item.kind != YNode::Kind::Map) return std::nullopt;
    const int k = findKey(item, "name");
    if (k < 0 || item.items[k].kind != YNode::Kind::Scalar) return std::nullopt;
    return item.items[k].value;
  }

  // True when every item is a map with a `name`, each name once.
  static bool named(const YNode& seq) {
    std::vector<std::string> names;
    for (const YNode& i : seq.items) {
      const auto n = nameOf(i);
      if (!n || std::find(names.begin(), names.end(), *n) != names.end()) return false;
      names.push_back(*n);
    }
    return true;
  }

  static int findName(const YNode& seq, const std::string& name) {
    for (size_t i = 0; i < seq.items.size(); ++i)
      if (nameOf(seq.items[i]) == name) return int(i);
    return -1;
  }

  void edit(size_t start, size_t end, std::string text) { edits.push_back({start, end, std::move(text), edits.size()}); }

  // The edit in place of `o`'s own structure; false when it must be re-emitted whole.
  bool patch(const YNode& o, const YNode& a, const YNode& b) {
    if (a.kind != b.kind || o.kind != a.kind) return false;
    if (a.kind == YNode::Kind::Map) return patchMap(o, a, b);
    if (a.kind == YNode::Kind::Seq) return patchSeq(o, a, b);
    return false;  // a scalar is replaced
  }

  bool patchMap(const YNode& o, const YNode& a, const YNode& b) {
    bool o_extra = false;  // the original writes a key the emitter does not (another spelling)
    for (const YNode& k : o.keys) o_extra = o_extra || findKey(a, k.value) < 0;
    for (size_t i = 0; i < b.keys.size(); ++i) {
      const std::string& key = b.keys[i].value;
      const int ia = findKey(a, key), io = findKey(o, key);
      if (ia >= 0) {
        if (same(a.items[ia], b.items[i])) continue;
        if (io < 0 || !apply(o.items[io], a.items[ia], b.items[i])) return false;
        continue;
      }
      if (o.flow || io >= 0 || o_extra) return false;
      int pred = -1;
      for (size_t j = i; j-- > 0 && pred < 0;) pred = findKey(o, b.keys[j].value);
      if (!insertEntry(o, pred, b, i)) return false;
    }
    for (size_t i = 0; i < a.keys.size(); ++i) {
      if (findKey(b, a.keys[i].value) >= 0) continue;
      const int io = findKey(o, a.keys[i].value);
      if (io < 0 || o.flow || !deleteLines(o.keys[io].start, o.items[io].end, false, false)) return false;
    }
    return true;
  }

  bool patchSeq(const YNode& o, const YNode& a, const YNode& b) {
    if (named(a) && named(b) && named(o)) {
      // Items common to both emissions must keep their order.
      int last = -1;
      for (const YNode& item : b.items) {
        const int ia = findName(a, *nameOf(item));
        if (ia < 0) continue;
        if (ia < last) return false;
        last = ia;
      }
      for (size_t i = 0; i < b.items.size(); ++i) {
        const std::string name = *nameOf(b.items[i]);
        const int ia = findName(a, name), io = findName(o, name);
        if (ia >= 0) {
          if (io < 0 || !apply(o.items[io], a.items[ia], b.items[i])) return false;
          continue;
        }
        if (io >= 0 || o.flow) return false;
        int pred = -1;
        for (size_t j = i; j-- > 0 && pred < 0;) pred = findName(o, *nameOf(b.items[j]));
        if (!insertItem(o, pred, b.items[i])) return false;
      }
      for (const YNode& item : a.items) {
        if (findName(b, *nameOf(item)) >= 0) continue;
        const int io = findName(o, *nameOf(item));
        const bool last = io + 1 == int(o.items.size());
        if (io < 0 || o.flow || !deleteLines(o.items[io].start, o.items[io].end, true, last)) return false;
      }
      return true;
    }
    if (o.items.size() != a.items.size()) return false;
    const size_t n = std::min(a.items.size(), b.items.size());
    for (size_t i = 0; i < n; ++i)
      if (!apply(o.items[i], a.items[i], b.items[i])) return false;
    if (a.items.size() != b.items.size() && o.flow) return false;
    for (size_t i = n; i < b.items.size(); ++i)
      if (o.items.empty() || !insertItem(o, int(o.items.size()) - 1, b.items[i])) return false;
    for (size_t i = n; i < a.items.size(); ++i)
      if (!deleteLines(o.items[i].start, o.items[i].end, true, i + 1 == a.items.size())) return false;
    return true;
  }

  // Re-emits `b` in place of `o`, its later lines moved to `o`'s column.
  bool replace(const YNode& o, const YNode& b) {
    const bool block = (b.kind == YNode::Kind::Map || b.kind == YNode::Kind::Seq) && !b.flow;
    const size_t ols = lineStart(O, o.start), bls = lineStart(B, b.start);
    // A block collection starts its own line (after item indicators).
    if (block && (!blank(O, ols, o.start, true) || !blank(B, bls, b.start, true))) return false;
    const long delta = long(o.start - ols) - long(b.start - bls);
    edit(o.start, o.end, reindent(B.substr(b.start, b.end - b.start), delta, false));
    return true;
  }

  // True when two consecutive items of a block sequence have a blank line between them.
  bool spacedItems(const YNode& seq) const {
    for (size_t i = 0; i + 1 < seq.items.size(); ++i) {
      const size_t e = lineEnd(O, seq.items[i].end);
      if (e < O.size() && O[e] == '\n') return true;
    }
    return false;
  }

  // Inserts the new emission's lines [from, to) after line end `at` in the original, moved by `delta`.
  void insertLines(size_t at, size_t from, size_t to, long delta, bool blank_before, bool blank_after) {
    std::string text = reindent(B.substr(from, lineEnd(B, to) - from), delta, true);
    if (text.empty() || text.back() != '\n') text += '\n';
    if (at == O.size() && !O.empty() && O.back() != '\n') text.insert(0, "\n");
    edit(at, at, (blank_before ? "\n" : "") + text + (blank_after ? "\n" : ""));
  }

  // Inserts b's entry `i` into the block map `o` after its entry `pred` (-1: before the first).
  bool insertEntry(const YNode& o, int pred, const YNode& b, size_t i) {
    const YNode &bk = b.keys[i], &bv = b.items[i];
    const size_t bls = lineStart(B, bk.start);
    if (!blank(B, bls, bk.start) || o.keys.empty()) return false;
    const size_t ols = lineStart(O, o.keys[0].start);
    const long delta = long(o.keys[0].start - ols) - long(bk.start - bls);
    // A top-level key preceded by a blank line in the emission gets one in the original too.
    const bool spaced = bk.start == bls && bls >= 2 && B[bls - 1] == '\n' && B[bls - 2] == '\n';
    if (pred < 0) {
      if (!blank(O, ols, o.keys[0].start)) return false;
      insertLines(ols, bls, bv.end, delta, false, spaced);
    } else {
      if (!restIsComment(O, o.items[pred].end)) return false;
      insertLines(lineEnd(O, o.items[pred].end), bls, bv.end, delta, spaced, false);
    }
    return true;
  }

  // Inserts the new emission's item `item` into the block sequence `o` after its item `pred`.
  bool insertItem(const YNode& o, int pred, const YNode& item) {
    const size_t bls = lineStart(B, item.start);
    if (!blank(B, bls, item.start, true) || o.items.empty()) return false;
    const size_t ols = lineStart(O, o.items[0].start);
    if (!blank(O, ols, o.items[0].start, true)) return false;
    const long delta = long(O.find('-', ols) - ols) - long(B.find('-', bls) - bls);
    const bool spaced = spacedItems(o);
    if (pred < 0) {
      insertLines(ols, bls, item.end, delta, false, spaced);
    } else {
      if (!restIsComment(O, o.items[pred].end)) return false;
      insertLines(lineEnd(O, o.items[pred].end), bls, item.end, delta, spaced, false);
    }
    return true;
  }

  // Deletes the whole lines of an entry or item spanning [start, end) of the original, and the
  // blank line that separated it: one of two around it, or the one before the `last` of a list.
  bool deleteLines(size_t start, size_t end, bool item, bool last) {
    size_t ls = lineStart(O, start);
    if (!blank(O, ls, start, item) || !restIsComment(O, end)) return false;
    size_t le = lineEnd(O, end);
    const bool blank_before = ls >= 2 && O[ls - 1] == '\n' && O[ls - 2] == '\n';
    if (blank_before && le < O.size() && O[le] == '\n')
      ++le;
    else if (blank_before && last)
      --ls;
    edit(ls, le, "");
    return true;
  }
};

}  // namespace

std::string patchYaml(const std::string& original, const std::string& emitted_old, const std::string& emitted_new) {
  if (emitted_old == emitted_new) return original;
  const YNode o = parse(original, "original file");
  const YNode a = parse(emitted_old, "emission of the file as it is");
  const YNode b = parse(emitted_new, "emission of the edited module");
  Patcher p(original, emitted_old, emitted_new);
  if (!p.apply(o, a, b)) return emitted_new;  // nothing of the original's structure could be kept
  return p.result();
}

}  // namespace rs
