// The exporters' shared view of a compiled model (see export_tree.hpp).
#include "engine/exchange/export_tree.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

namespace rs {

PrincipalInertia principalInertia(const Mat3& I_com) {
  const Mat3 sym = 0.5 * (I_com + I_com.transpose());
  Eigen::SelfAdjointEigenSolver<Mat3> eig(sym);
  PrincipalInertia p;
  p.moments = eig.eigenvalues();
  p.axes = eig.eigenvectors();
  if (p.axes.determinant() < 0.0) p.axes.col(2) = -p.axes.col(2);  // a rotation, not a reflection
  return p;
}

RigidInertia rigidInertiaOf(const Mat6& J) {
  RigidInertia b;
  b.mass = J(3, 3);
  if (b.mass != 0.0) b.com = vee(J.block<3, 3>(0, 3)) / b.mass;  // m[c] = J_{0:3,3:6}
  const Mat3 C = skew(b.com);
  // I_c = J_ω − m[c][c]ᵀ
  b.I_com = J.topLeftCorner<3, 3>() - b.mass * C * C.transpose();
  b.I_com = 0.5 * (b.I_com + b.I_com.transpose());
  return b;
}

ExportTree exportTree(const Model& model, const FlatGraph& graph, const ExportOptions& options, ExportReport& report) {
  ExportTree t;
  t.ground = model.link_name[0];
  if (model.link_flat[0] >= 0) {
    t.ground_visuals = graph.links[model.link_flat[0]].visuals;
    t.ground_collisions = graph.links[model.link_flat[0]].collisions;
  }
  for (int k = 1; k < model.nlinks; ++k) {
    ExportBody b;
    b.link = k;
    b.parent = model.link_parent[k];
    b.name = model.link_name[k];
    b.pose = model.link_M[k];
    b.q = model.link_q[k];
    if (model.link_joint[k] >= 0) b.joint = graph.joints[model.link_joint[k]].name;
    const Vec3 w = model.link_S[k].head<3>(), v = model.link_S[k].tail<3>();
    if (b.q < 0) {
      b.type = JointType::Fixed;
    } else if (w.squaredNorm() > 0.0) {
      b.axis = w.normalized();
      b.point = w.cross(v) / w.squaredNorm();  // foot of the axis: r = ω × v / |ω|²
      b.pitch = w.dot(v) / w.squaredNorm();    // h = ω·v / |ω|²
      b.type = std::abs(b.pitch) > 0.0 && model.q_type[b.q] == JointType::Screw ? JointType::Screw : JointType::Revolute;
    } else {
      b.axis = v.normalized();
      b.type = JointType::Prismatic;
    }
    b.has_inertia = model.link_inertia[k].cwiseAbs().maxCoeff() > 0.0;
    b.inertia = rigidInertiaOf(model.link_inertia[k]);
    const int fl = model.link_flat[k];
    if (fl >= 0) {
      b.visuals = graph.links[fl].visuals;
      b.collisions = graph.links[fl].collisions;
    }
    t.bodies.push_back(b);
  }
  for (const auto& [name, port] : options.frames) {
    const int f = model.findFrame(port);
    if (f < 0) {
      report.cannot_hold.push_back("frame '" + name + "' (" + port + ") is not on a body at this level: not written");
      continue;
    }
    t.frames.push_back({name, model.frame_link[f], model.frame_pose[f]});
  }
  return t;
}

std::string formatNumber(double x) {
  if (x == 0.0) return "0";  // also −0
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string formatVector(const Vec3& v) {
  // Rounding residue of rotations (1e-16 where the exact value is 0) is written as 0: below
  // 1e-15 of the vector's size it changes no result at any tolerance a test could state.
  const double tiny = 1e-15 * std::max(1.0, v.cwiseAbs().maxCoeff());
  auto f = [&](double x) { return formatNumber(std::abs(x) < tiny ? 0.0 : x); };
  return f(v.x()) + " " + f(v.y()) + " " + f(v.z());
}

std::string meshPathFor(const MeshRef& mesh, const std::string& output_dir) {
  const std::string& path = mesh.resolved.empty() ? mesh.file : mesh.resolved;
  if (output_dir.empty()) return path;
  std::error_code ec;
  const auto abs = std::filesystem::absolute(path, ec);
  const auto base = std::filesystem::absolute(output_dir, ec);
  const auto rel = std::filesystem::relative(abs, base, ec);
  return ec || rel.empty() ? path : rel.generic_string();
}

}  // namespace rs
