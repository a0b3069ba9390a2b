// URDF export (see urdf_export.hpp).
#include "engine/exchange/urdf_export.hpp"

#include <tinyxml2.h>

#include <cmath>

namespace rs {
namespace {

bool isIdentityPose(const SE3& T) {
  return T.p.cwiseAbs().maxCoeff() == 0.0 && (T.R - Mat3::Identity()).cwiseAbs().maxCoeff() == 0.0;
}

/// <origin xyz rpy/> of a pose.
void pushOrigin(tinyxml2::XMLPrinter& x, const SE3& T) {
  x.OpenElement("origin");
  x.PushAttribute("xyz", formatVector(T.p).c_str());
  x.PushAttribute("rpy", formatVector(rpyFromRotation(T.R)).c_str());
  x.CloseElement();
}

/// <mesh filename scale/>, <box size/>, <cylinder radius length/> or <sphere radius/>.
void pushGeometry(tinyxml2::XMLPrinter& x, const MeshRef& mesh, const std::string& output_dir) {
  switch (mesh.kind) {
    case ShapeKind::File:
      x.OpenElement("mesh");
      x.PushAttribute("filename", meshPathFor(mesh, output_dir).c_str());
      if (mesh.scale != Vec3::Ones()) x.PushAttribute("scale", formatVector(mesh.scale).c_str());
      break;
    case ShapeKind::Box:
      x.OpenElement("box");
      x.PushAttribute("size", formatVector(mesh.size).c_str());
      break;
    case ShapeKind::Cylinder:
      x.OpenElement("cylinder");
      x.PushAttribute("radius", formatNumber(mesh.size.x()).c_str());
      x.PushAttribute("length", formatNumber(mesh.size.y()).c_str());
      break;
    case ShapeKind::Sphere:
      x.OpenElement("sphere");
      x.PushAttribute("radius", formatNumber(mesh.size.x()).c_str());
      break;
  }
  x.CloseElement();
}

}  // namespace

SE3 urdfFrameOf(const Model& model, int link) {
  if (link <= 0 || model.link_q[link] < 0) return SE3();
  const Vec3 w = model.link_S[link].head<3>(), v = model.link_S[link].tail<3>();
  if (w.squaredNorm() == 0.0) return SE3();
  return SE3::Translation(w.cross(v) / w.squaredNorm());  // r = ω × v / |ω|²
}

std::string exportUrdf(const Model& model, const FlatGraph& graph, const ExportOptions& options, ExportReport& report) {
  const ExportTree tree = exportTree(model, graph, options, report);

  // ---- what URDF cannot hold
  for (const CutJoint& c : model.cuts)
    report.cannot_hold.push_back("closed loop through joint '" + graph.joints[c.joint].name +
                                 "': URDF holds trees only; the cut joint is not written");
  for (const SpringDamper& s : model.springs)
    report.cannot_hold.push_back("spring-damper '" + s.name + "': URDF has no springs; not written");
  if (model.armature.size() > 0 && model.armature.cwiseAbs().maxCoeff() > 0.0)
    for (int i = 0; i < model.nq; ++i)
      if (model.armature.row(i).cwiseAbs().maxCoeff() > 0.0)
        report.cannot_hold.push_back("reflected rotor inertia (armature) on joint '" + model.q_name[i] + "', " +
                                     formatNumber(model.armature(i, i)) + " kg·m² on its diagonal: URDF has no field for it");
  if ((model.gravity - Vec3(0.0, 0.0, -9.81)).norm() > 0.0)
    report.cannot_hold.push_back("gravity " + formatVector(model.gravity) + " m/s²: URDF has no gravity (readers assume 0 0 -9.81)");
  std::vector<int> mimic_of(model.nq, -1);
  std::vector<double> mimic_mult(model.nq, 0.0), mimic_off(model.nq, 0.0);
  for (const GearLoop& g : model.gear_loops) {
    bool on_cut = false;  // a coordinate of a cut joint has no URDF joint
    for (int q : g.q) on_cut |= model.q_link[q] < 0;
    if (on_cut) {
      report.cannot_hold.push_back("gear loop '" + g.name + "' through the cut joint of a closed loop: not written");
    } else if (g.q.size() == 2 && mimic_of[g.q[1]] < 0) {
      // k_a q_a + k_b q_b = offset  ⇒  q_b = −(k_a/k_b) q_a + offset/k_b  (URDF mimic)
      mimic_of[g.q[1]] = g.q[0];
      mimic_mult[g.q[1]] = -g.k[0] / g.k[1];
      mimic_off[g.q[1]] = g.offset / g.k[1];
    } else {
      report.cannot_hold.push_back("gear loop '" + g.name + "' over " + std::to_string(g.q.size()) +
                                   " joints: URDF's mimic couples two joints only; not written");
    }
  }
  bool any_open_limit = false, any_missing_effort = false;
  for (const ExportBody& b : tree.bodies) {
    if (b.q < 0) continue;
    any_missing_effort |= !std::isfinite(model.q_effort[b.q]) || !std::isfinite(model.q_velocity[b.q]);
    if (b.type == JointType::Prismatic)
      any_open_limit |= !std::isfinite(model.q_lower[b.q]) || !std::isfinite(model.q_upper[b.q]);
    if (b.type == JointType::Screw)
      report.cannot_hold.push_back("screw joint '" + b.joint + "' (pitch " + formatNumber(b.pitch) +
                                   " m/rad): URDF has none; written as revolute without its slide");
  }
  if (any_missing_effort)
    report.cannot_hold.push_back("effort or velocity limits not given: written as 0 (URDF requires them; RStation's import reads 0 as not given)");
  if (any_open_limit)
    report.cannot_hold.push_back("unlimited prismatic joints: URDF requires bounds; written as ±" + formatNumber(kUrdfUnboundedPrismatic) + " m");

  tinyxml2::XMLPrinter x;
  x.PushComment(" exported by rstation: the spanning tree at the level in force ");
  x.OpenElement("robot");
  x.PushAttribute("name", options.name.c_str());

  // ---- links: the ground, then every body in its URDF frame F_k
  auto writeLink = [&](const std::string& name, const ExportBody* b, const std::vector<MeshRef>& visuals,
                       const std::vector<MeshRef>& collisions) {
    x.OpenElement("link");
    x.PushAttribute("name", name.c_str());
    const SE3 F = b ? urdfFrameOf(model, b->link) : SE3();
    if (b) {
      if (b->has_inertia) {
        x.OpenElement("inertial");
        pushOrigin(x, SE3::Translation(b->inertia.com - F.p));  // com in F: c − r
        x.OpenElement("mass");
        x.PushAttribute("value", formatNumber(b->inertia.mass).c_str());
        x.CloseElement();
        const Mat3& I = b->inertia.I_com;
        x.OpenElement("inertia");
        x.PushAttribute("ixx", formatNumber(I(0, 0)).c_str());
        x.PushAttribute("ixy", formatNumber(I(0, 1)).c_str());
        x.PushAttribute("ixz", formatNumber(I(0, 2)).c_str());
        x.PushAttribute("iyy", formatNumber(I(1, 1)).c_str());
        x.PushAttribute("iyz", formatNumber(I(1, 2)).c_str());
        x.PushAttribute("izz", formatNumber(I(2, 2)).c_str());
        x.CloseElement();
        x.CloseElement();
      }
    }
    // Every visual; the collision shapes, or the visuals again where the link has none
    // (URDF readers collide with <collision> only). Offsets in F: F⁻¹ · offset.
    auto shapes = [&](const char* tag, const std::vector<MeshRef>& list) {
      for (const MeshRef& mesh : list) {
        x.OpenElement(tag);
        pushOrigin(x, F.inverse() * mesh.offset);
        x.OpenElement("geometry");
        pushGeometry(x, mesh, options.output_dir);
        x.CloseElement();
        x.CloseElement();
      }
    };
    shapes("visual", visuals);
    shapes("collision", collisions.empty() ? visuals : collisions);
    x.CloseElement();
  };
  writeLink(tree.ground, nullptr, tree.ground_visuals, tree.ground_collisions);
  for (const ExportBody& b : tree.bodies) writeLink(b.name, &b, b.visuals, b.collisions);

  // ---- joints
  for (const ExportBody& b : tree.bodies) {
    const SE3 Fp = urdfFrameOf(model, b.parent), Fk = urdfFrameOf(model, b.link);
    x.OpenElement("joint");
    x.PushAttribute("name", b.joint.empty() ? (b.name + "_joint").c_str() : b.joint.c_str());
    const bool limited = b.q >= 0 && std::isfinite(model.q_lower[b.q]) && std::isfinite(model.q_upper[b.q]);
    const char* type = b.q < 0                          ? "fixed"
                       : b.type == JointType::Prismatic ? "prismatic"
                       : limited                        ? "revolute"
                       : std::isfinite(model.q_lower[b.q]) || std::isfinite(model.q_upper[b.q]) ? "revolute"
                                                                                                : "continuous";
    x.PushAttribute("type", type);
    pushOrigin(x, Fp.inverse() * b.pose * Fk);  // F_p⁻¹ M_k F_k
    x.OpenElement("parent");
    x.PushAttribute("link", model.link_name[b.parent].c_str());
    x.CloseElement();
    x.OpenElement("child");
    x.PushAttribute("link", b.name.c_str());
    x.CloseElement();
    if (b.q >= 0) {
      x.OpenElement("axis");
      x.PushAttribute("xyz", formatVector(b.axis).c_str());
      x.CloseElement();
      auto finiteOr = [](double v, double fallback) { return std::isfinite(v) ? v : fallback; };
      x.OpenElement("limit");
      if (std::string(type) != "continuous") {
        x.PushAttribute("lower", formatNumber(finiteOr(model.q_lower[b.q], -kUrdfUnboundedPrismatic)).c_str());
        x.PushAttribute("upper", formatNumber(finiteOr(model.q_upper[b.q], kUrdfUnboundedPrismatic)).c_str());
      }
      x.PushAttribute("effort", formatNumber(finiteOr(model.q_effort[b.q], 0.0)).c_str());
      x.PushAttribute("velocity", formatNumber(finiteOr(model.q_velocity[b.q], 0.0)).c_str());
      x.CloseElement();
      if (mimic_of[b.q] >= 0) {
        x.OpenElement("mimic");
        x.PushAttribute("joint", model.q_name[mimic_of[b.q]].c_str());
        x.PushAttribute("multiplier", formatNumber(mimic_mult[b.q]).c_str());
        x.PushAttribute("offset", formatNumber(mimic_off[b.q]).c_str());
        x.CloseElement();
      }
    }
    x.CloseElement();
  }

  // ---- named frames away from a link's URDF origin: fixed child links
  for (const ExportFrame& f : tree.frames) {
    const SE3 T = urdfFrameOf(model, f.link).inverse() * f.pose;
    if (isIdentityPose(T)) continue;  // the link itself is the frame
    x.OpenElement("link");
    x.PushAttribute("name", f.name.c_str());
    x.CloseElement();
    x.OpenElement("joint");
    x.PushAttribute("name", (f.name + "_joint").c_str());
    x.PushAttribute("type", "fixed");
    pushOrigin(x, T);
    x.OpenElement("parent");
    x.PushAttribute("link", model.link_name[f.link].c_str());
    x.CloseElement();
    x.OpenElement("child");
    x.PushAttribute("link", f.name.c_str());
    x.CloseElement();
    x.CloseElement();
  }
  x.CloseElement();  // robot
  return std::string(x.CStr());
}

}  // namespace rs
