// Reading scene YAML with diagnostics, and writing numbers that read back exactly.
#include "engine/model/yaml_util.hpp"

#include "engine/model/text_check.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace rs::yamlutil {

SourceMark markOf(const Node& node, const std::string& file) {
  SourceMark m;
  m.file = file;
  m.line = node.line();
  m.column = node.column();
  return m;
}

std::string_view formatNumberInto(double x, char (&buf)[32]) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  if (x == 0.0) return std::signbit(x) ? "-0.0" : "0";
  // Shortest representation that round-trips (to_chars without a precision), at most 24
  // characters ("-2.2250738585072014e-308").
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string_view(buf, static_cast<size_t>(res.ptr - buf));
}

std::string formatNumber(double x) {
  char buf[32];
  return std::string(formatNumberInto(x, buf));
}

std::optional<double> parseNumber(const std::string& text) {
  std::string t = text;
  bool negative = false;
  size_t start = 0;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
    negative = t[0] == '-';
    start = 1;
  }
  const std::string body = t.substr(start);
  if (body == ".inf" || body == ".Inf" || body == ".INF" || body == "inf") {
    const double inf = std::numeric_limits<double>::infinity();
    return negative ? -inf : inf;
  }
  if (body.empty() || body[0] == '+' || body[0] == '-') return std::nullopt;
  double v = 0.0;
  const char* first = body.data();
  const char* last = body.data() + body.size();
  const auto res = std::from_chars(first, last, v);
  // from_chars also accepts "inf"/"nan" spellings; a number in a file must be decimal.
  if (res.ec != std::errc() || res.ptr != last || !std::isfinite(v)) return std::nullopt;
  return negative ? -v : v;
}

void Reader::error(const Node& at, const std::string& element, const std::string& message) {
  errors_.push_back({mark(at), element, message});
}

std::optional<std::string> Reader::string(const Node& node, const std::string& what, const std::string& element) {
  if (!node.isScalar()) {
    error(node, element, what + " must be a string");
    return std::nullopt;
  }
  return node.scalar();
}

std::optional<double> Reader::number(const Node& node, const std::string& what, const std::string& element,
                                     bool allow_infinite) {
  if (node.isScalar()) {
    const std::optional<double> v = parseNumber(node.scalar());
    if (v && (allow_infinite || std::isfinite(*v))) return v;
    error(node, element, what + (v ? " must be finite" : " must be a number") + ", got '" + node.scalar() + "'");
    return std::nullopt;
  }
  error(node, element, what + " must be a number");
  return std::nullopt;
}

std::optional<double> Reader::angle(const Node& node, const std::string& what, const std::string& element,
                                    bool deg, bool allow_infinite) {
  if (node.isMap()) {
    // {deg: x}: the only key allowed in an angle map.
    MapView m(*this, node, {"deg"}, what, element);
    const Node* d = m.find("deg");
    if (!m.ok()) return std::nullopt;
    if (!d) {
      error(node, element, what + " written as a map must be {deg: NUMBER}");
      return std::nullopt;
    }
    const std::optional<double> v = number(*d, what, element, allow_infinite);
    if (!v) return std::nullopt;
    return degToRad(*v);
  }
  const std::optional<double> v = number(node, what, element, allow_infinite);
  if (!v) return std::nullopt;
  return deg ? degToRad(*v) : *v;
}

std::optional<std::vector<double>> Reader::numbers(const Node& node, size_t n, const std::string& what,
                                                   const std::string& element) {
  if (!node.isSequence() || node.size() != n) {
    error(node, element, what + " must be a list of " + std::to_string(n) + " numbers");
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (size_t i = 0; i < n; ++i) {
    const std::optional<double> v = number(node[i], what, element);
    ok = ok && v.has_value();
    out.push_back(v.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<Vec3> Reader::vec3(const Node& node, const std::string& what, const std::string& element) {
  const auto v = numbers(node, 3, what, element);
  if (!v) return std::nullopt;
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<Vec3> Reader::position(const Node& node, const std::string& what, const std::string& element) {
  const auto v = vec3(node, what, element);
  if (!v) return std::nullopt;
  if (v->cwiseAbs().maxCoeff() > kMaxCoordinate) {
    error(node, element,
          what + " [" + formatNumber(v->x()) + ", " + formatNumber(v->y()) + ", " + formatNumber(v->z()) +
              "] is out of range: each coordinate must lie within ±" + formatNumber(kMaxCoordinate) + " m");
    return std::nullopt;
  }
  return v;
}

std::optional<Vec3> Reader::angles3(const Node& node, const std::string& what, const std::string& element,
                                    bool deg) {
  if (node.isMap()) {
    // {deg: [a, b, c]}
    MapView m(*this, node, {"deg"}, what, element);
    const Node* d = m.find("deg");
    if (!m.ok()) return std::nullopt;
    if (!d) {
      error(node, element, what + " written as a map must be {deg: [A, B, C]}");
      return std::nullopt;
    }
    const std::optional<Vec3> v = vec3(*d, what, element);
    if (!v) return std::nullopt;
    return Vec3(degToRad(v->x()), degToRad(v->y()), degToRad(v->z()));
  }
  if (!node.isSequence() || node.size() != 3) {
    error(node, element, what + " must be a list of 3 angles");
    return std::nullopt;
  }
  Vec3 out;
  bool ok = true;
  for (size_t i = 0; i < 3; ++i) {
    const std::optional<double> a = angle(node[i], what, element, deg);
    ok = ok && a.has_value();
    out[static_cast<int>(i)] = a.value_or(0.0);
  }
  if (!ok) return std::nullopt;
  return out;
}

MapView::MapView(Reader& reader, const Node& map, const std::vector<std::string>& allowed,
                 const std::string& context, const std::string& element)
    : map_(map) {
  if (!map.isMap()) {
    reader.error(map, element, context + " must be a map of keys and values");
    return;
  }
  ok_ = true;
  for (const Entry e : map.entries()) {
    const Node key = e.first;
    if (!key.isScalar()) {
      reader.error(key, element, "a key in " + context + " must be a plain word");
      continue;
    }
    const std::string& k = key.scalar();
    bool known = false;
    for (const std::string& a : allowed) known = known || a == k;
    if (!known) {
      const std::string s = didYouMean(k, allowed);
      reader.error(
          key, element,
          "unknown key '" + k + "' in " + context + (s.empty() ? std::string() : " (did you mean '" + s + "'?)"));
      continue;
    }
    if (find(k)) {
      reader.error(key, element, "key '" + k + "' given twice in " + context);
      continue;
    }
    entries_.emplace_back(&k, e.second);
  }
}

const Node* MapView::find(const std::string& key) const {
  for (const auto& [k, v] : entries_)
    if (*k == key) return &v;
  return nullptr;
}

}  // namespace rs::yamlutil
