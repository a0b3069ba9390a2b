// MJCF export (see mjcf_export.hpp).
#include "engine/exchange/mjcf_export.hpp"

#include <Eigen/Geometry>
#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

namespace rs {
namespace {

/// "w x y z" of a rotation, as MJCF's quat.
std::string quatText(const Mat3& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  auto f = [](double c) { return formatNumber(std::abs(c) < 1e-15 ? 0.0 : c); };  // rounding residue as 0
  return f(q.w()) + " " + f(q.x()) + " " + f(q.y()) + " " + f(q.z());
}

bool isIdentityRotation(const Mat3& R) { return (R - Mat3::Identity()).cwiseAbs().maxCoeff() == 0.0; }

/// Writes pos and quat attributes of a pose (omitted when zero / identity).
void pushPose(tinyxml2::XMLPrinter& x, const SE3& T) {
  if (T.p.cwiseAbs().maxCoeff() > 0.0) x.PushAttribute("pos", formatVector(T.p).c_str());
  if (!isIdentityRotation(T.R)) x.PushAttribute("quat", quatText(T.R).c_str());
}

/// MuJoCo's compiler checks of a moving body's inertia: mass and principal moments above its
/// minimum, A + B ≥ C. Raises what fails by the least amount; true when anything changed.
bool passMujocoChecks(double& mass, Vec3& d) {
  bool changed = false;
  if (mass < kMjcfMinInertia) mass = kMjcfMinInertia, changed = true;
  for (int i = 0; i < 3; ++i)
    if (d[i] < kMjcfMinInertia) d[i] = kMjcfMinInertia, changed = true;
  // d ascending: the only inequality that can fail is d0 + d1 ≥ d2; share the gap δ between them.
  const double gap = d[2] - d[0] - d[1];
  if (gap > 0.0) {
    const double half = 0.5 * gap * (1.0 + 1e-9) + 1e-15;
    d[0] += half;
    d[1] += half;
    changed = true;
  }
  return changed;
}

/// Mass, centre and tensor of two rigid bodies in one frame, by the parallel-axis theorem:
///   m = m₁ + m₂,  c = (m₁c₁ + m₂c₂)/m,  I_c = Σᵢ Iᵢ + mᵢ(|dᵢ|²·1 − dᵢdᵢᵀ),  dᵢ = cᵢ − c.
RigidInertia combined(const RigidInertia& a, const RigidInertia& b) {
  RigidInertia out;
  out.mass = a.mass + b.mass;
  out.com = out.mass > 0.0 ? ((a.mass * a.com + b.mass * b.com) / out.mass).eval() : Vec3(0.5 * (a.com + b.com));
  out.I_com = a.I_com + b.I_com;
  for (const RigidInertia* x : {&a, &b}) {
    const Vec3 d = x->com - out.com;
    out.I_com += x->mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  }
  return out;
}

/// A rigid inertia seen from a frame in which its own frame sits at X: c' = X c, I' = R I Rᵀ.
RigidInertia moved(const RigidInertia& b, const SE3& X) {
  RigidInertia out = b;
  out.com = X.act(b.com);
  out.I_com = X.R * b.I_com * X.R.transpose();
  return out;
}

/// A shape as written on a body: the shape (offset in the body frame), the link it came from.
struct BodyShape {
  MeshRef shape;
  std::string owner;  ///< the link it belongs to (a merged fixed link's own name)
  int index = 0;      ///< 1-based among the owner's visuals or collision shapes
  bool collision = false;
  bool also_collides = false;  ///< a visual of a link without collision shapes
};

/// What one MJCF body holds after the fixed links welded to it are merged in.
struct MjcfBody {
  bool has_inertia = false;
  RigidInertia inertia;               ///< own and merged, in the body frame
  std::vector<BodyShape> shapes;
  std::vector<std::pair<std::string, SE3>> sites;  ///< named frames, pose in the body frame
  std::vector<std::pair<int, SE3>> children;       ///< bodies (tree index) and their pose in this frame
};

/// MuJoCo 2.2 reads binary STL, OBJ and MSH mesh files; it says "Unknown mesh file type" to
/// others and "number of faces should be between 1 and 200000" to an ASCII STL. A binary STL is
/// 80 bytes of header, a face count n, then 50 bytes per face: its size is 84 + 50 n.
bool mujocoReads(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".obj" || ext == ".msh") return true;
  if (ext != ".stl") return false;
  std::ifstream in(path, std::ios::binary);
  unsigned char header[84] = {};
  if (!in.read(reinterpret_cast<char*>(header), sizeof header)) return false;
  const std::uint64_t faces = std::uint64_t(header[80]) | std::uint64_t(header[81]) << 8 | std::uint64_t(header[82]) << 16 |
                              std::uint64_t(header[83]) << 24;  // little-endian
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  return !ec && size == 84 + 50 * faces;
}

}  // namespace

std::string exportMjcf(const Model& model, const FlatGraph& graph, const ExportOptions& options, ExportReport& report) {
  const ExportTree tree = exportTree(model, graph, options, report);
  // ---- fixed links merged into the body they are welded to (the world for the ground's): the
  // host of link k is k when it has a joint, else its parent's host; X_k is k's pose in its
  // host's frame (the product of the fixed M's). Its shapes and sites move with X_k, its
  // inertia is added by the parallel-axis theorem, its children hang from the host.
  std::vector<int> body_of(model.nlinks, -1);  // compiled link → tree index of its MJCF body (-1: the world)
  std::vector<SE3> in_host(model.nlinks);      // X_k
  std::vector<MjcfBody> bodies(tree.bodies.size() + 1);  // [0]: the world, [i + 1]: tree body i
  auto addShapes = [&](MjcfBody& into, const std::string& owner, const std::vector<MeshRef>& visuals,
                       const std::vector<MeshRef>& collisions, const SE3& X) {
    for (size_t i = 0; i < visuals.size(); ++i)
      into.shapes.push_back({visuals[i], owner, int(i) + 1, false, collisions.empty()});
    for (size_t i = 0; i < collisions.size(); ++i) into.shapes.push_back({collisions[i], owner, int(i) + 1, true, false});
    for (size_t n = into.shapes.size() - visuals.size() - collisions.size(); n < into.shapes.size(); ++n)
      into.shapes[n].shape.offset = X * into.shapes[n].shape.offset;
  };
  addShapes(bodies[0], tree.ground, tree.ground_visuals, tree.ground_collisions, SE3());
  for (int i = 0; i < static_cast<int>(tree.bodies.size()); ++i) {
    const ExportBody& b = tree.bodies[i];
    const bool merged = b.q < 0;
    in_host[b.link] = merged ? in_host[b.parent] * b.pose : SE3();
    body_of[b.link] = merged ? body_of[b.parent] : i;
    MjcfBody& into = bodies[body_of[b.link] + 1];
    if (merged) {
      report.merged_links.push_back(b.name);
    } else {
      // its own frame hangs from its parent's host at X_parent · M_k
      bodies[body_of[b.parent] + 1].children.emplace_back(i, in_host[b.parent] * b.pose);
    }
    if (b.has_inertia) {
      const RigidInertia mine = moved(b.inertia, in_host[b.link]);
      into.inertia = into.has_inertia ? combined(into.inertia, mine) : mine;
      into.has_inertia = true;
    }
    addShapes(into, b.name, b.visuals, b.collisions, in_host[b.link]);
  }
  for (const ExportFrame& f : tree.frames)
    bodies[(f.link == 0 ? -1 : body_of[f.link]) + 1].sites.emplace_back(f.name, (f.link == 0 ? SE3() : in_host[f.link]) * f.pose);

  // ---- mesh files MuJoCo cannot read (COLLADA, ASCII STL, ...), converted to binary STL next
  // to the MJCF (one per source file)
  const std::string mesh_dir = options.converted_mesh_dir.empty() ? options.name + "_meshes" : options.converted_mesh_dir;
  std::map<std::string, std::string> converted;  // source → file written in the MJCF ("" : failed)
  std::map<std::string, std::string> stem_owner; // STL stem → source, so that two sources never share a name
  auto meshFile = [&](const BodyShape& s) -> std::optional<std::string> {
    const std::string path = meshPathFor(s.shape, options.output_dir);
    const std::string source = s.shape.resolved.empty() ? s.shape.file : s.shape.resolved;
    if (mujocoReads(source)) return path;
    auto it = converted.find(source);
    if (it == converted.end()) {
      std::string why = "no converter was given";
      std::string written;
      if (options.convert_mesh) {
        const std::string base = std::filesystem::path(source).stem().string();
        std::string stem = base;
        for (int n = 2; stem_owner.count(stem) && stem_owner[stem] != source; ++n) stem = base + "_" + std::to_string(n);
        stem_owner[stem] = source;
        const std::string rel = mesh_dir + "/" + stem + ".stl";
        const std::filesystem::path target = std::filesystem::path(options.output_dir.empty() ? "." : options.output_dir) / rel;
        why = options.convert_mesh(source, std::filesystem::absolute(target).lexically_normal().string());
        if (why.empty()) {
          written = rel;
          report.converted_meshes.push_back(path + " -> " + rel);
        }
      }
      if (written.empty())
        report.cannot_hold.push_back("mesh '" + path + "' of link '" + s.owner +
                                     "': MuJoCo 2.2 reads binary STL, OBJ and MSH mesh files only, and converting it to binary STL failed (" +
                                     why + "); its geoms are not written");
      it = converted.emplace(source, written).first;
    }
    if (it->second.empty()) return std::nullopt;
    return it->second;
  };

  // ---- what MJCF cannot hold
  for (const CutJoint& c : model.cuts)
    report.cannot_hold.push_back("closed loop through joint '" + graph.joints[c.joint].name +
                                 "': MJCF bodies form a tree; the cut joint is not written");
  const bool has_armature = model.armature.size() > 0;
  // Coupling terms below 1e-12 of the largest entry are rounding residue of the formatter's
  // pseudo-inverse, not a coupling (they are still not written: MJCF has no place for them).
  const double coupling_floor = has_armature ? 1e-12 * model.armature.cwiseAbs().maxCoeff() : 0.0;
  if (has_armature)
    for (int i = 0; i < model.nq; ++i)
      for (int j = i + 1; j < model.nq; ++j)
        if (std::abs(model.armature(i, j)) > coupling_floor)
          report.cannot_hold.push_back("coupled reflected rotor inertia A(" + model.q_name[i] + ", " + model.q_name[j] +
                                       ") = " + formatNumber(model.armature(i, j)) +
                                       " kg·m²: MuJoCo's armature is diagonal; only the diagonal is written");
  bool limits_given = false;
  for (int i = 0; i < model.nq; ++i)
    limits_given |= std::isfinite(model.q_effort[i]) || std::isfinite(model.q_velocity[i]);
  if (limits_given) report.cannot_hold.push_back("effort and velocity limits: not written (no actuators are exported)");

  // Nesting depth of the bodies (a child's index is above its parent's: one pass in order). Past
  // kIndentedDepth levels the file is written without indentation, which would otherwise grow
  // as the square of the depth (4 spaces a level on every line: 20 GB for a 100,000-link chain).
  constexpr int kIndentedDepth = 100;
  std::vector<int> body_depth(bodies.size(), 0);
  int max_depth = 0;
  for (size_t k = 0; k < bodies.size(); ++k)
    for (const auto& [c, cpose] : bodies[k].children) {
      body_depth[c + 1] = body_depth[k] + 1;
      max_depth = std::max(max_depth, body_depth[c + 1]);
    }
  tinyxml2::XMLPrinter x(nullptr, /*compact=*/max_depth > kIndentedDepth);
  x.PushComment(" exported by rstation: the spanning tree at the level in force; contacts off ");
  x.OpenElement("mujoco");
  x.PushAttribute("model", options.name.c_str());
  x.OpenElement("compiler");
  x.PushAttribute("angle", "radian");
  x.PushAttribute("inertiafromgeom", "false");
  x.CloseElement();
  x.OpenElement("option");
  x.PushAttribute("gravity", formatVector(model.gravity).c_str());
  x.OpenElement("flag");
  x.PushAttribute("contact", "disable");
  x.CloseElement();
  x.CloseElement();

  // Every mesh shape its own asset, named after its link and place: "mesh:L4" (its first
  // visual), "mesh:L4:2", "collision:L4:1".
  std::map<const BodyShape*, std::string> asset;
  for (const MjcfBody& body : bodies)
    for (const BodyShape& s : body.shapes) {
      if (s.shape.kind != ShapeKind::File) continue;
      if (const auto file = meshFile(s))
        asset[&s] = std::string(s.collision ? "collision:" : "mesh:") + s.owner +
                    (s.collision || s.index > 1 ? ":" + std::to_string(s.index) : "") + "\n" + *file;
    }
  if (!asset.empty()) {
    x.OpenElement("asset");
    for (const MjcfBody& body : bodies)
      for (const BodyShape& s : body.shapes) {
        auto it = asset.find(&s);
        if (it == asset.end()) continue;
        const auto cut = it->second.find('\n');
        x.OpenElement("mesh");
        x.PushAttribute("name", it->second.substr(0, cut).c_str());
        x.PushAttribute("file", it->second.substr(cut + 1).c_str());
        if (s.shape.scale != Vec3::Ones()) x.PushAttribute("scale", formatVector(s.shape.scale).c_str());
        x.CloseElement();
        it->second.resize(cut);  // from here on, the asset's name
      }
    x.CloseElement();
  }

  // Geoms of a body: meshes by asset, primitives by MuJoCo's half-sizes (box: half edges;
  // cylinder: radius, half length; sphere: radius). Visuals are group 1 and collide only
  // where the link has no collision shapes; collision shapes are group 3.
  auto writeShapes = [&](const MjcfBody& body) {
    for (const BodyShape& s : body.shapes) {
      if (s.shape.kind == ShapeKind::File && !asset.count(&s)) continue;
      x.OpenElement("geom");
      switch (s.shape.kind) {
        case ShapeKind::File:
          x.PushAttribute("type", "mesh");
          x.PushAttribute("mesh", asset[&s].c_str());
          break;
        case ShapeKind::Box:
          x.PushAttribute("type", "box");
          x.PushAttribute("size", formatVector(0.5 * s.shape.size).c_str());
          break;
        case ShapeKind::Cylinder:
          x.PushAttribute("type", "cylinder");
          x.PushAttribute("size", (formatNumber(s.shape.size.x()) + " " + formatNumber(0.5 * s.shape.size.y())).c_str());
          break;
        case ShapeKind::Sphere:
          x.PushAttribute("type", "sphere");
          x.PushAttribute("size", formatNumber(s.shape.size.x()).c_str());
          break;
      }
      pushPose(x, s.shape.offset);
      if (!s.collision && !s.also_collides) {
        x.PushAttribute("contype", "0");
        x.PushAttribute("conaffinity", "0");
      }
      x.PushAttribute("group", s.collision ? "3" : "1");
      x.CloseElement();
    }
  };
  auto writeSites = [&](const MjcfBody& body) {
    for (const auto& [name, pose] : body.sites) {
      x.OpenElement("site");
      x.PushAttribute("name", name.c_str());
      pushPose(x, pose);
      x.PushAttribute("size", "0.01");
      x.CloseElement();
    }
  };

  // ---- the tree
  // openBody writes a body's element up to its children; writeTree walks the tree depth first
  // with an explicit stack (recursion would overflow the call stack on a long chain).
  auto openBody = [&](int i, const SE3& pose) {
    const ExportBody& b = tree.bodies[i];
    const MjcfBody& body = bodies[i + 1];
    x.OpenElement("body");
    x.PushAttribute("name", b.name.c_str());
    pushPose(x, pose);
    if (b.q >= 0) {
      x.OpenElement("joint");
      x.PushAttribute("name", b.joint.c_str());
      x.PushAttribute("type", b.type == JointType::Prismatic ? "slide" : "hinge");
      if (b.type != JointType::Prismatic && b.point.cwiseAbs().maxCoeff() > 0.0)
        x.PushAttribute("pos", formatVector(b.point).c_str());
      x.PushAttribute("axis", formatVector(b.axis).c_str());
      const double lo = model.q_lower[b.q], hi = model.q_upper[b.q];
      if (std::isfinite(lo) && std::isfinite(hi)) {
        x.PushAttribute("limited", "true");
        x.PushAttribute("range", (formatNumber(lo) + " " + formatNumber(hi)).c_str());
      } else {
        x.PushAttribute("limited", "false");
      }
      // Reflected rotor inertia N²·I (intermediate level): the armature's diagonal.
      x.PushAttribute("armature", formatNumber(has_armature ? model.armature(b.q, b.q) : 0.0).c_str());
      // A torsional spring on this joint, τ = −(k (q − q₀) + τ₀ + c q̇), is MuJoCo's joint spring
      // −k (q − q_ref) − c q̇ with q_ref = q₀ − τ₀/k.
      double k = 0.0, c = 0.0, ref = 0.0;
      for (const SpringDamper& s : model.springs) {
        if (!s.torsional || s.q != b.q) continue;
        if (k != 0.0 || c != 0.0 || (s.preload != 0.0 && s.stiffness == 0.0)) {
          report.cannot_hold.push_back("torsional spring '" + s.name + "' on '" + b.joint +
                                       "': a second spring or a preload without stiffness; not written");
          continue;
        }
        k = s.stiffness;
        c = s.damping;
        ref = k != 0.0 ? s.rest - s.preload / k : 0.0;
      }
      if (k != 0.0) {
        x.PushAttribute("stiffness", formatNumber(k).c_str());
        x.PushAttribute("springref", formatNumber(ref).c_str());
      }
      x.PushAttribute("damping", formatNumber(c).c_str());
      x.PushAttribute("frictionloss", "0");
      x.CloseElement();
      if (b.type == JointType::Screw)
        report.cannot_hold.push_back("screw joint '" + b.joint + "' (pitch " + formatNumber(b.pitch) +
                                     " m/rad): MJCF has none; written as a hinge without its slide");
    }
    // Every written body has a joint (fixed links are merged): MuJoCo checks its inertia.
    {
      const RigidInertia& inertia = body.inertia;
      double mass = inertia.mass;
      PrincipalInertia p = principalInertia(inertia.I_com);
      const Vec3 exact = p.moments;
      if (passMujocoChecks(mass, p.moments)) {
        report.adjusted_links.push_back(b.name);
        report.adjusted_exact.push_back(inertia);
        report.cannot_hold.push_back("link '" + b.name + "': mass " + formatNumber(inertia.mass) +
                                     " kg, principal moments " + formatVector(exact) +
                                     " kg·m² fail MuJoCo's checks (positive, A + B >= C); written as " +
                                     formatNumber(mass) + " kg, " + formatVector(p.moments));
      }
      x.OpenElement("inertial");
      x.PushAttribute("pos", formatVector(inertia.com).c_str());
      if (!isIdentityRotation(p.axes)) x.PushAttribute("quat", quatText(p.axes).c_str());
      x.PushAttribute("mass", formatNumber(mass).c_str());
      x.PushAttribute("diaginertia", formatVector(p.moments).c_str());
      x.CloseElement();
    }
    writeShapes(body);
    writeSites(body);
  };
  auto writeTree = [&](const std::vector<std::pair<int, SE3>>& top) {
    struct Open {
      const std::vector<std::pair<int, SE3>>* children;  // of the body opened last at this level
      size_t next;                                        // the next of them to write
    };
    std::vector<Open> open{{&top, 0}};
    while (!open.empty()) {
      Open& o = open.back();
      if (o.next == o.children->size()) {
        open.pop_back();
        if (!open.empty()) x.CloseElement();  // every child written: close their body
        continue;
      }
      const auto& [c, cpose] = (*o.children)[o.next++];
      openBody(c, cpose);
      open.push_back({&bodies[c + 1].children, 0});
    }
  };
  x.OpenElement("worldbody");
  writeShapes(bodies[0]);
  writeSites(bodies[0]);
  writeTree(bodies[0].children);
  x.CloseElement();

  // ---- gear loops k·q = offset (q0 = 0 in MuJoCo: a tendon's or joint's reference value is 0)
  std::vector<const GearLoop*> two, many;
  for (const GearLoop& g : model.gear_loops) {
    bool on_cut = false;  // a coordinate of a cut joint has no MJCF joint
    for (int q : g.q) on_cut |= model.q_link[q] < 0;
    if (on_cut)
      report.cannot_hold.push_back("gear loop '" + g.name + "' through the cut joint of a closed loop: not written");
    else
      (g.q.size() == 2 ? two : many).push_back(&g);
  }
  if (!many.empty()) {
    x.OpenElement("tendon");
    for (const GearLoop* g : many) {
      x.OpenElement("fixed");
      x.PushAttribute("name", ("gear:" + g->name).c_str());
      for (size_t n = 0; n < g->q.size(); ++n) {
        x.OpenElement("joint");
        x.PushAttribute("joint", model.q_name[g->q[n]].c_str());
        x.PushAttribute("coef", formatNumber(g->k[n]).c_str());
        x.CloseElement();
      }
      x.CloseElement();
    }
    x.CloseElement();
  }
  if (!two.empty() || !many.empty()) {
    x.OpenElement("equality");
    for (const GearLoop* g : two) {
      // k₁q₁ + k₂q₂ = offset  ⇒  q₂ = offset/k₂ − (k₁/k₂) q₁
      x.OpenElement("joint");
      x.PushAttribute("name", ("gear:" + g->name).c_str());
      x.PushAttribute("joint1", model.q_name[g->q[1]].c_str());
      x.PushAttribute("joint2", model.q_name[g->q[0]].c_str());
      x.PushAttribute("polycoef", (formatNumber(g->offset / g->k[1]) + " " + formatNumber(-g->k[0] / g->k[1]) + " 0 0 0").c_str());
      x.CloseElement();
    }
    for (const GearLoop* g : many) {
      // Σ kₙqₙ = offset: the tendon's length held at offset.
      x.OpenElement("tendon");
      x.PushAttribute("name", ("gear:" + g->name).c_str());
      x.PushAttribute("tendon1", ("gear:" + g->name).c_str());
      x.PushAttribute("polycoef", (formatNumber(g->offset) + " 0 0 0 0").c_str());
      x.CloseElement();
    }
    x.CloseElement();
  }
  x.CloseElement();  // mujoco

  for (const SpringDamper& s : model.springs)
    if (!s.torsional)
      report.cannot_hold.push_back("spring-damper '" + s.name + "' between two ports: not written (spatial tendons are not exported)");
  return std::string(x.CStr());
}

}  // namespace rs
