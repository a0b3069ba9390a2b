// Writing YAML text (yaml_writer.hpp). The layout follows yaml-cpp 0.7's Emitter with
// SetIndent(2): a block group's entries sit 2 columns right of the line that holds its key or
// dash (a map's first key on its item's dash line, a sequence's first item on the next line);
// flow groups are "{k: v, k: v}" and "[a, b]"; a line ends only where the next one starts.
#include "engine/model/yaml_writer.hpp"

#include "engine/model/yaml_util.hpp"

#include <charconv>
#include <stdexcept>

namespace rs::yamlutil {

Writer::Writer(size_t reserve) {
  out_.reserve(reserve);
  groups_.reserve(8);
}

std::string Writer::take() {
  std::string s = std::move(out_);
  out_.clear();
  groups_.clear();
  blank_ = false;
  return s;
}

Writer& Writer::blankLine() {
  blank_ = true;
  return *this;
}

void Writer::newline(size_t indent) {
  if (!out_.empty()) out_ += '\n';
  if (blank_) {
    out_ += '\n';
    blank_ = false;
  }
  out_.append(indent, ' ');
}

void Writer::place(bool block_group, bool as_key) {
  if (groups_.empty()) {
    if (as_key || !out_.empty()) throw std::logic_error("YAML writer: a node outside the document's one node");
    return;
  }
  Group& g = groups_.back();
  const bool key_due = g.map && g.count % 2 == 0;
  if (as_key != key_due)
    throw std::logic_error(as_key ? "YAML writer: a key where a value is due"
                                  : "YAML writer: a value where a key is due");
  if (g.flow) {
    if (g.map && !as_key) out_ += ": ";
    else if (g.count > 0) out_ += ", ";
  } else if (as_key) {
    if (g.count == 0 && g.after_dash) out_ += ' ';  // "- name: ..."
    else newline(g.indent);
  } else {
    if (g.map) {
      out_ += ':';
    } else {
      newline(g.indent);
      out_ += '-';
    }
    // A scalar or a flow group follows "key:" or "-" after a space; a block group's entries
    // place themselves (on the next line, or a map's first key on this one).
    if (!block_group) out_ += ' ';
  }
  ++g.count;
}

Writer& Writer::open(bool map, Style style) {
  const Group* parent = groups_.empty() ? nullptr : &groups_.back();
  const bool flow = style == Style::Flow || (parent && parent->flow);
  const size_t indent = parent ? parent->indent + 2 : 0;
  const bool after_dash = map && !flow && parent && !parent->map;
  place(!flow, false);
  groups_.push_back({flow, map, after_dash, indent, 0});
  if (flow) out_ += map ? '{' : '[';
  return *this;
}

Writer& Writer::close(bool map) {
  if (groups_.empty() || groups_.back().map != map)
    throw std::logic_error(map ? "YAML writer: endMap without its beginMap"
                               : "YAML writer: endSeq without its beginSeq");
  const Group g = groups_.back();
  if (g.map && g.count % 2 != 0) throw std::logic_error("YAML writer: a key without a value");
  groups_.pop_back();
  if (g.flow) {
    out_ += map ? '}' : ']';
  } else if (g.count == 0) {
    // An empty block group is written as an empty flow one after its "key:" or "-".
    if (!groups_.empty()) out_ += ' ';
    out_ += map ? "{}" : "[]";
  }
  if (groups_.empty()) out_ += '\n';  // the document is whole
  return *this;
}

Writer& Writer::beginMap(Style style) { return open(true, style); }
Writer& Writer::endMap() { return close(true); }
Writer& Writer::beginSeq(Style style) { return open(false, style); }
Writer& Writer::endSeq() { return close(false); }

Writer& Writer::key(std::string_view k) {
  place(false, true);
  if (plain(k, groups_.back().flow)) out_.append(k);
  else quoted(k);
  return *this;
}

Writer& Writer::value(std::string_view s) {
  place(false, false);
  if (plain(s, !groups_.empty() && groups_.back().flow)) out_.append(s);
  else quoted(s);
  if (groups_.empty()) out_ += '\n';
  return *this;
}

Writer& Writer::raw(std::string_view s) {
  place(false, false);
  out_.append(s);
  if (groups_.empty()) out_ += '\n';
  return *this;
}

Writer& Writer::number(double x) {
  char buf[32];
  return raw(formatNumberInto(x, buf));
}

Writer& Writer::integer(long long n) {
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, n);
  return raw(std::string_view(buf, static_cast<size_t>(res.ptr - buf)));
}

bool Writer::plain(std::string_view s, bool flow) {
  // What a reader takes for null, or nothing at all.
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return false;
  const size_t n = s.size();
  const auto at = [&](size_t i) { return static_cast<unsigned char>(s[i]); };
  const auto space = [](unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  // The first character must not start another kind of node (an indicator), nor be blank;
  // "-", "?" and ":" only when a non-blank follows ("-5" is plain, "- 5" a list item).
  const unsigned char c0 = at(0);
  switch (c0) {
    case ',': case '[': case ']': case '{': case '}': case '#': case '&': case '*': case '!':
    case '|': case '>': case '\'': case '"': case '%': case '@': case '`':
      return false;
    case '?':
      if (flow) return false;
      [[fallthrough]];
    case '-': case ':':
      if (n == 1 || space(at(1))) return false;
      break;
    default:
      if (space(c0)) return false;
  }
  if (at(n - 1) == ' ') return false;  // a trailing space is not kept
  // "---" and "..." followed by a blank or the end mark a document's start or end at column 0.
  if (n >= 3 && (s.starts_with("---") || s.starts_with("...")) && (n == 3 || space(at(3)))) return false;
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = at(i);
    switch (c) {
      case ':': {
        // ": " ends a key; in a flow group so do ":," ":]" ":}".
        if (i + 1 == n) return false;
        const unsigned char d = at(i + 1);
        if (space(d) || (flow && (d == ',' || d == ']' || d == '}'))) return false;
        break;
      }
      case ',': case '?': case '[': case ']': case '{': case '}':
        if (flow) return false;  // they separate or open entries there
        break;
      case ' ':
        if (i + 1 < n && at(i + 1) == '#') return false;  // " #" starts a comment
        break;
      case 0xC2:
        // U+0080..U+009F (C1 controls) other than U+0085, as yaml-cpp has it; the quoted form
        // escapes U+0085 too.
        if (i + 1 < n && at(i + 1) >= 0x80 && at(i + 1) <= 0x9F && at(i + 1) != 0x85) return false;
        break;
      case 0xEF:
        if (i + 2 < n && at(i + 1) == 0xBB && at(i + 2) == 0xBF) return false;  // U+FEFF, a byte order mark
        break;
      default:
        if (c < 0x20 || c == 0x7F) return false;  // control characters, tab and line breaks
    }
  }
  return true;
}

void Writer::quoted(std::string_view s) {
  static constexpr char kHex[] = "0123456789abcdef";
  out_ += '"';
  const size_t n = s.size();
  size_t run = 0;  // start of the bytes not yet copied
  const auto escape = [&](size_t i, size_t len, std::string_view with) {
    out_.append(s.substr(run, i - run));
    out_.append(with);
    run = i + len;
  };
  const auto hex2 = [&](size_t i, size_t len, unsigned char c) {
    const char e[4] = {'\\', 'x', kHex[c >> 4], kHex[c & 15]};
    escape(i, len, std::string_view(e, 4));
  };
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    switch (c) {
      case '"': escape(i, 1, "\\\""); break;
      case '\\': escape(i, 1, "\\\\"); break;
      case '\n': escape(i, 1, "\\n"); break;
      case '\t': escape(i, 1, "\\t"); break;
      case '\r': escape(i, 1, "\\r"); break;
      case '\b': escape(i, 1, "\\b"); break;
      case '\f': escape(i, 1, "\\f"); break;
      default:
        if (c < 0x20 || c == 0x7F) {
          hex2(i, 1, c);  // other control characters as \xNN
        } else if (c == 0xC2 && i + 1 < n && static_cast<unsigned char>(s[i + 1]) >= 0x80 &&
                   static_cast<unsigned char>(s[i + 1]) <= 0xA0) {
          hex2(i, 2, static_cast<unsigned char>(s[i + 1]));  // U+0080..U+00A0 as \xNN (yaml-cpp's)
          ++i;
        } else if (c == 0xEF && s.substr(i, 3) == "\xEF\xBB\xBF") {
          escape(i, 3, "\\ufeff");  // a byte order mark
          i += 2;
        }
        // Other bytes, UTF-8 included, as they are.
    }
  }
  out_.append(s.substr(run));
  out_ += '"';
}

}  // namespace rs::yamlutil
