// The figure reader of the component catalogue (see catalog_figures.hpp): one figure of an
// entry read in any of its forms, checked against its range, converted to SI and noted when
// derived or not published; and the source, id and family every entry has.
#include "engine/design/catalog_figures.hpp"

#include <string>
#include <utility>

namespace rs::catalog_figures {

std::string fmt(double x) { return yamlutil::formatNumber(x); }

// Reads a figure: checks the form, the range, converts to SI, records derived/not-published notes.
Read EntryReader::figure(const Figure& f, std::optional<double> lo_override) {
  Read out;
  std::vector<const Unit*> present;
  for (const Unit& u : f.units)
    if (v_.has(u.key)) present.push_back(&u);
  if (present.empty()) {
    std::string keys;
    for (const Unit& u : f.units) keys += std::string(keys.empty() ? "" : " or ") + "'" + u.key + "'";
    r_.error(v_.node(), element_,
             "missing figure " + keys +
                 (f.optional ? " (write 'not_published' when the datasheet does not give it, 'not_read' "
                               "when it does but the copy read did not show it)"
                             : " (required: the sizing cannot do without it)"));
    out.how = Read::How::Invalid;
    return out;
  }
  if (present.size() > 1) {
    r_.error(*v_.find(present[1]->key), element_,
             std::string("'") + present[0]->key + "' and '" + present[1]->key +
                 "' give the same figure twice: keep one");
    out.how = Read::How::Invalid;
    return out;
  }
  const Unit& u = *present[0];
  const yamlutil::Node& n = *v_.find(u.key);
  out.key = u.key;
  out.node = n;
  std::optional<double> raw;
  if (n.isScalar() && (n.scalar() == "not_published" || n.scalar() == "not_read")) {
    out.how = Read::How::NotPublished;
    out.note = n.scalar() == "not_read" ? "published, but not in the copy read" : "not published";
  } else if (n.isMap()) {
    MapView m(r_, n, {"value", "derived", "rule", "not_published", "not_read"}, "figure '" + out.key + "'",
              element_);
    if (!m.ok()) return invalid(out);
    const yamlutil::Node* value = m.find("value");
    const yamlutil::Node* derived = m.find("derived");
    const yamlutil::Node* rule = m.find("rule");
    const yamlutil::Node* np = m.find("not_published");
    const yamlutil::Node* nr = m.find("not_read");
    if (np || nr) {
      if (value || derived || rule || (np && nr)) {
        r_.error(n, element_, "figure '" + out.key + "': not_published / not_read stands alone");
        return invalid(out);
      }
      const auto why = r_.string(np ? *np : *nr, np ? "not_published" : "not_read", element_);
      if (!why) return invalid(out);
      out.how = Read::How::NotPublished;
      out.note = (np ? "not published: " : "published, but not in the copy read: ") + *why;
    } else if (rule) {
      if (value) {
        r_.error(*value, element_, "figure '" + out.key + "': a rule computes the value; give no value");
        return invalid(out);
      }
      const auto name = r_.string(*rule, "rule", element_);
      if (!name) return invalid(out);
      out.how = Read::How::Rule;
      out.rule = *name;
      out.node = *rule;
      if (derived) {
        const auto text = r_.string(*derived, "derived", element_);
        if (!text) return invalid(out);
        out.note = *text;
      }
      return out;
    } else {
      if (!value || !derived) {
        r_.error(n, element_,
                 "figure '" + out.key +
                     "' written as a map must be {value: NUMBER, derived: HOW}, {rule: NAME} or "
                     "{not_published: WHY}");
        return invalid(out);
      }
      const auto text = r_.string(*derived, "derived", element_);
      if (!text || text->empty()) {
        if (text) r_.error(*derived, element_, "figure '" + out.key + "': 'derived' must say how");
        return invalid(out);
      }
      out.note = *text;
      raw = r_.number(*value, "figure '" + out.key + "'", element_);
      if (!raw) return invalid(out);
    }
  } else {
    raw = r_.number(n, "figure '" + out.key + "'", element_);
    if (!raw) return invalid(out);
  }
  if (out.how == Read::How::NotPublished) {
    if (!f.optional) {
      r_.error(n, element_,
               "figure '" + out.key +
                   "' is required and cannot be 'not_published' or 'not_read': derive it from published figures "
                   "({value: X, derived: HOW}) or leave the entry out");
      return invalid(out);
    }
    notes_.push_back({out.key, false, out.note});
    return out;
  }
  const double lo = lo_override.value_or(f.lo);
  const bool lo_ok = f.lo_closed ? *raw >= lo : *raw > lo;
  if (!lo_ok || *raw > f.hi) {
    r_.error(n, element_,
             "figure '" + out.key + "' = " + fmt(*raw) + " is out of range: it must lie in " +
                 (f.lo_closed ? "[" : "(") + fmt(lo) + ", " + fmt(f.hi) + "]");
    return invalid(out);
  }
  out.how = Read::How::Number;
  out.si = *raw * u.to_si;
  if (!out.note.empty()) notes_.push_back({out.key, true, out.note});
  return out;
}

// A figure that must be a number (published or derived by hand): rules are refused.
Read EntryReader::number(const Figure& f) {
  Read x = figure(f);
  if (x.how == Read::How::Rule) {
    r_.error(x.node, element_, "figure '" + x.key + "' has no rule '" + x.rule + "'; give {value: X, derived: HOW}");
    x.how = Read::How::Invalid;
  }
  return x;
}

// Records a rule's result as a derived figure.
void EntryReader::ruled(const Read& x, const std::string& how) {
  notes_.push_back({x.key, true, "rule " + x.rule + ": " + how + (x.note.empty() ? "" : " (" + x.note + ")")});
}

Read EntryReader::invalid(Read& out) {
  out.how = Read::How::Invalid;
  return out;
}

bool ok(const Read& x) { return x.how == Read::How::Number; }
double si(const Read& x) { return x.how == Read::How::Number ? x.si : 0.0; }

// Ranges in the file's unit: wide enough for every real component, tight enough to catch a unit slip.
Figure torque(const char* key, bool optional) { return {{{key, 1.0}}, optional, 0.0, false, 1e6}; }
Figure speedRpm(const char* key, bool optional) { return {{{key, kRpm}}, optional, 0.0, false, 1e5}; }

// The source: {document, page, url}.
void readSource(Reader& r, MapView& v, const std::string& element, CatalogSource& out) {
  const yamlutil::Node* n = v.find("source");
  if (!n) {
    r.error(v.node(), element, "missing 'source': every entry cites the datasheet its figures come from "
                               "({document: MANUFACTURER TITLE EDITION, page: PAGE OR TABLE})");
    return;
  }
  MapView s(r, *n, {"document", "page", "url"}, "source", element);
  if (!s.ok()) return;
  auto text = [&](const char* key, std::string& dst, bool required) {
    const yamlutil::Node* t = s.find(key);
    if (!t) {
      if (required) r.error(*n, element, std::string("source has no '") + key + "'");
      return;
    }
    const auto str = r.string(*t, std::string("source ") + key, element);
    if (!str) return;
    if (str->find_first_not_of(" \t") == std::string::npos) {
      r.error(*t, element, std::string("source ") + key + " is empty");
      return;
    }
    dst = *str;
  };
  text("document", out.document, true);
  text("page", out.page, true);
  text("url", out.url, false);
}

// A non-empty string field ("id", "family").
std::string readText(Reader& r, MapView& v, const char* key, const std::string& element) {
  const yamlutil::Node* n = v.find(key);
  if (!n) {
    r.error(v.node(), element, std::string("missing '") + key + "'");
    return {};
  }
  const auto s = r.string(*n, key, element);
  if (!s) return {};
  if (s->find_first_not_of(" \t") == std::string::npos) {
    r.error(*n, element, std::string("'") + key + "' is empty");
    return {};
  }
  return *s;
}

// The entry's id, read before the rest so messages can name it.
std::string entryElement(const yamlutil::Node& entry, const char* kind, size_t index) {
  if (entry.isMap()) {
    const yamlutil::Node id = entry["id"];
    if (id && id.isScalar() && !id.scalar().empty()) return std::string(kind) + " '" + id.scalar() + "'";
  }
  return std::string(kind) + " #" + std::to_string(index + 1);
}

}  // namespace rs::catalog_figures
