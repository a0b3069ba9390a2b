// Scene files, the emitter (scene_save_detail.hpp): a Scene's modules written as YAML, one text
// per file-included module, with include and motion entries re-based to where each file goes.
// Numbers read back bit for bit (Writer::number); rotations are written as the rpy (or rpy_deg,
// when exact) that reproduces them; angles of angular joints in degrees when exact. The save
// planner (scene_save.cpp) merges these texts into the files and writes them.
#include "engine/model/scene_save_detail.hpp"

#include "engine/model/yaml_util.hpp"
#include "engine/model/yaml_writer.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <tuple>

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

using yamlutil::Writer;
constexpr Writer::Style kFlow = Writer::Style::Flow;

void vec(Writer& out, const Vec3& v) {
  out.beginSeq(kFlow);
  for (int i = 0; i < 3; ++i) out.number(v[i]);
  out.endSeq();
}

// xyz, and rpy_deg (when exact) or rpy unless the rotation is the identity.
void pose(Writer& out, const SE3& T) {
  out.key("xyz");
  vec(out, T.p);
  if (T.R != Mat3::Identity()) {
    std::optional<Vec3> deg;
    const Vec3 rpy = rpyForSave(T.R, &deg);
    out.key(deg ? "rpy_deg" : "rpy");
    vec(out, deg ? *deg : rpy);
  }
}

// The six inertia entries Ixx Iyy Izz Ixy Ixz Iyz as a flow list.
void inertiaEntries(Writer& out, const Mat3& I) {
  out.key("inertia").beginSeq(kFlow);
  for (double x : {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)}) out.number(x);
  out.endSeq();
}

// The key of a list; a blank line before it at the top of a file keeps the files readable and
// diff-friendly.
void listKey(Writer& out, const char* key) {
  if (out.depth() == 1) out.blankLine();
  out.key(key).beginSeq();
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
    // One allocation for most files: a URDF chain takes 117 bytes a link and joint (2.3 MB for 10,000).
    Writer out(4096 + 150 * (m.links.size() + m.joints.size()));
    out.beginMap();
    const std::string name = top ? m.name : (m.declared_name.empty() ? m.name : m.declared_name);
    out.key("module").value(name);
    if (top) {
      if (!scene_.ground.empty()) out.key("ground").value(scene_.ground);
      if (m.level) out.key("level").value(toString(*m.level));
    }
    body(out, m, target.parent_path(), path);
    if (top && !scene_.motions.empty()) {
      listKey(out, "motions");
      for (const auto& nm : scene_.motions) {
        // Keep pointing at the same file (or the one it is saved to) from the new location.
        const auto to = motion_targets_ ? motion_targets_->find(nm.name) : std::map<std::string, std::string>::const_iterator{};
        const fs::path file_target = motion_targets_ && to != motion_targets_->end() ? fs::path(to->second) : fs::path(nm.resolved);
        const std::string file = relativeFile(nm.file, file_target, target.parent_path());
        out.beginMap(kFlow).key("name").value(nm.name).key("file").value(file);
        if (!nm.payload.empty()) out.key("payload").value(nm.payload);
        out.endMap();
      }
      out.endSeq();
    }
    if (top && !scene_.payloads.empty()) {
      listKey(out, "payloads");
      for (const Payload& p : scene_.payloads) {
        out.beginMap(kFlow).key("name").value(p.name);
        if (!p.port.empty()) out.key("port").value(p.port);
        out.key("mass").number(p.inertia.mass);
        out.key("com");
        vec(out, p.inertia.com);
        inertiaEntries(out, p.inertia.I_com);
        out.endMap();
      }
      out.endSeq();
    }
    out.endMap();
    files[slot].content = out.take();
  }

  std::vector<PendingFile> files;

 private:
  void body(Writer& out, const Module& m, const fs::path& dir, const std::string& path) {
    if (!m.links.empty()) {
      listKey(out, "links");
      for (const Link& l : m.links) link(out, l, dir);
      out.endSeq();
    }
    if (!m.joints.empty()) {
      listKey(out, "joints");
      for (const Joint& j : m.joints) joint(out, j);
      out.endSeq();
    }
    if (!m.gateways.empty()) {
      listKey(out, "gateways");
      for (const Gateway& g : m.gateways)
        out.beginMap(kFlow).key("name").value(g.name).key("port").value(g.port).endMap();
      out.endSeq();
    }
    if (!m.meshes.empty()) {
      listKey(out, "meshes");
      for (const Mesh& mesh : m.meshes) {
        out.beginMap(kFlow).key("name").value(mesh.name).key("type").value(toString(mesh.type));
        out.key("a").value(mesh.a).key("b").value(mesh.b);
        if (mesh.crossed) out.key("crossed").value("true");
        if (mesh.center_distance > 0.0) out.key("center_distance").number(mesh.center_distance);
        if (mesh.efficiency) out.key("efficiency").number(*mesh.efficiency);
        if (mesh.reverse_efficiency) out.key("reverse_efficiency").number(*mesh.reverse_efficiency);
        out.endMap();
      }
      out.endSeq();
    }
    if (!m.springs.empty()) {
      listKey(out, "springs");
      for (const Spring& sp : m.springs) {
        const char* type = sp.type == SpringType::Linear ? "linear" : sp.type == SpringType::Gas ? "gas" : "torsional";
        out.beginMap(kFlow).key("name").value(sp.name).key("type").value(type);
        if (sp.type == SpringType::Torsional) {
          out.key("joint").value(sp.joint).key("rest").number(sp.rest);
        } else {
          out.key("a").value(sp.a).key("b").value(sp.b);
          if (sp.type == SpringType::Linear) out.key("rest_length").number(sp.rest);
        }
        out.key("stiffness").number(sp.stiffness).key("damping").number(sp.damping).key("preload").number(sp.preload);
        if (sp.type == SpringType::Gas) {
          out.key("table").beginMap().key("length").beginSeq();
          for (double x : sp.table_length) out.number(x);
          out.endSeq().key("force").beginSeq();
          for (double x : sp.table_force) out.number(x);
          out.endSeq().endMap();
        }
        if (!sp.host.empty()) out.key("host").value(sp.host);
        out.endMap();
      }
      out.endSeq();
    }
    if (!m.allowed_contacts.empty()) {
      listKey(out, "allowed_contacts");
      for (const AllowedContact& c : m.allowed_contacts) {
        out.beginMap(kFlow).key("a").value(c.a).key("b").value(c.b);
        if (!c.reason.empty()) out.key("reason").value(c.reason);
        out.endMap();
      }
      out.endSeq();
    }
    if (!m.drives.empty()) {
      listKey(out, "drives");
      for (const Drive& d : m.drives) {
        out.beginMap(kFlow).key("joint").value(d.joint);
        if (!d.motor.empty()) out.key("motor").value(d.motor);
        if (!d.reducer.empty()) out.key("reducer").value(d.reducer);
        if (!d.bearing.empty()) out.key("bearing").value(d.bearing);
        if (d.ratio > 0.0) out.key("ratio").number(d.ratio);
        out.endMap();
      }
      out.endSeq();
    }
    if (!m.modules.empty()) {
      listKey(out, "modules");
      for (const Module& sub : m.modules) {
        const std::string sub_path = path.empty() ? sub.name : path + "/" + sub.name;
        if (!sub.file.empty()) {
          const auto to = module_targets_ ? module_targets_->find(sub_path) : std::map<std::string, std::string>::const_iterator{};
          const fs::path sub_target = module_targets_ && to != module_targets_->end() ? fs::path(to->second) : dir / sub.file;
          const std::string file = relativeFile(sub.file, sub_target, dir);
          out.beginMap(kFlow).key("name").value(sub.name).key("file").value(file);
          if (sub.level) out.key("level").value(toString(*sub.level));
          if (!sub.host.empty()) out.key("host").value(sub.host);
          out.endMap();
          if (recurse_) collect(sub, sub_target, false, sub_path, file);
        } else {
          out.beginMap().key("name").value(sub.name);
          if (sub.level) out.key("level").value(toString(*sub.level));
          if (!sub.host.empty()) out.key("host").value(sub.host);
          body(out, sub, dir, sub_path);
          out.endMap();
        }
      }
      out.endSeq();
    }
  }

  void link(Writer& out, const Link& l, const fs::path& dir) {
    out.beginMap().key("name").value(l.name);
    if (l.role != Role::Main) out.key("role").value(toString(l.role));
    if (!l.host.empty()) out.key("host").value(l.host);
    if (l.has_inertia) {
      out.key("mass").number(l.inertia.mass);
      out.key("com");
      vec(out, l.inertia.com);
      inertiaEntries(out, l.inertia.I_com);
    }
    if (l.inertia_check_warn) out.key("inertia_check").value("warn");
    shapes(out, "mesh", l.visuals, dir);
    shapes(out, "collision", l.collisions, dir);
    if (l.gear) {
      const GearSpec& g = *l.gear;
      out.key("gear").beginMap(kFlow);
      if (g.rack) out.key("rack").value("true");
      if (g.teeth > 0) out.key("teeth").integer(g.teeth);
      if (g.module > 0.0) out.key("module").number(g.module);
      if (g.pitch_radius > 0.0) out.key("pitch_radius").number(g.pitch_radius);
      if (g.axis) {
        out.key("axis");
        vec(out, *g.axis);
      }
      if (g.center) {
        out.key("center");
        vec(out, *g.center);
      }
      if (g.face_width > 0.0) out.key("face_width").number(g.face_width);
      out.endMap();
    }
    if (l.motor) {
      out.key("motor").beginMap(kFlow);
      if (l.motor->rotor_inertia > 0.0) out.key("rotor_inertia").number(l.motor->rotor_inertia);
      if (l.motor->friction) friction(out, *l.motor->friction);
      out.endMap();
    }
    if (!l.ports.empty()) {
      out.key("ports").beginSeq();
      for (const Port& p : l.ports) {
        out.beginMap(kFlow).key("name").value(p.name);
        pose(out, p.pose);
        out.endMap();
      }
      out.endSeq();
    }
    out.endMap();
  }

  // `key:` one shape as a flow map, several as a list of them; nothing when there is none.
  static void shapes(Writer& out, const char* key, const std::vector<MeshRef>& list, const fs::path& dir) {
    if (list.empty()) return;
    out.key(key);
    if (list.size() > 1) out.beginSeq();
    for (const MeshRef& mesh : list) {
      out.beginMap(kFlow);
      switch (mesh.kind) {
        case ShapeKind::File:
          out.key("file").value(meshPath(mesh, dir));
          if (mesh.scale != Vec3::Ones()) {
            out.key("scale");
            vec(out, mesh.scale);
          }
          if (mesh.deflection > 0.0) out.key("deflection").number(mesh.deflection);
          break;
        case ShapeKind::Box:
          out.key("box");
          vec(out, mesh.size);
          break;
        case ShapeKind::Cylinder:
          out.key("cylinder").beginSeq(kFlow).number(mesh.size.x()).number(mesh.size.y()).endSeq();
          break;
        case ShapeKind::Sphere:
          out.key("sphere").number(mesh.size.x());
          break;
      }
      pose(out, mesh.offset);
      out.endMap();
    }
    if (list.size() > 1) out.endSeq();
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

  void joint(Writer& out, const Joint& j) {
    out.beginMap().key("name").value(j.name);
    out.key("type").value(toString(j.type));
    out.key("parent").value(j.parent);
    out.key("child").value(j.child);
    if (j.type == JointType::Revolute || j.type == JointType::Prismatic || j.type == JointType::Screw) {
      out.key("axis");
      vec(out, j.axis);
    }
    if (j.type == JointType::Screw) out.key("pitch").number(j.pitch);
    if (j.role != Role::Main) out.key("role").value(toString(j.role));
    if (!j.host.empty()) out.key("host").value(j.host);
    if (j.actuation) out.key("actuation").value(toString(*j.actuation));
    // Angular joints write degrees when the value is exactly a short number of degrees.
    const bool angular = j.type != JointType::Prismatic;
    auto degrees = [&](double rad) { return angular ? exactDegrees(rad) : std::nullopt; };
    if (j.initial != 0.0) {
      const std::optional<double> d = degrees(j.initial);
      out.key(d ? "initial_deg" : "initial").number(d.value_or(j.initial));
    }
    const JointLimits& lim = j.limits;
    const bool any = std::isfinite(lim.lower) || std::isfinite(lim.upper) || std::isfinite(lim.velocity) ||
                     std::isfinite(lim.effort);
    if (any) {
      out.key("limits").beginMap(kFlow);
      for (const auto& [key, deg_key, value] :
           {std::tuple{"lower", "lower_deg", lim.lower}, std::tuple{"upper", "upper_deg", lim.upper}}) {
        if (!std::isfinite(value)) continue;
        const std::optional<double> d = degrees(value);
        out.key(d ? deg_key : key).number(d.value_or(value));
      }
      if (std::isfinite(lim.velocity)) out.key("velocity").number(lim.velocity);
      if (std::isfinite(lim.effort)) out.key("effort").number(lim.effort);
      out.endMap();
    }
    if (j.friction) friction(out, *j.friction);
    out.endMap();
  }

  // friction: {viscous, coulomb[, smoothing]} as a flow map.
  static void friction(Writer& out, const Friction& f) {
    out.key("friction").beginMap(kFlow);
    out.key("viscous").number(f.viscous);
    out.key("coulomb").number(f.coulomb);
    if (f.smoothing != kDefaultFrictionSmoothing) out.key("smoothing").number(f.smoothing);
    out.endMap();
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
