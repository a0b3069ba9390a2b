// The modeler's vocabulary (graph.hpp): the names of its enums both ways, diagnostics with
// their file:line:col, did-you-mean hints, and FlatGraph look-ups. flatten() is in flatten.cpp
// and flatten_transmission.cpp.
//
// [SECTION] names of enums
// [SECTION] diagnostics and did-you-mean
// [SECTION] FlatGraph look-ups
#include "engine/model/graph.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace rs {

// ----------------------------------------------------------------------------------------
// [SECTION] names of enums
// ----------------------------------------------------------------------------------------

const char* toString(Level level) {
  switch (level) {
    case Level::Kinematic: return "kinematic";
    case Level::High: return "high";
    case Level::Intermediate: return "intermediate";
    case Level::Low: return "low";
  }
  return "?";
}

const char* toString(Role role) {
  switch (role) {
    case Role::Main: return "main";
    case Role::Transmission: return "transmission";
  }
  return "?";
}

const char* toString(JointType type) {
  switch (type) {
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
    case JointType::Screw: return "screw";
    case JointType::Fixed: return "fixed";
    case JointType::Spherical: return "spherical";
    case JointType::Universal: return "universal";
  }
  return "?";
}

const char* toString(Actuation actuation) {
  switch (actuation) {
    case Actuation::Direct: return "direct";
    case Actuation::Transmission: return "transmission";
    case Actuation::Motor: return "motor";
    case Actuation::Passive: return "passive";
  }
  return "?";
}

const char* toString(MeshType type) {
  switch (type) {
    case MeshType::Spur: return "spur";
    case MeshType::Internal: return "internal";
    case MeshType::Bevel: return "bevel";
    case MeshType::Rack: return "rack";
    case MeshType::Belt: return "belt";
    case MeshType::Chain: return "chain";
  }
  return "?";
}

const char* toString(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::File: return "file";
    case ShapeKind::Box: return "box";
    case ShapeKind::Cylinder: return "cylinder";
    case ShapeKind::Sphere: return "sphere";
  }
  return "?";
}

namespace {
// Finds the enumerator among `values` whose file name is `text`.
template <typename E, size_t N>
std::optional<E> parseEnum(const std::string& text, const E (&values)[N]) {
  for (E v : values)
    if (text == toString(v)) return v;
  return std::nullopt;
}
}  // namespace

std::optional<Level> parseLevel(const std::string& text) {
  static const Level kAll[] = {Level::Kinematic, Level::High, Level::Intermediate, Level::Low};
  return parseEnum(text, kAll);
}

std::optional<Role> parseRole(const std::string& text) {
  static const Role kAll[] = {Role::Main, Role::Transmission};
  return parseEnum(text, kAll);
}

std::optional<JointType> parseJointType(const std::string& text) {
  static const JointType kAll[] = {JointType::Revolute, JointType::Prismatic, JointType::Screw,
                                   JointType::Fixed,    JointType::Spherical, JointType::Universal};
  return parseEnum(text, kAll);
}

std::optional<Actuation> parseActuation(const std::string& text) {
  static const Actuation kAll[] = {Actuation::Direct, Actuation::Transmission, Actuation::Motor, Actuation::Passive};
  return parseEnum(text, kAll);
}

std::optional<MeshType> parseMeshType(const std::string& text) {
  static const MeshType kAll[] = {MeshType::Spur, MeshType::Internal, MeshType::Bevel,
                                  MeshType::Rack, MeshType::Belt,     MeshType::Chain};
  return parseEnum(text, kAll);
}

// ----------------------------------------------------------------------------------------
// [SECTION] diagnostics and did-you-mean
// ----------------------------------------------------------------------------------------

std::string Diagnostic::str() const {
  if (mark.file.empty()) return message;
  std::string out = mark.file;
  if (mark.line > 0) {
    out += ':';
    out += std::to_string(mark.line);
    out += ':';
    out += std::to_string(mark.column);
  }
  out += ": ";
  if (!element.empty()) out += element + ": ";
  return out + message;
}

namespace {
std::string joinDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) {
    if (!out.empty()) out += '\n';
    out += d.str();
  }
  return out.empty() ? std::string("scene error") : out;
}

// Levenshtein distance (insertions, deletions, substitutions), case-insensitive, two rows.
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

SceneError::SceneError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  // Accept distance <= max(2, len/3), and never a complete rewrite of the word.
  const size_t limit = std::max<size_t>(2, word.size() / 3);
  std::string best;
  size_t best_d = static_cast<size_t>(-1);
  for (const std::string& c : candidates) {
    if (c.empty()) continue;
    const size_t d = editDistance(word, c);
    if (d < best_d && d <= limit && d < std::max(word.size(), c.size())) {
      best = c;
      best_d = d;
    }
  }
  return best;
}

// ----------------------------------------------------------------------------------------
// [SECTION] FlatGraph look-ups
// ----------------------------------------------------------------------------------------

int FlatGraph::findLink(const std::string& full_name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == full_name) return static_cast<int>(i);
  return -1;
}

int FlatGraph::findModule(const std::string& path) const {
  for (size_t i = 0; i < modules.size(); ++i)
    if (modules[i].path == path) return static_cast<int>(i);
  return -1;
}

}  // namespace rs
