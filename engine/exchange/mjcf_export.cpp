// MJCF export (see mjcf_export.hpp).
#include "engine/exchange/mjcf_export.hpp"

#include <Eigen/Geometry>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <functional>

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

bool isIdentity(const Mat3& R) { return (R - Mat3::Identity()).cwiseAbs().maxCoeff() == 0.0; }

/// Writes pos and quat attributes of a pose (omitted when zero / identity).
void pushPose(tinyxml2::XMLPrinter& x, const SE3& T) {
  if (T.p.cwiseAbs().maxCoeff() > 0.0) x.PushAttribute("pos", formatVector(T.p).c_str());
  if (!isIdentity(T.R)) x.PushAttribute("quat", quatText(T.R).c_str());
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

}  // namespace

std::string exportMjcf(const Model& model, const FlatGraph& graph, const ExportOptions& options, ExportReport& report) {
  const ExportTree tree = exportTree(model, graph, options, report);
  std::vector<std::vector<int>> children(model.nlinks);
  for (int i = 0; i < static_cast<int>(tree.bodies.size()); ++i) children[tree.bodies[i].parent].push_back(i);
  std::vector<bool> moving(model.nlinks, false);
  for (const ExportBody& b : tree.bodies) moving[b.link] = moving[b.parent] || b.q >= 0;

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

  tinyxml2::XMLPrinter x;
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

  bool any_mesh = false;
  for (const ExportBody& b : tree.bodies) any_mesh |= b.mesh != nullptr;
  if (any_mesh) {
    x.OpenElement("asset");
    for (const ExportBody& b : tree.bodies) {
      if (!b.mesh) continue;
      x.OpenElement("mesh");
      x.PushAttribute("name", ("mesh:" + b.name).c_str());
      x.PushAttribute("file", meshPathFor(*b.mesh, options.output_dir).c_str());
      if (b.mesh->scale != Vec3::Ones()) x.PushAttribute("scale", formatVector(b.mesh->scale).c_str());
      x.CloseElement();
    }
    x.CloseElement();
  }

  // ---- the tree
  std::function<void(int)> writeBody = [&](int i) {
    const ExportBody& b = tree.bodies[i];
    x.OpenElement("body");
    x.PushAttribute("name", b.name.c_str());
    pushPose(x, b.pose);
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
    if (b.has_inertia || moving[b.link]) {
      double mass = b.inertia.mass;
      PrincipalInertia p = principalInertia(b.inertia.I_com);
      const Vec3 exact = p.moments;
      if (moving[b.link] && passMujocoChecks(mass, p.moments)) {
        report.adjusted_links.push_back(b.name);
        report.cannot_hold.push_back("link '" + b.name + "': mass " + formatNumber(b.inertia.mass) +
                                     " kg, principal moments " + formatVector(exact) +
                                     " kg·m² fail MuJoCo's checks (positive, A + B >= C); written as " +
                                     formatNumber(mass) + " kg, " + formatVector(p.moments));
      }
      x.OpenElement("inertial");
      x.PushAttribute("pos", formatVector(b.inertia.com).c_str());
      if (!isIdentity(p.axes)) x.PushAttribute("quat", quatText(p.axes).c_str());
      x.PushAttribute("mass", formatNumber(mass).c_str());
      x.PushAttribute("diaginertia", formatVector(p.moments).c_str());
      x.CloseElement();
    }
    if (b.mesh) {
      x.OpenElement("geom");
      x.PushAttribute("type", "mesh");
      x.PushAttribute("mesh", ("mesh:" + b.name).c_str());
      pushPose(x, b.mesh->offset);
      x.PushAttribute("contype", "0");
      x.PushAttribute("conaffinity", "0");
      x.PushAttribute("group", "1");
      x.CloseElement();
    }
    for (const ExportFrame& f : tree.frames) {
      if (f.link != b.link) continue;
      x.OpenElement("site");
      x.PushAttribute("name", f.name.c_str());
      pushPose(x, f.pose);
      x.PushAttribute("size", "0.01");
      x.CloseElement();
    }
    for (int c : children[b.link]) writeBody(c);
    x.CloseElement();
  };
  x.OpenElement("worldbody");
  for (const ExportFrame& f : tree.frames) {
    if (f.link != 0) continue;
    x.OpenElement("site");
    x.PushAttribute("name", f.name.c_str());
    pushPose(x, f.pose);
    x.PushAttribute("size", "0.01");
    x.CloseElement();
  }
  for (int c : children[0]) writeBody(c);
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
