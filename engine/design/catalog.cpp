// Reading the component catalogue (assets/catalog/*.yaml): servo motors, reducers, bearings.
//
// Every figure is written in the unit its datasheet uses, named in its key (rated_torque_Nm,
// max_speed_rpm, rotor_inertia_kgcm2, K1_Nm_per_arcmin, ...), and converted to SI here. A figure
// is one of
//   NUMBER                              published as it stands;
//   {value: NUMBER, derived: TEXT}      computed by hand from published figures, TEXT says how;
//   {rule: NAME}                        computed here by a named rule from the entry's published
//                                       figures (the rules are below and in assets/catalog/README.md);
//   not_published | {not_published: TEXT}   the datasheet does not give it (optional figures only);
//   not_read | {not_read: TEXT}         the datasheet gives it but the copy read did not show it
//                                       (optional figures only; value 0, noted like not_published).
// Every schema key must be present: a figure is never missing in silence.
//
// catalog_figures.cpp reads one figure in these forms (and the source, id, family of every
// entry); here: the torque–speed envelopes, each kind of entry, the files, the queries.
#include "engine/design/catalog.hpp"

#include "engine/design/catalog_figures.hpp"
#include "engine/model/text_check.hpp"
#include "engine/model/yaml_util.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>

namespace rs {

namespace fs = std::filesystem;
using yamlutil::MapView;
using yamlutil::Reader;

const char* toString(ReducerKind kind) {
  switch (kind) {
    case ReducerKind::StrainWave: return "strain_wave";
    case ReducerKind::Cycloidal: return "cycloidal";
    case ReducerKind::Planetary: return "planetary";
  }
  return "?";
}

const char* toString(BearingKind kind) {
  switch (kind) {
    case BearingKind::CrossRoller: return "cross_roller";
    case BearingKind::AngularContactPair: return "angular_contact_pair";
  }
  return "?";
}

const ServoMotor* Catalog::findMotor(const std::string& id) const {
  for (const ServoMotor& m : motors)
    if (m.id == id) return &m;
  return nullptr;
}

const Reducer* Catalog::findReducer(const std::string& id) const {
  for (const Reducer& r : reducers)
    if (r.id == id) return &r;
  return nullptr;
}

const Bearing* Catalog::findBearing(const std::string& id) const {
  for (const Bearing& b : bearings)
    if (b.id == id) return &b;
  return nullptr;
}

namespace {

using namespace catalog_figures;  // the figure reader (catalog_figures.cpp)

// [SECTION] Torque–speed envelopes.
//
// A list [[rpm, Nm], ...] of published points, {points: [...], derived: HOW} of points read or
// computed by hand, or {rule: chord}: the lower bound of a concave curve through the published
// corner points: (0, T0), (n_N, M_N), (n_max, 0) with T0 = M0 (continuous) or M_max (peak). A
// servo motor's continuous and peak curves are flat or falling with growing slope (concave), so
// the chords through points on or under them lie on or under them: the rule never promises more
// than the motor gives.
std::vector<TorqueSpeedPoint> readEnvelope(Reader& r, MapView& v, EntryReader& e, const char* key, double t0,
                                           const ServoMotor& m, std::vector<FigureNote>& notes, bool& good) {
  std::vector<TorqueSpeedPoint> out;
  const yamlutil::Node* n = v.find(key);
  if (!n) {
    e.error(v.node(), std::string("missing figure '") + key +
                          "' (a list [[rpm, Nm], ...], {points: [...], derived: HOW} or {rule: chord})");
    good = false;
    return out;
  }
  yamlutil::Node list = *n;
  std::string note;
  if (n->isMap()) {
    MapView mv(r, *n, {"points", "derived", "rule"}, std::string("envelope '") + key + "'", e.element());
    if (!mv.ok()) {
      good = false;
      return out;
    }
    if (const yamlutil::Node* rule = mv.find("rule")) {
      const auto name = r.string(*rule, "rule", e.element());
      if (!name) {
        good = false;
        return out;
      }
      if (*name != "chord") {
        e.error(*rule, std::string("envelope '") + key + "': unknown rule '" + *name + "' (the rule is 'chord')");
        good = false;
        return out;
      }
      if (mv.has("points")) {
        e.error(*rule, std::string("envelope '") + key + "': a rule computes the points; give no points");
        good = false;
        return out;
      }
      if (t0 <= 0.0 || m.rated_torque <= 0.0 || m.rated_speed <= 0.0 || m.max_speed <= 0.0) {
        good = false;  // the figures it needs were refused already
        return out;
      }
      out.push_back({0.0, t0});
      out.push_back({m.rated_speed, std::min(m.rated_torque, t0)});
      if (m.max_speed > m.rated_speed) out.push_back({m.max_speed, 0.0});
      notes.push_back({key, true,
                       "rule chord: (0, " + fmt(t0) + " N·m), (n_N, M_N), (n_max, 0): the lower bound of a concave "
                       "curve through the published corner points"});
      return out;
    }
    const yamlutil::Node* pts = mv.find("points");
    const yamlutil::Node* how = mv.find("derived");
    if (!pts || !how) {
      e.error(*n, std::string("envelope '") + key + "' written as a map must be {points: [...], derived: HOW} "
                                                    "or {rule: chord}");
      good = false;
      return out;
    }
    const auto text = r.string(*how, "derived", e.element());
    if (!text) {
      good = false;
      return out;
    }
    note = *text;
    list = *pts;
  }
  if (!list.isSequence() || list.size() < 2) {
    e.error(list, std::string("envelope '") + key + "' must be a list of at least two [rpm, Nm] points");
    good = false;
    return out;
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const auto p = r.numbers(list[i], 2, std::string("envelope '") + key + "' point", e.element());
    if (!p) {
      good = false;
      continue;
    }
    const double rpm = (*p)[0], nm = (*p)[1];
    if (rpm < 0.0 || nm < 0.0 || nm > 1e6 || rpm > 1e5) {
      e.error(list[i], std::string("envelope '") + key + "' point [" + fmt(rpm) + ", " + fmt(nm) +
                           "] is out of range: speed and torque must not be negative");
      good = false;
      continue;
    }
    if (!out.empty() && rpm * kRpm <= out.back().speed) {
      e.error(list[i], std::string("envelope '") + key + "': speeds must increase from point to point (" +
                           fmt(rpm) + " rpm after " + fmt(out.back().speed / kRpm) + " rpm)");
      good = false;
      continue;
    }
    out.push_back({rpm * kRpm, nm});
  }
  if (good && m.max_speed > 0.0 && out.back().speed > m.max_speed * (1.0 + 1e-12)) {
    e.error(list, std::string("envelope '") + key + "' reaches " + fmt(out.back().speed / kRpm) +
                      " rpm, beyond max_speed_rpm");
    good = false;
  }
  if (!note.empty()) notes.push_back({key, true, note});
  return out;
}

// [SECTION] Servo motors.
const std::vector<std::string> kMotorKeys = {
    "id", "family", "source", "rated_torque_Nm", "stall_torque_Nm", "peak_torque_Nm", "rated_speed_rpm",
    "max_speed_rpm", "rotor_inertia_kgcm2", "torque_constant_Nm_per_A", "winding_resistance_ohm", "mass_kg",
    "cost", "continuous_envelope_rpm_Nm", "peak_envelope_rpm_Nm"};

std::optional<ServoMotor> readMotor(Reader& r, const yamlutil::Node& node, size_t index) {
  const std::string element = entryElement(node, "motor", index);
  const size_t errors = r.errorCount();
  ServoMotor m;
  m.mark = r.mark(node);
  MapView v(r, node, kMotorKeys, element, element);
  if (!v.ok()) return std::nullopt;
  m.id = readText(r, v, "id", element);
  m.family = readText(r, v, "family", element);
  readSource(r, v, element, m.source);
  EntryReader e(r, v, element, m.notes);
  const Read rated = e.number(torque("rated_torque_Nm"));
  const Read peak = e.number(torque("peak_torque_Nm"));
  Read stall = e.figure(torque("stall_torque_Nm"));
  m.rated_torque = si(rated);
  m.peak_torque = si(peak);
  if (stall.how == Read::How::Rule) {
    // rule rated_torque: M0 = M_N, the least a motor gives at standstill that gives M_N at n_N.
    if (stall.rule != "rated_torque") {
      e.error(stall.node, "stall_torque_Nm: unknown rule '" + stall.rule + "' (the rule is 'rated_torque')");
    } else if (ok(rated)) {
      m.stall_torque = m.rated_torque;
      e.ruled(stall, "M0 = M_N (continuous torque at standstill is at least that at rated speed)");
    }
  } else {
    m.stall_torque = si(stall);
  }
  m.rated_speed = si(e.number(speedRpm("rated_speed_rpm")));
  const Read maxs = e.number(speedRpm("max_speed_rpm"));
  m.max_speed = si(maxs);
  m.rotor_inertia = si(e.number({{{"rotor_inertia_kgcm2", kKgCm2}}, false, 0.0, false, 1e5}));
  m.torque_constant = si(e.number({{{"torque_constant_Nm_per_A", 1.0}}, true, 0.0, false, 1e3}));
  m.winding_resistance = si(e.number({{{"winding_resistance_ohm", 1.0}}, true, 0.0, false, 1e4}));
  m.mass = si(e.number({{{"mass_kg", 1.0}}, true, 0.0, false, 1e4}));
  if (v.has("cost")) m.cost = si(e.number({{{"cost", 1.0}}, false, 0.0, true, kInf}));
  if (r.errorCount() == errors) {
    // M_N ≤ M0 ≤ M_max and n_N ≤ n_max, as on every datasheet.
    if (m.stall_torque < m.rated_torque)
      e.error(stall.node, "stall torque " + fmt(m.stall_torque) + " N·m is below the rated torque " +
                              fmt(m.rated_torque) + " N·m");
    if (m.peak_torque < m.stall_torque)
      e.error(peak.node, "peak torque " + fmt(m.peak_torque) + " N·m is below the stall torque " +
                             fmt(m.stall_torque) + " N·m");
    if (m.max_speed < m.rated_speed)
      e.error(maxs.node, "max speed " + fmt(m.max_speed / kRpm) + " rpm is below the rated speed " +
                             fmt(m.rated_speed / kRpm) + " rpm");
  }
  bool good = r.errorCount() == errors;
  m.continuous = readEnvelope(r, v, e, "continuous_envelope_rpm_Nm", m.stall_torque, m, m.notes, good);
  m.peak = readEnvelope(r, v, e, "peak_envelope_rpm_Nm", m.peak_torque, m, m.notes, good);
  if (r.errorCount() != errors) return std::nullopt;
  return m;
}

// [SECTION] Reducers.
const std::vector<std::string> kReducerKeys = {
    "id", "family", "kind", "source", "ratio", "rated_torque_Nm", "peak_torque_Nm", "momentary_torque_Nm",
    "rated_input_speed_rpm", "rated_output_speed_rpm", "max_input_speed_rpm", "max_output_speed_rpm",
    "average_torque_limit_Nm", "efficiency", "reverse_efficiency", "no_load_torque_Nm", "no_load_torque_output_Nm",
    "input_inertia_kgcm2",
    "stiffness", "lost_motion_arcmin", "rated_life_h", "life_exponent", "mass_kg", "cost"};

const std::vector<std::string> kStiffnessKeys = {
    "K_Nm_per_arcmin", "K_Nm_per_rad", "K1_Nm_per_arcmin", "K1_Nm_per_rad", "K2_Nm_per_arcmin", "K2_Nm_per_rad",
    "K3_Nm_per_arcmin", "K3_Nm_per_rad", "T1_Nm", "T2_Nm"};

// K, K1, K2 or K3 in N·m/arcmin (RV, planetary datasheets) or N·m/rad (strain-wave: "×10^4 N·m/rad").
Figure stiffnessFigure(const char* per_arcmin, const char* per_rad) {
  return {{{per_arcmin, kPerArcmin}, {per_rad, 1.0}}, false, 0.0, false, 1e12};
}

// stiffness: {K1_..., K2_..., K3_..., T1_Nm, T2_Nm} (piecewise, strain-wave and RV datasheets) or
// {K_...} (one slope: K1 = K2 = K3, T1 = T2 = 0).
void readStiffness(Reader& r, MapView& v, const std::string& element, Reducer& red) {
  const yamlutil::Node* n = v.find("stiffness");
  if (!n) {
    r.error(v.node(), element, "missing figure 'stiffness' ({K1_Nm_per_arcmin, K2_..., K3_..., T1_Nm, T2_Nm} or "
                               "{K_Nm_per_arcmin: X})");
    return;
  }
  // The whole figure not given: not_published / not_read, or {not_published: WHY} / {not_read: WHY}.
  if (n->isScalar() && (n->scalar() == "not_published" || n->scalar() == "not_read")) {
    red.notes.push_back({"stiffness", false,
                         n->scalar() == "not_read" ? "published, but not in the copy read" : "not published"});
    return;
  }
  const yamlutil::Entry first = n->isMap() && n->size() == 1 ? *n->entries().begin() : yamlutil::Entry{};
  const std::string only = first.first.scalar();  // the one key, or ""

  if (only == "not_published" || only == "not_read") {
    const bool np = only == "not_published";
    const auto why = r.string(first.second, np ? "not_published" : "not_read", element);
    if (why)
      red.notes.push_back(
          {"stiffness", false, (np ? "not published: " : "published, but not in the copy read: ") + *why});
    return;
  }
  MapView s(r, *n, kStiffnessKeys, "stiffness", element);
  if (!s.ok()) return;
  EntryReader e(r, s, element, red.notes);
  const bool single = s.has("K_Nm_per_arcmin") || s.has("K_Nm_per_rad");
  PiecewiseStiffness& k = red.stiffness;
  if (single) {
    for (const char* other : {"K1_Nm_per_arcmin", "K1_Nm_per_rad", "K2_Nm_per_arcmin", "K2_Nm_per_rad",
                              "K3_Nm_per_arcmin", "K3_Nm_per_rad", "T1_Nm", "T2_Nm"})
      if (const yamlutil::Node* o = s.find(other))
        r.error(*o, element, std::string("stiffness: '") + other + "' with a single slope K: give one form");
    const Read one = e.number(stiffnessFigure("K_Nm_per_arcmin", "K_Nm_per_rad"));
    k.k1 = k.k2 = k.k3 = si(one);
    return;
  }
  const Read k1 = e.number(stiffnessFigure("K1_Nm_per_arcmin", "K1_Nm_per_rad"));
  const Read k2 = e.number(stiffnessFigure("K2_Nm_per_arcmin", "K2_Nm_per_rad"));
  const Read k3 = e.number(stiffnessFigure("K3_Nm_per_arcmin", "K3_Nm_per_rad"));
  const Read t1 = e.number(torque("T1_Nm"));
  const Read t2 = e.number(torque("T2_Nm"));
  k.k1 = si(k1), k.k2 = si(k2), k.k3 = si(k3), k.t1 = si(t1), k.t2 = si(t2);
  if (ok(t1) && ok(t2) && k.t2 <= k.t1)
    r.error(t2.node, element, "stiffness: T2 = " + fmt(k.t2) + " N·m must exceed T1 = " + fmt(k.t1) + " N·m");
}

std::optional<Reducer> readReducer(Reader& r, const yamlutil::Node& node, size_t index) {
  const std::string element = entryElement(node, "reducer", index);
  const size_t errors = r.errorCount();
  Reducer red;
  red.mark = r.mark(node);
  MapView v(r, node, kReducerKeys, element, element);
  if (!v.ok()) return std::nullopt;
  red.id = readText(r, v, "id", element);
  red.family = readText(r, v, "family", element);
  const std::string kind = readText(r, v, "kind", element);
  if (kind == "strain_wave") red.kind = ReducerKind::StrainWave;
  else if (kind == "cycloidal") red.kind = ReducerKind::Cycloidal;
  else if (kind == "planetary") red.kind = ReducerKind::Planetary;
  else if (!kind.empty())
    r.error(*v.find("kind"), element, "kind '" + kind + "' is none of strain_wave, cycloidal, planetary" +
                                          [&] {
                                            const std::string s =
                                                didYouMean(kind, {"strain_wave", "cycloidal", "planetary"});
                                            return s.empty() ? std::string() : " (did you mean '" + s + "'?)";
                                          }());
  readSource(r, v, element, red.source);
  EntryReader e(r, v, element, red.notes);
  const Read ratio = e.number({{{"ratio", 1.0}}, false, 1.0, true, 1e5});
  red.ratio = si(ratio);
  const Read rated = e.number(torque("rated_torque_Nm"));
  const Read peak = e.number(torque("peak_torque_Nm"));
  const Read momentary = e.number(torque("momentary_torque_Nm"));
  red.rated_torque = si(rated), red.peak_torque = si(peak), red.momentary_torque = si(momentary);
  if (v.has("average_torque_limit_Nm")) {
    const Read avg = e.number(torque("average_torque_limit_Nm", true));
    red.average_torque_limit = si(avg);
    if (ok(avg) && ok(rated) && ok(peak) && (red.average_torque_limit < red.rated_torque ||
                                              red.average_torque_limit > red.peak_torque))
      e.error(avg.node, "average torque limit " + fmt(red.average_torque_limit) +
                            " N·m must lie between the rated and the peak torque");
  }
  // Speeds: at the input, or at the output as RV datasheets give them (× ratio).
  const double n_out = ok(ratio) ? red.ratio : 0.0;
  const Figure rated_speed{{{"rated_input_speed_rpm", kRpm}, {"rated_output_speed_rpm", kRpm * n_out}},
                           false, 0.0, false, 1e5};
  const Figure max_speed{{{"max_input_speed_rpm", kRpm}, {"max_output_speed_rpm", kRpm * n_out}},
                         false, 0.0, false, 1e5};
  const Read rs_ = e.number(rated_speed);
  const Read ms_ = e.number(max_speed);
  red.rated_input_speed = si(rs_), red.max_input_speed = si(ms_);
  const Read eta = e.number({{{"efficiency", 1.0}}, true, 0.0, false, 1.0});
  red.efficiency = si(eta);
  Read rev = e.figure({{{"reverse_efficiency", 1.0}}, true, 0.0, false, 1.0});
  if (rev.how == Read::How::Rule) {
    // rule equal_loss: backwards the mesh loses the same share of the power it passes on,
    // η' = 2 − 1/η (the same friction loss (1 − η)/η of the output power, now taken from the input).
    if (rev.rule != "equal_loss") {
      e.error(rev.node, "reverse_efficiency: unknown rule '" + rev.rule + "' (the rule is 'equal_loss')");
    } else if (eta.how == Read::How::NotPublished) {
      e.error(rev.node, "reverse_efficiency: rule equal_loss needs the efficiency, which is not given");
    } else if (ok(eta)) {
      red.reverse_efficiency = 2.0 - 1.0 / red.efficiency;
      if (red.reverse_efficiency <= 0.0)
        e.error(rev.node, "reverse_efficiency: rule equal_loss gives η' = 2 − 1/η = " +
                              fmt(red.reverse_efficiency) +
                              " ≤ 0 for η = " + fmt(red.efficiency) + " (self-locking): give the figure");
      else
        e.ruled(rev, "η' = 2 − 1/η from the published efficiency η = " + fmt(red.efficiency));
    }
  } else {
    red.reverse_efficiency = si(rev);
  }
  const Figure no_load{{{"no_load_torque_Nm", 1.0}, {"no_load_torque_output_Nm", n_out > 0 ? 1.0 / n_out : 0.0}},
                       true, 0.0, false, 1e4};
  red.no_load_torque = si(e.number(no_load));
  red.input_inertia = si(e.number({{{"input_inertia_kgcm2", kKgCm2}}, true, 0.0, false, 1e5}));
  readStiffness(r, v, element, red);
  red.lost_motion = si(e.number({{{"lost_motion_arcmin", kArcmin}}, true, 0.0, true, 600.0}));
  const Read life = e.number({{{"rated_life_h", 1.0}}, true, 0.0, false, 1e7});
  red.rated_life = si(life);
  const Read pexp = e.number({{{"life_exponent", 1.0}}, true, 1.0, true, 10.0});
  red.life_exponent = si(pexp);  // 0: not published
  if (ok(pexp) && life.how == Read::How::NotPublished)
    e.error(pexp.node, "life_exponent without rated_life_h: the exponent scales the rated life");
  red.mass = si(e.number({{{"mass_kg", 1.0}}, true, 0.0, false, 1e4}));
  if (v.has("cost")) red.cost = si(e.number({{{"cost", 1.0}}, false, 0.0, true, kInf}));
  if (r.errorCount() == errors) {
    // T_rated ≤ T_peak ≤ T_momentary, n_rated ≤ n_max.
    if (red.peak_torque < red.rated_torque)
      e.error(peak.node, "peak torque " + fmt(red.peak_torque) + " N·m is below the rated torque " +
                             fmt(red.rated_torque) + " N·m");
    if (red.momentary_torque < red.peak_torque)
      e.error(momentary.node, "momentary torque " + fmt(red.momentary_torque) + " N·m is below the peak torque " +
                                  fmt(red.peak_torque) + " N·m");
    if (red.max_input_speed < red.rated_input_speed)
      e.error(ms_.node, "max input speed " + fmt(red.max_input_speed / kRpm) + " rpm is below the rated input speed " +
                            fmt(red.rated_input_speed / kRpm) + " rpm");
  }
  if (r.errorCount() != errors) return std::nullopt;
  return red;
}

// [SECTION] Bearings.
const std::vector<std::string> kBearingKeys = {
    "id", "family", "kind", "source", "dynamic_load_N", "dynamic_load_kN", "static_load_N", "static_load_kN",
    "permissible_moment_Nm", "permissible_moment_kNm", "pitch_diameter_mm", "bore_mm", "outer_diameter_mm",
    "width_mm", "mass_kg"};

std::optional<Bearing> readBearing(Reader& r, const yamlutil::Node& node, size_t index) {
  const std::string element = entryElement(node, "bearing", index);
  const size_t errors = r.errorCount();
  Bearing b;
  b.mark = r.mark(node);
  MapView v(r, node, kBearingKeys, element, element);
  if (!v.ok()) return std::nullopt;
  b.id = readText(r, v, "id", element);
  b.family = readText(r, v, "family", element);
  const std::string kind = readText(r, v, "kind", element);
  if (kind == "cross_roller") b.kind = BearingKind::CrossRoller;
  else if (kind == "angular_contact_pair") b.kind = BearingKind::AngularContactPair;
  else if (!kind.empty())
    r.error(*v.find("kind"), element, "kind '" + kind + "' is none of cross_roller, angular_contact_pair");
  readSource(r, v, element, b.source);
  EntryReader e(r, v, element, b.notes);
  const Read c = e.number({{{"dynamic_load_N", 1.0}, {"dynamic_load_kN", kKilo}}, false, 0.0, false, 1e8});
  const Read c0 = e.number({{{"static_load_N", 1.0}, {"static_load_kN", kKilo}}, false, 0.0, false, 1e8});
  b.dynamic_load = si(c), b.static_load = si(c0);
  b.permissible_moment =
      si(e.number({{{"permissible_moment_Nm", 1.0}, {"permissible_moment_kNm", kKilo}}, true, 0.0, false, 1e8}));
  const Figure mm_opt = {{{"", kMm}}, true, 0.0, false, 1e5};
  auto length = [&](const char* key) {
    Figure f = mm_opt;
    f.units = {{key, kMm}};
    return si(e.number(f));
  };
  b.pitch_diameter = length("pitch_diameter_mm");
  b.bore_diameter = length("bore_mm");
  b.outer_diameter = length("outer_diameter_mm");
  b.width = length("width_mm");
  b.mass = si(e.number({{{"mass_kg", 1.0}}, true, 0.0, false, 1e4}));
  if (r.errorCount() == errors && b.bore_diameter > 0.0 && b.outer_diameter > 0.0 &&
      b.outer_diameter <= b.bore_diameter)
    e.error(*v.find("outer_diameter_mm"), "outer diameter must exceed the bore");
  if (r.errorCount() != errors) return std::nullopt;
  return b;
}

// [SECTION] Files.
std::optional<yamlutil::Document> parseFile(const std::string& path, std::vector<Diagnostic>& errors) {
  SourceMark m;
  m.file = path;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    errors.push_back({m, "", "cannot open file '" + path + "': " + std::strerror(errno)});
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  if (const size_t bad = firstInvalidUtf8(all); bad != std::string::npos) {
    const TextPosition at = positionOf(all, bad);
    m.line = at.line;
    m.column = at.column;
    errors.push_back({m, "", "invalid UTF-8 (" + describeByte(static_cast<unsigned char>(all[bad])) +
                                 "): a catalogue file must be UTF-8 text"});
    return std::nullopt;
  }
  try {
    yamlutil::Document doc = yamlutil::Document::parse(all);
    if (doc.root().isNull()) {
      errors.push_back({m, "", "file is empty; a catalogue file is a map with motors:, reducers: and/or bearings:"});
      return std::nullopt;
    }
    return doc;
  } catch (const yamlutil::ParseError& e) {
    m.line = e.line;
    m.column = e.column;
    errors.push_back({m, "", std::string("malformed YAML: ") + e.what()});
  }
  return std::nullopt;
}

template <class Entry, class ReadFn>
void readList(Reader& r, MapView& v, const char* key, const char* kind, std::vector<Entry>& out, ReadFn read) {
  const yamlutil::Node* list = v.find(key);
  if (!list) return;
  if (!list->isSequence()) {
    r.error(*list, "", std::string("'") + key + "' must be a list of " + kind + " entries");
    return;
  }
  for (size_t i = 0; i < list->size(); ++i)
    if (auto entry = read(r, (*list)[i], i)) out.push_back(std::move(*entry));
}

}  // namespace

Catalog loadCatalog(const std::string& directory) {
  std::vector<Diagnostic> errors;
  Catalog cat;
  std::vector<std::string> files;
  std::error_code ec;
  SourceMark dir_mark;
  dir_mark.file = directory;
  if (!fs::is_directory(directory, ec)) {
    errors.push_back({dir_mark, "", "catalogue folder '" + directory + "' does not exist or is not a folder"});
    throw SceneError(std::move(errors));
  }
  for (const auto& f : fs::directory_iterator(directory, ec))
    if (f.path().extension() == ".yaml" && f.is_regular_file(ec)) files.push_back(f.path().string());
  if (ec) errors.push_back({dir_mark, "", "cannot list catalogue folder '" + directory + "': " + ec.message()});
  std::sort(files.begin(), files.end());  // one order on every machine
  if (files.empty() && errors.empty())
    errors.push_back({dir_mark, "", "catalogue folder '" + directory + "' holds no *.yaml file"});
  for (const std::string& path : files) {
    cat.files.push_back(path);
    const std::optional<yamlutil::Document> doc = parseFile(path, errors);
    if (!doc) continue;
    const std::optional<yamlutil::Node> root = doc->root();
    Reader r(path, errors);
    MapView v(r, *root, {"motors", "reducers", "bearings"}, "catalogue file", "");
    if (!v.ok()) continue;
    if (!v.has("motors") && !v.has("reducers") && !v.has("bearings"))
      r.error(*root, "", "a catalogue file holds motors:, reducers: and/or bearings:");
    readList(r, v, "motors", "motor", cat.motors, readMotor);
    readList(r, v, "reducers", "reducer", cat.reducers, readReducer);
    readList(r, v, "bearings", "bearing", cat.bearings, readBearing);
  }
  // Ids are unique over the whole catalogue: a scene names an entry by id alone.
  std::map<std::string, SourceMark> seen;
  auto unique = [&](const std::string& id, const SourceMark& mark, const char* kind) {
    if (id.empty()) return;
    auto [it, fresh] = seen.emplace(id, mark);
    if (!fresh)
      errors.push_back({mark, std::string(kind) + " '" + id + "'",
                        "duplicate id '" + id + "': first at " + it->second.file + ":" +
                            std::to_string(it->second.line)});
  };
  for (const ServoMotor& m : cat.motors) unique(m.id, m.mark, "motor");
  for (const Reducer& x : cat.reducers) unique(x.id, x.mark, "reducer");
  for (const Bearing& b : cat.bearings) unique(b.id, b.mark, "bearing");
  if (!errors.empty()) throw SceneError(std::move(errors));
  return cat;
}

std::string defaultCatalogDirectory() {
  std::error_code ec;
  if (const char* env = std::getenv("RSTATION_CATALOG"); env && *env) return env;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const fs::path& rel : {fs::path("../../assets/catalog"), fs::path("../share/rstation/catalog")}) {
      const fs::path dir = (exe.parent_path() / rel).lexically_normal();
      if (fs::is_directory(dir, ec)) return dir.string();
    }
  }
#ifdef RSTATION_CATALOG_SOURCE_DIR
  return RSTATION_CATALOG_SOURCE_DIR;
#else
  return "assets/catalog";
#endif
}

const Catalog& defaultCatalog() {
  static std::mutex lock;
  static std::optional<Catalog> cat;
  std::lock_guard<std::mutex> guard(lock);
  if (!cat) cat = loadCatalog(defaultCatalogDirectory());
  return *cat;
}

}  // namespace rs
