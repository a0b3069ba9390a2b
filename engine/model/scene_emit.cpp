// Scene files, the emitter (scene_save_detail.hpp): a Scene's modules written as YAML, one text
// per file-included module, with include and motion entries re-based to where each file goes.
// Numbers read back bit for bit (formatNumber); rotations are written as the rpy (or rpy_deg,
// when exact) that reproduces them; angles of angular joints in degrees when exact. The save
// planner (scene_save.cpp) merges these texts into the files and writes them.
#include "engine/model/scene_save_detail.hpp"

#include "engine/model/yaml_util.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace rs {

namespace fs = std::filesystem;
using yamlutil::formatNumber;

namespace {

// Roll, pitch, yaw of R with R = Rz(y) Ry(p) Rx(r), stable near pitch = ±π/2: roll from the
// last row, then pitch and yaw from M = R Rx(r)ᵀ = Rz(y) Ry(p), which is exact for any roll at
// the singularity, so rotationFromRpy of the result reproduces R to rounding.
Vec3 rpyEstimate(const Mat3& R) {
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double sr = std::sin(roll), cr = std::cos(roll);
  const double m01 = R(0, 1) * cr - R(0, 2) * sr;  // −sin y
  const double m11 = R(1, 1) * cr - R(1, 2) * sr;  //  cos y
  const double m22 = R(2, 1) * sr + R(2, 2) * cr;  //  cos p
  const double pitch = std::atan2(-R(2, 0), m22);
  const double yaw = std::atan2(-m01, m11);
  return Vec3(roll, pitch, yaw);
}

// Degrees to write for an angle: a decimal with at most 4 places whose degToRad is exactly
// `rad` (so -160 is written for what `lower_deg: -160` read), or nullopt.
std::optional<double> exactDegrees(double rad) {
  if (!std::isfinite(rad)) return std::nullopt;
  const double deg = rad * (180.0 / std::numbers::pi);
  double scale = 1.0;
  for (int places = 0; places <= 4; ++places, scale *= 10.0) {
    const double d = std::round(deg * scale) / scale;
    if (yamlutil::degToRad(d) == rad) return d == 0.0 ? 0.0 : d;
  }
  return std::nullopt;
}

// The angles written for R: among the doubles within 3 ulps of the estimate in each angle, those
// whose rotationFromRpy is closest to R, and of those the one with the shortest text. A rotation
// read from rpy is so reproduced bit for bit, and saving what was loaded writes the same numbers
// again instead of drifting. `deg` is set when every angle is exactly a short number of degrees.
Vec3 rpyForSave(const Mat3& R, std::optional<Vec3>* deg) {
  const Vec3 est = rpyEstimate(R);
  constexpr int kUlps = 3;
  constexpr int kN = 2 * kUlps + 1;
  std::array<std::array<double, kN>, 3> cand;
  for (int i = 0; i < 3; ++i) {
    cand[i][kUlps] = est[i];
    for (int k = 1; k <= kUlps; ++k) {
      cand[i][kUlps + k] = std::nextafter(cand[i][kUlps + k - 1], HUGE_VAL);
      cand[i][kUlps - k] = std::nextafter(cand[i][kUlps - k + 1], -HUGE_VAL);
    }
  }
  // Preference among equally close candidates: exact degrees, then the shortest text.
  auto degreesOf = [](const Vec3& v) -> std::optional<Vec3> {
    Vec3 d;
    for (int i = 0; i < 3; ++i) {
      const std::optional<double> x = exactDegrees(v[i]);
      if (!x) return std::nullopt;
      d[i] = *x;
    }
    return d;
  };
  auto textLength = [](const Vec3& v) {
    size_t n = 0;
    for (int i = 0; i < 3; ++i) n += formatNumber(v[i] == 0.0 ? 0.0 : v[i]).size();
    return n;
  };
  Vec3 best = est;
  double best_err = (rotationFromRpy(est) - R).cwiseAbs().sum();
  std::optional<Vec3> best_deg = degreesOf(est);
  size_t best_len = textLength(est);
  for (int a = 0; a < kN; ++a)
    for (int b = 0; b < kN; ++b)
      for (int c = 0; c < kN; ++c) {
        const Vec3 rpy(cand[0][a], cand[1][b], cand[2][c]);
        const double err = (rotationFromRpy(rpy) - R).cwiseAbs().sum();
        if (err > best_err) continue;
        const std::optional<Vec3> d = degreesOf(rpy);
        const size_t len = textLength(rpy);
        const bool better = err < best_err || (d.has_value() && !best_deg.has_value()) ||
                            (d.has_value() == best_deg.has_value() && len < best_len);
        if (better) {
          best = rpy;
          best_err = err;
          best_deg = d;
          best_len = len;
        }
      }
  for (int i = 0; i < 3; ++i)
    if (best[i] == 0.0) best[i] = 0.0;  // write -0 as 0
  if (deg) *deg = best_deg;
  return best;
}

YAML::Emitter& num(YAML::Emitter& out, double x) { return out << formatNumber(x); }

void vec(YAML::Emitter& out, const Vec3& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 3; ++i) num(out, v[i]);
  out << YAML::EndSeq;
}

// xyz, and rpy_deg (when exact) or rpy unless the rotation is the identity.
void pose(YAML::Emitter& out, const SE3& T) {
  out << YAML::Key << "xyz" << YAML::Value;
  vec(out, T.p);
  if (T.R != Mat3::Identity()) {
    std::optional<Vec3> deg;
    const Vec3 rpy = rpyForSave(T.R, &deg);
    out << YAML::Key << (deg ? "rpy_deg" : "rpy") << YAML::Value;
    vec(out, deg ? *deg : rpy);
  }
}

struct PendingFile {
  fs::path target;         // where it goes
  std::string content;     // what it says
  std::string module;      // which module, for messages
  std::string path;        // module path ("" for the top)
  std::string written_as;  // how its including file names it
};

// `to` as written from `dir`: `written` when that still reaches it, else a relative path.
std::string relativeFile(const std::string& written, const fs::path& to, const fs::path& dir) {
  const fs::path base = fs::absolute(dir.empty() ? fs::path(".") : dir).lexically_normal();
  const fs::path target = fs::absolute(to).lexically_normal();
  if (!written.empty() && (base / written).lexically_normal() == target) return written;
  return target.lexically_proximate(base).generic_string();
}

class Saver {
 public:
  /// Emits every file-included module where its include entry resolves from its including
  /// file's target; `module_targets` (module path -> file) and `motion_targets` (motion name
  /// -> file) say otherwise; with `recurse` false only the first module's own file is emitted.
  explicit Saver(const Scene& scene, const std::map<std::string, std::string>* module_targets = nullptr,
                 const std::map<std::string, std::string>* motion_targets = nullptr, bool recurse = true)
      : scene_(scene), module_targets_(module_targets), motion_targets_(motion_targets), recurse_(recurse) {}

  void collect(const Module& m, const fs::path& target, bool top, const std::string& path,
               const std::string& written_as = "") {
    // The including file comes before the files it includes: a failure names the outermost.
    const size_t slot = files.size();
    files.push_back({target, "", path.empty() ? m.name : path, path, written_as});
    YAML::Emitter out;
    out.SetIndent(2);
    out << YAML::BeginMap;
    const std::string name = top ? m.name : (m.declared_name.empty() ? m.name : m.declared_name);
    out << YAML::Key << "module" << YAML::Value << name;
    if (top) {
      if (!scene_.ground.empty()) out << YAML::Key << "ground" << YAML::Value << scene_.ground;
      if (m.level) out << YAML::Key << "level" << YAML::Value << toString(*m.level);
    }
    body(out, m, target.parent_path(), path);
    if (top && !scene_.motions.empty()) {
      out << YAML::Key << "motions" << YAML::Value << YAML::BeginSeq;
      for (const auto& nm : scene_.motions) {
        // Keep pointing at the same file (or the one it is saved to) from the new location.
        const auto to = motion_targets_ ? motion_targets_->find(nm.name) : std::map<std::string, std::string>::const_iterator{};
        const fs::path file_target = motion_targets_ && to != motion_targets_->end() ? fs::path(to->second) : fs::path(nm.resolved);
        const std::string file = relativeFile(nm.file, file_target, target.parent_path());
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << nm.name << YAML::Key << "file"
            << YAML::Value << file;
        if (!nm.payload.empty()) out << YAML::Key << "payload" << YAML::Value << nm.payload;
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
    if (top && !scene_.payloads.empty()) {
      out << YAML::Key << "payloads" << YAML::Value << YAML::BeginSeq;
      for (const Payload& p : scene_.payloads) {
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << p.name;
        if (!p.port.empty()) out << YAML::Key << "port" << YAML::Value << p.port;
        out << YAML::Key << "mass" << YAML::Value;
        num(out, p.inertia.mass);
        out << YAML::Key << "com" << YAML::Value;
        vec(out, p.inertia.com);
        const Mat3& I = p.inertia.I_com;
        out << YAML::Key << "inertia" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (double x : {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)}) num(out, x);
        out << YAML::EndSeq << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
    if (!out.good())
      throw std::runtime_error("cannot write scene file '" + target.string() + "': " + out.GetLastError());
    files[slot].content = spaced(out.c_str());
  }

  std::vector<PendingFile> files;

 private:
  // A blank line before each top-level list keeps the files readable and diff-friendly.
  static std::string spaced(const std::string& text) {
    std::string out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      for (const char* key : {"links:", "joints:", "gateways:", "meshes:", "springs:", "allowed_contacts:", "drives:", "modules:", "motions:", "payloads:"})
        if (line.rfind(key, 0) == 0) out += '\n';
      out += line + '\n';
    }
    return out;
  }

  void body(YAML::Emitter& out, const Module& m, const fs::path& dir, const std::string& path) {
    if (!m.links.empty()) {
      out << YAML::Key << "links" << YAML::Value << YAML::BeginSeq;
      for (const Link& l : m.links) link(out, l, dir);
      out << YAML::EndSeq;
    }
    if (!m.joints.empty()) {
      out << YAML::Key << "joints" << YAML::Value << YAML::BeginSeq;
      for (const Joint& j : m.joints) joint(out, j);
      out << YAML::EndSeq;
    }
    if (!m.gateways.empty()) {
      out << YAML::Key << "gateways" << YAML::Value << YAML::BeginSeq;
      for (const Gateway& g : m.gateways)
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << g.name << YAML::Key << "port"
            << YAML::Value << g.port << YAML::EndMap;
      out << YAML::EndSeq;
    }
    if (!m.meshes.empty()) {
      out << YAML::Key << "meshes" << YAML::Value << YAML::BeginSeq;
      for (const Mesh& mesh : m.meshes) {
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << mesh.name << YAML::Key << "type"
            << YAML::Value << toString(mesh.type) << YAML::Key << "a" << YAML::Value << mesh.a << YAML::Key << "b"
            << YAML::Value << mesh.b;
        if (mesh.crossed) out << YAML::Key << "crossed" << YAML::Value << "true";
        if (mesh.center_distance > 0.0) {
          out << YAML::Key << "center_distance" << YAML::Value;
          num(out, mesh.center_distance);
        }
        if (mesh.efficiency) {
          out << YAML::Key << "efficiency" << YAML::Value;
          num(out, *mesh.efficiency);
        }
        if (mesh.reverse_efficiency) {
          out << YAML::Key << "reverse_efficiency" << YAML::Value;
          num(out, *mesh.reverse_efficiency);
        }
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
    if (!m.springs.empty()) {
      out << YAML::Key << "springs" << YAML::Value << YAML::BeginSeq;
      for (const Spring& sp : m.springs) {
        const char* type = sp.type == SpringType::Linear ? "linear" : sp.type == SpringType::Gas ? "gas" : "torsional";
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << sp.name << YAML::Key << "type"
            << YAML::Value << type;
        if (sp.type == SpringType::Torsional) {
          out << YAML::Key << "joint" << YAML::Value << sp.joint << YAML::Key << "rest" << YAML::Value;
          num(out, sp.rest);
        } else {
          out << YAML::Key << "a" << YAML::Value << sp.a << YAML::Key << "b" << YAML::Value << sp.b;
          if (sp.type == SpringType::Linear) {
            out << YAML::Key << "rest_length" << YAML::Value;
            num(out, sp.rest);
          }
        }
        for (const auto& [key, value] : {std::pair{"stiffness", sp.stiffness}, std::pair{"damping", sp.damping},
                                         std::pair{"preload", sp.preload}}) {
          out << YAML::Key << key << YAML::Value;
          num(out, value);
        }
        if (sp.type == SpringType::Gas) {
          out << YAML::Key << "table" << YAML::Value << YAML::BeginMap << YAML::Key << "length" << YAML::Value << YAML::BeginSeq;
          for (double x : sp.table_length) num(out, x);
          out << YAML::EndSeq << YAML::Key << "force" << YAML::Value << YAML::BeginSeq;
          for (double x : sp.table_force) num(out, x);
          out << YAML::EndSeq << YAML::EndMap;
        }
        if (!sp.host.empty()) out << YAML::Key << "host" << YAML::Value << sp.host;
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
    if (!m.allowed_contacts.empty()) {
      out << YAML::Key << "allowed_contacts" << YAML::Value << YAML::BeginSeq;
      for (const AllowedContact& c : m.allowed_contacts) {
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "a" << YAML::Value << c.a << YAML::Key << "b" << YAML::Value << c.b;
        if (!c.reason.empty()) out << YAML::Key << "reason" << YAML::Value << c.reason;
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
    if (!m.drives.empty()) {
      out << YAML::Key << "drives" << YAML::Value << YAML::BeginSeq;
      for (const Drive& d : m.drives) {
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "joint" << YAML::Value << d.joint;
        if (!d.motor.empty()) out << YAML::Key << "motor" << YAML::Value << d.motor;
        if (!d.reducer.empty()) out << YAML::Key << "reducer" << YAML::Value << d.reducer;
        if (!d.bearing.empty()) out << YAML::Key << "bearing" << YAML::Value << d.bearing;
        if (d.ratio > 0.0) {
          out << YAML::Key << "ratio" << YAML::Value;
          num(out, d.ratio);
        }
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
    if (!m.modules.empty()) {
      out << YAML::Key << "modules" << YAML::Value << YAML::BeginSeq;
      for (const Module& sub : m.modules) {
        const std::string sub_path = path.empty() ? sub.name : path + "/" + sub.name;
        if (!sub.file.empty()) {
          const auto to = module_targets_ ? module_targets_->find(sub_path) : std::map<std::string, std::string>::const_iterator{};
          const fs::path sub_target = module_targets_ && to != module_targets_->end() ? fs::path(to->second) : dir / sub.file;
          const std::string file = relativeFile(sub.file, sub_target, dir);
          out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << sub.name << YAML::Key << "file"
              << YAML::Value << file;
          if (sub.level) out << YAML::Key << "level" << YAML::Value << toString(*sub.level);
          if (!sub.host.empty()) out << YAML::Key << "host" << YAML::Value << sub.host;
          out << YAML::EndMap;
          if (recurse_) collect(sub, sub_target, false, sub_path, file);
        } else {
          out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << sub.name;
          if (sub.level) out << YAML::Key << "level" << YAML::Value << toString(*sub.level);
          if (!sub.host.empty()) out << YAML::Key << "host" << YAML::Value << sub.host;
          body(out, sub, dir, sub_path);
          out << YAML::EndMap;
        }
      }
      out << YAML::EndSeq;
    }
  }

  void link(YAML::Emitter& out, const Link& l, const fs::path& dir) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << l.name;
    if (l.role != Role::Main) out << YAML::Key << "role" << YAML::Value << toString(l.role);
    if (!l.host.empty()) out << YAML::Key << "host" << YAML::Value << l.host;
    if (l.has_inertia) {
      out << YAML::Key << "mass" << YAML::Value;
      num(out, l.inertia.mass);
      out << YAML::Key << "com" << YAML::Value;
      vec(out, l.inertia.com);
      const Mat3& I = l.inertia.I_com;
      out << YAML::Key << "inertia" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (double x : {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)}) num(out, x);
      out << YAML::EndSeq;
    }
    if (l.inertia_check_warn) out << YAML::Key << "inertia_check" << YAML::Value << "warn";
    shapes(out, "mesh", l.visuals, dir);
    shapes(out, "collision", l.collisions, dir);
    if (l.gear) {
      const GearSpec& g = *l.gear;
      out << YAML::Key << "gear" << YAML::Value << YAML::Flow << YAML::BeginMap;
      if (g.rack) out << YAML::Key << "rack" << YAML::Value << "true";
      if (g.teeth > 0) out << YAML::Key << "teeth" << YAML::Value << g.teeth;
      if (g.module > 0.0) {
        out << YAML::Key << "module" << YAML::Value;
        num(out, g.module);
      }
      if (g.pitch_radius > 0.0) {
        out << YAML::Key << "pitch_radius" << YAML::Value;
        num(out, g.pitch_radius);
      }
      if (g.axis) {
        out << YAML::Key << "axis" << YAML::Value;
        vec(out, *g.axis);
      }
      if (g.center) {
        out << YAML::Key << "center" << YAML::Value;
        vec(out, *g.center);
      }
      if (g.face_width > 0.0) {
        out << YAML::Key << "face_width" << YAML::Value;
        num(out, g.face_width);
      }
      out << YAML::EndMap;
    }
    if (l.motor) {
      out << YAML::Key << "motor" << YAML::Value << YAML::Flow << YAML::BeginMap;
      if (l.motor->rotor_inertia > 0.0) {
        out << YAML::Key << "rotor_inertia" << YAML::Value;
        num(out, l.motor->rotor_inertia);
      }
      if (l.motor->friction) friction(out, *l.motor->friction);
      out << YAML::EndMap;
    }
    if (!l.ports.empty()) {
      out << YAML::Key << "ports" << YAML::Value << YAML::BeginSeq;
      for (const Port& p : l.ports) {
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << p.name;
        pose(out, p.pose);
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }

  // `key:` one shape as a flow map, several as a list of them; nothing when there is none.
  static void shapes(YAML::Emitter& out, const char* key, const std::vector<MeshRef>& list, const fs::path& dir) {
    if (list.empty()) return;
    out << YAML::Key << key << YAML::Value;
    if (list.size() > 1) out << YAML::BeginSeq;
    for (const MeshRef& mesh : list) {
      out << YAML::Flow << YAML::BeginMap;
      switch (mesh.kind) {
        case ShapeKind::File:
          out << YAML::Key << "file" << YAML::Value << meshPath(mesh, dir);
          if (mesh.scale != Vec3::Ones()) {
            out << YAML::Key << "scale" << YAML::Value;
            vec(out, mesh.scale);
          }
          if (mesh.deflection > 0.0) {
            out << YAML::Key << "deflection" << YAML::Value;
            num(out, mesh.deflection);
          }
          break;
        case ShapeKind::Box:
          out << YAML::Key << "box" << YAML::Value;
          vec(out, mesh.size);
          break;
        case ShapeKind::Cylinder:
          out << YAML::Key << "cylinder" << YAML::Value << YAML::Flow << YAML::BeginSeq;
          num(out, mesh.size.x());
          num(out, mesh.size.y());
          out << YAML::EndSeq;
          break;
        case ShapeKind::Sphere:
          out << YAML::Key << "sphere" << YAML::Value;
          num(out, mesh.size.x());
          break;
      }
      pose(out, mesh.offset);
      out << YAML::EndMap;
    }
    if (list.size() > 1) out << YAML::EndSeq;
  }

  // The mesh path as written when it still finds the same file from `dir`, else a path
  // relative to `dir` that does.
  static std::string meshPath(const MeshRef& mesh, const fs::path& dir) {
    if (mesh.resolved.empty()) return mesh.file;
    const fs::path base = fs::absolute(dir.empty() ? fs::path(".") : dir).lexically_normal();
    const fs::path target = fs::absolute(mesh.resolved).lexically_normal();
    if ((base / mesh.file).lexically_normal() == target) return mesh.file;
    return target.lexically_proximate(base).generic_string();
  }

  void joint(YAML::Emitter& out, const Joint& j) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << j.name;
    out << YAML::Key << "type" << YAML::Value << toString(j.type);
    out << YAML::Key << "parent" << YAML::Value << j.parent;
    out << YAML::Key << "child" << YAML::Value << j.child;
    if (j.type == JointType::Revolute || j.type == JointType::Prismatic || j.type == JointType::Screw) {
      out << YAML::Key << "axis" << YAML::Value;
      vec(out, j.axis);
    }
    if (j.type == JointType::Screw) {
      out << YAML::Key << "pitch" << YAML::Value;
      num(out, j.pitch);
    }
    if (j.role != Role::Main) out << YAML::Key << "role" << YAML::Value << toString(j.role);
    if (!j.host.empty()) out << YAML::Key << "host" << YAML::Value << j.host;
    if (j.actuation) out << YAML::Key << "actuation" << YAML::Value << toString(*j.actuation);
    // Angular joints write degrees when the value is exactly a short number of degrees.
    const bool angular = j.type != JointType::Prismatic;
    auto degrees = [&](double rad) { return angular ? exactDegrees(rad) : std::nullopt; };
    if (j.initial != 0.0) {
      const std::optional<double> d = degrees(j.initial);
      out << YAML::Key << (d ? "initial_deg" : "initial") << YAML::Value;
      num(out, d.value_or(j.initial));
    }
    const JointLimits& lim = j.limits;
    const bool any = std::isfinite(lim.lower) || std::isfinite(lim.upper) || std::isfinite(lim.velocity) ||
                     std::isfinite(lim.effort);
    if (any) {
      out << YAML::Key << "limits" << YAML::Value << YAML::Flow << YAML::BeginMap;
      for (const auto& [key, value] : {std::pair<std::string, double>{"lower", lim.lower}, {"upper", lim.upper}}) {
        if (!std::isfinite(value)) continue;
        const std::optional<double> d = degrees(value);
        out << YAML::Key << (d ? key + "_deg" : key) << YAML::Value;
        num(out, d.value_or(value));
      }
      for (const auto& [key, value] :
           {std::pair<std::string, double>{"velocity", lim.velocity}, {"effort", lim.effort}}) {
        if (!std::isfinite(value)) continue;
        out << YAML::Key << key << YAML::Value;
        num(out, value);
      }
      out << YAML::EndMap;
    }
    if (j.friction) friction(out, *j.friction);
    out << YAML::EndMap;
  }

  // friction: {viscous, coulomb[, smoothing]} as a flow map.
  static void friction(YAML::Emitter& out, const Friction& f) {
    out << YAML::Key << "friction" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "viscous" << YAML::Value;
    num(out, f.viscous);
    out << YAML::Key << "coulomb" << YAML::Value;
    num(out, f.coulomb);
    if (f.smoothing != kDefaultFrictionSmoothing) {
      out << YAML::Key << "smoothing" << YAML::Value;
      num(out, f.smoothing);
    }
    out << YAML::EndMap;
  }

  const Scene& scene_;
  const std::map<std::string, std::string>* module_targets_;
  const std::map<std::string, std::string>* motion_targets_;
  bool recurse_;
};

}  // namespace

namespace detail {

std::vector<EmittedFile> emitFiles(const Scene& scene, const Module& m, const std::string& target, bool top,
                                   const std::string& module_path, const std::map<std::string, std::string>& module_targets,
                                   const std::map<std::string, std::string>& motion_targets, bool recurse) {
  Saver saver(scene, &module_targets, &motion_targets, recurse);
  saver.collect(m, fs::path(target), top, module_path);
  std::vector<EmittedFile> out;
  for (PendingFile& f : saver.files) out.push_back({f.target.string(), std::move(f.content), f.module, f.path, f.written_as});
  return out;
}

}  // namespace detail

}  // namespace rs
