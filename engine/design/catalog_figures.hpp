// Internal to the catalogue's reader (catalog.cpp, catalog_figures.cpp): how one figure of an
// entry is written and checked — the units of the files, the figure grammar (NUMBER,
// {value, derived}, {rule}, not_published, not_read; see catalog.cpp's header comment), its
// ranges, the conversion to SI — and the fields every entry has (source, id, family).
#pragma once

#include "engine/design/catalog.hpp"
#include "engine/model/yaml_util.hpp"

#include <cstddef>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rs::catalog_figures {

using yamlutil::MapView;
using yamlutil::Reader;

// [SECTION] Units: factors from the files' units to SI.
inline constexpr double kRpm = 2.0 * std::numbers::pi / 60.0;              // rpm → rad/s
inline constexpr double kKgCm2 = 1e-4;                                     // kg·cm² → kg·m²
inline constexpr double kArcmin = std::numbers::pi / (180.0 * 60.0);       // arcmin → rad
inline constexpr double kPerArcmin = 1.0 / kArcmin;                        // N·m/arcmin → N·m/rad
inline constexpr double kMm = 1e-3;                                        // mm → m
inline constexpr double kKilo = 1e3;                                       // kN → N, kN·m → N·m

// One way a figure may be written: its key and the factor to SI.
struct Unit {
  const char* key;  // the key in the file
  double to_si;     // factor from the key's unit to SI
};

// What a figure is, how it may be written, and the range it must lie in (in the file's unit).
struct Figure {
  std::vector<Unit> units;  // alternative keys; exactly one must be present
  bool optional;            // may be not_published
  double lo;                // value must be > lo (or ≥ lo when lo_closed)
  bool lo_closed;           // lo itself allowed
  double hi;                // value must be ≤ hi
};

// How one figure came out of the file.
struct Read {
  enum class How { Missing, Invalid, Number, NotPublished, Rule } how = How::Missing;  // its form, or why not read
  double si = 0.0;          // the value in SI (Number)
  std::string key;          // the key used
  std::string rule;         // rule name (Rule)
  yamlutil::Node node;          // where it was written
  std::string note;         // the derived: / not_published: text
};

/// x formatted as the files write numbers.
std::string fmt(double x);

/// Reads the figures of one entry, recording every problem.
class EntryReader {
 public:
  /// Reads from the entry's map `v`, naming `element` in messages, appending notes to `notes`.
  EntryReader(Reader& r, MapView& v, std::string element, std::vector<FigureNote>& notes)
      : r_(r), v_(v), element_(std::move(element)), notes_(notes) {}

  /// The entry as messages name it ("motor 'x'").
  const std::string& element() const { return element_; }

  /// Reads a figure: checks the form, the range, converts to SI, records derived/not-published notes.
  Read figure(const Figure& f, std::optional<double> lo_override = std::nullopt);
  /// A figure that must be a number (published or derived by hand): rules are refused.
  Read number(const Figure& f);
  /// Records a rule's result as a derived figure.
  void ruled(const Read& x, const std::string& how);
  /// Records an error at `at`, naming the entry.
  void error(const yamlutil::Node& at, const std::string& message) { r_.error(at, element_, message); }

 private:
  /// Marks `out` invalid and returns it.
  Read invalid(Read& out);
  Reader& r_;                      ///< where errors go
  MapView& v_;                     ///< the entry's keys
  std::string element_;            ///< the entry as messages name it
  std::vector<FigureNote>& notes_; ///< the entry's notes on derived / not published figures
};

/// True when the figure was read as a number.
bool ok(const Read& x);
/// The figure in SI, 0 when it was not read as a number.
double si(const Read& x);

/// No upper bound, for Figure::hi.
inline constexpr double kInf = 1e300;
/// A torque [N·m] (ranges in the file's unit: wide enough for every real component, tight
/// enough to catch a unit slip).
Figure torque(const char* key, bool optional = false);
/// A speed [rpm], converted to rad/s.
Figure speedRpm(const char* key, bool optional = false);

/// The source: {document, page, url}.
void readSource(Reader& r, MapView& v, const std::string& element, CatalogSource& out);
/// A non-empty string field ("id", "family").
std::string readText(Reader& r, MapView& v, const char* key, const std::string& element);
/// The entry's id, read before the rest so messages can name it.
std::string entryElement(const yamlutil::Node& entry, const char* kind, size_t index);

}  // namespace rs::catalog_figures
