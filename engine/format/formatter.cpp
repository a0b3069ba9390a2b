// The formatter: FlatGraph + a level per module → one immutable Model, or a SceneError.
//
// Steps (each a function below):
//   1. presence   which links and joints are bodies at the levels in force (DESIGN.md §3)
//   2. spanning   depth-first search from the ground: tree joints and cut joints
//   3. screws     M_k and S_k of every tree joint, oriented from parent to child
//   4. loops      cut joints and the signed coordinates on each loop
//   5. inertia    per-link generalized inertia, transmission lumped at the intermediate level
//   5b. gears     gear loops, their carriers and coefficients (BuildGM, engine/format/gears.cpp)
//   6. actuation  independent coordinates; assembly (loops closed at q_init); rank and dof
#include "engine/format/model.hpp"

#include "engine/format/gears.hpp"

#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"
#include "engine/solve/losses.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace rs {

int Model::findFrame(const std::string& name) const {
  for (size_t i = 0; i < frame_name.size(); ++i)
    if (frame_name[i] == name) return static_cast<int>(i);
  return -1;
}

int Model::findCoordinate(const std::string& name) const {
  for (size_t i = 0; i < q_name.size(); ++i)
    if (q_name[i] == name) return static_cast<int>(i);
  return -1;
}

int Model::findModule(const std::string& path) const {
  for (size_t i = 0; i < module_path.size(); ++i)
    if (module_path[i] == path) return static_cast<int>(i);
  return -1;
}

int Model::findPayload(const std::string& name) const {
  for (size_t i = 0; i < payloads.size(); ++i)
    if (payloads[i].name == name) return static_cast<int>(i);
  return -1;
}

Data::Data(const Model& model)
    : link_pose(model.nlinks),
      link_twist(model.nlinks, Vec6::Zero()),
      link_bias(model.nlinks, Vec6::Zero()),
      jacobian(Mat6X::Zero(6, model.nq)),
      constraint_jacobian(MatX::Zero(model.nc, model.nq)),
      constraint_error(VecX::Zero(model.nc)),
      constraint_bias(VecX::Zero(model.nc)),
      gamma(MatX::Zero(model.dependent.size(), model.independent.size())),
      gamma_bias(VecX::Zero(model.dependent.size())),
      q_work(VecX::Zero(model.nq)),
      tree(dynamicsTreeOf(model)),
      joint_rel(model.nlinks),
      body_twist(model.nlinks, Vec6::Zero()),
      body_accel(model.nlinks, Vec6::Zero()),
      body_wrench(model.nlinks, Vec6::Zero()),
      tau(VecX::Zero(model.nq)) {
  eliminateGearRows(model, *this);  // the constant part of the loop solver for this independent set
  // The links a joint loop's closure and a spring-damper's force depend on, and every ancestor.
  std::vector<bool> read(model.nlinks, false);
  auto withAncestors = [&](int k) {
    for (; k > 0 && !read[k]; k = model.link_parent[k]) read[k] = true;
  };
  for (const CutJoint& c : model.cuts) {
    withAncestors(c.link_a);
    withAncestors(c.link_b);
  }
  for (const SpringDamper& s : model.springs)
    if (!s.torsional) {
      withAncestors(s.link_a);
      withAncestors(s.link_b);
    }
  for (int k = 1; k < model.nlinks; ++k) (read[k] ? solver_links : other_links).push_back(k);
  // The loops' constraint forces (engine/solve/losses.hpp): τ_r,v = Φ̃_vᵀ λ.
  const Eigen::Index nv = static_cast<Eigen::Index>(model.dependent.size());
  constraint_force = VecX::Zero(model.nc);
  force_system = MatX::Zero(nv, model.nc);
  force_solver.resize(nv, model.nc);
  force_rhs = VecX::Zero(nv);
  mesh_back_driven.assign(model.ngear, 0);
}

namespace {

/// The screw of a joint in its parent port's frame: revolute (a, 0), prismatic (0, a),
/// screw (a, h·a), fixed 0.
Vec6 portScrew(const FlatJoint& j) {
  Vec6 S = Vec6::Zero();
  switch (j.type) {
    case JointType::Revolute: S.head<3>() = j.axis; break;
    case JointType::Prismatic: S.tail<3>() = j.axis; break;
    case JointType::Screw:
      S.head<3>() = j.axis;
      S.tail<3>() = j.pitch * j.axis;
      break;
    default: break;
  }
  return S;
}

bool isMovable(const FlatJoint& j) { return j.type != JointType::Fixed; }

/// 1. A link or joint is a body of the model when it is main, or its module is at the low level.
bool present(const FlatGraph& g, Role role, int module) {
  return role == Role::Main || g.modules[module].level == Level::Low;
}

/// The spanning tree of a set of links and joints.
struct Spanning {
  std::vector<int> order;          ///< flat link indices in DFS preorder, ground first
  std::vector<int> tree_joint;     ///< per flat link: its tree joint (-1: ground or absent)
  std::vector<bool> reversed;      ///< per flat link: the tree joint is walked child → parent
  std::vector<int> parent;         ///< per flat link: its tree parent (flat index)
  std::vector<int> cuts;           ///< flat joint indices of cut joints, in discovery order
};

/// 2. Depth-first search from the ground over the present joints, in file order.
Spanning spanningTree(const FlatGraph& g, const std::vector<bool>& link_on, const std::vector<bool>& joint_on) {
  const int nl = static_cast<int>(g.links.size());
  std::vector<std::vector<int>> incident(nl);
  for (size_t j = 0; j < g.joints.size(); ++j) {
    if (!joint_on[j]) continue;
    incident[g.joints[j].parent_link].push_back(static_cast<int>(j));
    if (g.joints[j].child_link != g.joints[j].parent_link) incident[g.joints[j].child_link].push_back(static_cast<int>(j));
  }
  Spanning s;
  s.tree_joint.assign(nl, -1);
  s.reversed.assign(nl, false);
  s.parent.assign(nl, -1);
  std::vector<bool> visited(nl, false), used(g.joints.size(), false);
  // Iterative DFS (a chain of 100,000 links must not overflow the call stack): each frame is
  // a link and the position in its incidence list, so the preorder and the cut joints come out
  // exactly as the recursive walk would give them.
  struct Frame {
    int link;
    size_t next;
  };
  std::vector<Frame> stack;
  auto enter = [&](int link) {
    visited[link] = true;
    s.order.push_back(link);
    stack.push_back({link, 0});
  };
  enter(g.ground);
  while (!stack.empty()) {
    Frame& top = stack.back();
    if (top.next == incident[top.link].size()) {
      stack.pop_back();
      continue;
    }
    const int link = top.link;
    const int j = incident[link][top.next++];
    if (used[j]) continue;
    used[j] = true;
    const FlatJoint& fj = g.joints[j];
    const int other = fj.parent_link == link ? fj.child_link : fj.parent_link;
    if (visited[other]) {
      s.cuts.push_back(j);
      continue;
    }
    s.tree_joint[other] = j;
    s.reversed[other] = fj.child_link == link;
    s.parent[other] = link;
    enter(other);  // invalidates `top`; the loop re-reads the stack's back
  }
  (void)link_on;
  return s;
}

/// Poses of the flat links on a spanning tree at the joints' `initial` values (ground = identity).
std::vector<SE3> treePoses(const FlatGraph& g, const Spanning& s) {
  std::vector<SE3> pose(g.links.size());
  for (int link : s.order) {
    const int j = s.tree_joint[link];
    if (j < 0) continue;
    const FlatJoint& fj = g.joints[j];
    const SE3 motion = expScrew(portScrew(fj), fj.initial);
    // Forward: T_child = T_parent P_p exp(S q) P_c⁻¹; reversed: T_parent' = T_child' P_c exp(−S q) P_p⁻¹.
    const SE3 rel = s.reversed[link] ? fj.child_port * motion.inverse() * fj.parent_port.inverse()
                                     : fj.parent_port * motion * fj.child_port.inverse();
    pose[link] = pose[s.parent[link]] * rel;
  }
  return pose;
}

Diagnostic diag(const SourceMark& mark, const std::string& element, const std::string& message) {
  return Diagnostic{mark, element, message};
}

}  // namespace

/// Steps 1–6 (see the header comment); compile() adds the rotors' reflected inertia.
static Model compileStructure(const FlatGraph& g) {
  std::vector<Diagnostic> errors;
  const int nflat_links = static_cast<int>(g.links.size());
  const int nflat_joints = static_cast<int>(g.joints.size());

  // ---- 1. presence
  std::vector<bool> link_on(nflat_links), joint_on(nflat_joints);
  for (int l = 0; l < nflat_links; ++l)
    link_on[l] = l == g.ground || present(g, g.links[l].role, g.links[l].module);
  Model m;
  for (int j = 0; j < nflat_joints; ++j) {
    const FlatJoint& fj = g.joints[j];
    joint_on[j] = present(g, fj.role, fj.module);
    if (!joint_on[j] && fj.role == Role::Transmission) {
      // A transmission joint of a module above the low level that attaches a present
      // transmission link (a sub-module's, at the low level) to present links is present too:
      // it mounts that sub-module's transmission (a gearbox's housing, its output coupling).
      const int p = fj.parent_link, c = fj.child_link;
      const bool attaches = (link_on[p] && g.links[p].role == Role::Transmission) ||
                            (link_on[c] && g.links[c].role == Role::Transmission);
      joint_on[j] = attaches && link_on[p] && link_on[c];
    }
    if (!joint_on[j]) continue;
    for (int l : {fj.parent_link, fj.child_link}) {
      if (!link_on[l]) {
        errors.push_back(diag(fj.mark, fj.name,
                              "joint is present at level " + std::string(toString(g.modules[fj.module].level)) +
                                  " but connects link '" + g.links[l].name + "', a transmission element of module '" +
                                  g.modules[g.links[l].module].path + "' at level " +
                                  toString(g.modules[g.links[l].module].level) +
                                  "; make the joint a transmission joint or the link main"));
        joint_on[j] = false;
      }
    }
  }
  for (int l = 0; l < nflat_links; ++l) m.dropped_links += link_on[l] ? 0 : 1;
  for (int j = 0; j < nflat_joints; ++j) m.dropped_joints += joint_on[j] ? 0 : 1;

  // ---- 2. spanning tree
  const Spanning span = spanningTree(g, link_on, joint_on);
  std::vector<int> compiled_index(nflat_links, -1);
  for (size_t i = 0; i < span.order.size(); ++i) compiled_index[span.order[i]] = static_cast<int>(i);
  for (int l = 0; l < nflat_links; ++l) {
    if (link_on[l] && compiled_index[l] < 0)
      errors.push_back(diag(g.links[l].mark, g.links[l].name,
                            "link is not connected to the ground '" + g.links[g.ground].name +
                                "' through the joints present at the levels in force"));
  }
  if (!errors.empty()) throw SceneError(errors);

  // ---- 3. links and their tree joints: f_{parent,k} = M_k exp([S_k] q_k)
  m.nlinks = static_cast<int>(span.order.size());
  for (int k = 0; k < m.nlinks; ++k) {
    const int l = span.order[k];
    const FlatLink& fl = g.links[l];
    m.link_name.push_back(fl.name);
    m.link_flat.push_back(l);
    m.link_module.push_back(fl.module);
    m.link_role.push_back(fl.role);
    m.link_parent.push_back(span.parent[l] < 0 ? -1 : compiled_index[span.parent[l]]);
    const int j = span.tree_joint[l];
    m.link_joint.push_back(j);
    SE3 M;
    Vec6 S = Vec6::Zero();
    if (j >= 0) {
      const FlatJoint& fj = g.joints[j];
      if (!span.reversed[l]) {
        // P_p exp(S q) P_c⁻¹ = (P_p P_c⁻¹) exp(Ad_{P_c} S q)
        M = fj.parent_port * fj.child_port.inverse();
        S = Ad(fj.child_port, portScrew(fj));
      } else {
        // P_c exp(−S q) P_p⁻¹ = (P_c P_p⁻¹) exp(−Ad_{P_p} S q)
        M = fj.child_port * fj.parent_port.inverse();
        S = -Ad(fj.parent_port, portScrew(fj));
      }
    }
    m.link_M.push_back(M);
    m.link_S.push_back(S);
    m.link_q.push_back(-1);
    m.link_motion.push_back(JointMotion::of(M, S));
  }

  // Tree joints through a module's gateway port: the wrench into the module at every sample.
  // Gateways by port name, as (module, index) in module order: one look-up per tree joint (a
  // scan of every module's gateways per joint is quadratic in a model of many modules).
  std::map<std::string, std::vector<std::pair<size_t, size_t>>> gateway_at;
  for (size_t mod = 1; mod < g.modules.size(); ++mod)
    for (size_t i = 0; i < g.modules[mod].gateways.size(); ++i) gateway_at[g.modules[mod].gateways[i]].emplace_back(mod, i);
  for (int k = 1; k < m.nlinks; ++k) {
    const FlatJoint& fj = g.joints[m.link_joint[k]];
    const std::string& here = span.reversed[m.link_flat[k]] ? fj.parent_port_name : fj.child_port_name;
    const std::string& there = span.reversed[m.link_flat[k]] ? fj.child_port_name : fj.parent_port_name;
    std::vector<std::pair<size_t, size_t>> hits;  // gateways named `here` or `there`, in module order
    for (const std::string* name : {&here, &there}) {
      if (name == &there && there == here) break;
      if (auto it = gateway_at.find(*name); it != gateway_at.end()) hits.insert(hits.end(), it->second.begin(), it->second.end());
    }
    std::sort(hits.begin(), hits.end());
    for (const auto& [mod, gi] : hits) {
      GatewayJoint gj;
      gj.name = g.modules[mod].gateways[gi];
      gj.module = g.modules[mod].path;
      gj.link = k;
      gj.port = span.reversed[m.link_flat[k]] ? fj.parent_port : fj.child_port;
      m.gateway_joints.push_back(gj);
    }
  }

  // Coordinates: movable tree joints in link order, then movable cut joints.
  auto addCoordinate = [&](int j, int link) {
    const FlatJoint& fj = g.joints[j];
    m.q_name.push_back(fj.name);
    m.q_joint.push_back(j);
    m.q_link.push_back(link);
    m.q_type.push_back(fj.type);
    m.q_role.push_back(fj.role);
    m.q_actuation.push_back(fj.actuation);
    return static_cast<int>(m.q_name.size()) - 1;
  };
  for (int k = 1; k < m.nlinks; ++k)
    if (isMovable(g.joints[m.link_joint[k]])) m.link_q[k] = addCoordinate(m.link_joint[k], k);

  // ---- 4. cut joints and loop maps
  for (int j : span.cuts) {
    const FlatJoint& fj = g.joints[j];
    CutJoint c;
    c.link_a = compiled_index[fj.parent_link];
    c.port_a = fj.parent_port;
    c.link_b = compiled_index[fj.child_link];
    c.port_b = fj.child_port;
    c.S = portScrew(fj);
    c.motion = JointMotion::of(c.port_a, c.S);
    c.joint = j;
    c.q = isMovable(fj) ? addCoordinate(j, -1) : -1;
    m.cuts.push_back(c);
  }
  m.nq = static_cast<int>(m.q_name.size());
  m.ncut = static_cast<int>(m.cuts.size());
  m.nc = 6 * m.ncut;
  for (int c = 0; c < m.ncut; ++c) {
    // Walk both ends up to their common ancestor; a-side joints count +1, b-side −1.
    LoopMap loop;
    loop.cut = c;
    std::vector<int> path_a, path_b;
    for (int k = m.cuts[c].link_a; k > 0; k = m.link_parent[k]) path_a.push_back(k);
    for (int k = m.cuts[c].link_b; k > 0; k = m.link_parent[k]) path_b.push_back(k);
    while (!path_a.empty() && !path_b.empty() && path_a.back() == path_b.back()) {
      path_a.pop_back();
      path_b.pop_back();
    }
    for (int k : path_a)
      if (m.link_q[k] >= 0) loop.q.push_back(m.link_q[k]), loop.sign.push_back(+1.0);
    for (int k : path_b)
      if (m.link_q[k] >= 0) loop.q.push_back(m.link_q[k]), loop.sign.push_back(-1.0);
    if (m.cuts[c].q >= 0) loop.q.push_back(m.cuts[c].q), loop.sign.push_back(+1.0);
    m.loops.push_back(loop);
  }

  // Limits and the assembly guess.
  m.q_lower.resize(m.nq);
  m.q_upper.resize(m.nq);
  m.q_velocity.resize(m.nq);
  m.q_effort.resize(m.nq);
  m.q_init.resize(m.nq);
  for (int i = 0; i < m.nq; ++i) {
    const FlatJoint& fj = g.joints[m.q_joint[i]];
    m.q_lower[i] = fj.limits.lower;
    m.q_upper[i] = fj.limits.upper;
    m.q_velocity[i] = fj.limits.velocity;
    m.q_effort[i] = fj.limits.effort;
    m.q_init[i] = fj.initial;
  }
  // Bearing friction of every joint present; no train lumped yet (compile: addLumpedTrains).
  m.q_friction.resize(m.nq);
  for (int i = 0; i < m.nq; ++i) m.q_friction[i] = g.joints[m.q_joint[i]].friction;
  m.q_efficiency = VecX::Ones(m.nq);
  m.q_reverse_efficiency = VecX::Ones(m.nq);

  // ---- 5. inertia at the level in force
  // Lumping needs where each transmission link sits on its host: take the poses of the
  // whole graph (every element present) at the joints' initial values.
  std::vector<bool> all_links(nflat_links, true), all_joints(nflat_joints, true);
  const Spanning full = spanningTree(g, all_links, all_joints);
  const std::vector<SE3> full_pose = treePoses(g, full);
  m.link_inertia.assign(m.nlinks, Mat6::Zero());
  m.link_mass.assign(m.nlinks, 0.0);
  for (int k = 0; k < m.nlinks; ++k) {
    const FlatLink& fl = g.links[m.link_flat[k]];
    if (fl.has_inertia) {
      m.link_inertia[k] = spatialInertia(fl.inertia);
      m.link_mass[k] = fl.inertia.mass;
    }
  }
  for (int l = 0; l < nflat_links; ++l) {
    const FlatLink& fl = g.links[l];
    if (link_on[l] || !fl.has_inertia || fl.host < 0) continue;
    if (g.modules[fl.module].level != Level::Intermediate) continue;
    const int host = compiled_index[fl.host];
    if (host < 0) continue;
    // Rigidly lumped by the parallel-axis theorem: J_host += Ad_{T⁻¹}ᵀ J_l Ad_{T⁻¹}, T = T_host,l.
    const SE3 T_host_l = full_pose[fl.host].inverseTimes(full_pose[l]);
    m.link_inertia[host] += transformInertia(T_host_l, spatialInertia(fl.inertia));
    m.link_mass[host] += fl.inertia.mass;
  }

  // Frames: every present link and its ports.
  for (int k = 0; k < m.nlinks; ++k) {
    const FlatLink& fl = g.links[m.link_flat[k]];
    m.frame_name.push_back(fl.name);
    m.frame_link.push_back(k);
    m.frame_pose.push_back(SE3());
    for (const Port& p : fl.ports) {
      m.frame_name.push_back(fl.name + "." + p.name);
      m.frame_link.push_back(k);
      m.frame_pose.push_back(p.pose);
    }
  }
  for (const FlatModule& mod : g.modules) {
    m.module_path.push_back(mod.path);
    m.module_level.push_back(mod.level);
  }

  // ---- 5b. gear loops: every mesh present closes one, k·q = offset at the written q_init
  {
    TransmissionExtraction t = extractTransmission(g, m);
    m.gears = std::move(t.gears);
    m.gear_loops = std::move(t.loops);
    m.motors = std::move(t.motors);
    m.ngear = static_cast<int>(m.gear_loops.size());
    m.nc = 6 * m.ncut + m.ngear;
    // Losses (engine/solve/losses.hpp): each mesh's efficiencies, each rotor's friction.
    for (GearLoop& gl : m.gear_loops) {
      gl.efficiency = g.meshes[gl.mesh].efficiency;
      gl.reverse_efficiency = g.meshes[gl.mesh].reverse_efficiency;
    }
    for (MotorRotor& rotor : m.motors) {
      const std::optional<MotorSpec>& spec = g.links[m.link_flat[rotor.link]].motor;
      if (spec && spec->friction) rotor.friction = *spec->friction;
    }
  }

  // Payloads on the link of their port; a port on a transmission link that is not a body at the
  // levels in force rides on its host, where that link is lumped.
  for (const FlatPayload& fp : g.payloads) {
    PayloadBody p;
    p.name = fp.name;
    p.port_name = fp.port_name;
    p.body = fp.inertia;
    p.port = fp.port;
    int link = compiled_index[fp.link];
    if (link < 0 && g.links[fp.link].host >= 0 && compiled_index[g.links[fp.link].host] >= 0) {
      const int host = g.links[fp.link].host;
      p.port = full_pose[host].inverseTimes(full_pose[fp.link]) * fp.port;
      link = compiled_index[host];
    }
    if (link <= 0) {
      errors.push_back(diag(fp.mark, "payload " + fp.name,
                            link == 0 ? "the payload's port '" + fp.port_name + "' is on the ground: it would move with nothing"
                                      : "the payload's port '" + fp.port_name + "' is on link '" + g.links[fp.link].name +
                                            "', which is not a body at the levels in force"));
      continue;
    }
    p.link = link;
    // J_link = Ad_{T⁻¹}ᵀ J_port Ad_{T⁻¹}, T = T_link_port (the body's inertia is given in the port frame).
    p.inertia = transformInertia(p.port, spatialInertia(fp.inertia));
    m.payloads.push_back(p);
  }

  // Spring-dampers are transmission elements: they act when their module is at the low level.
  for (const FlatSpring& fs : g.springs) {
    if (g.modules[fs.module].level != Level::Low) continue;
    SpringDamper sd;
    sd.name = fs.name;
    sd.torsional = fs.type == SpringType::Torsional;
    sd.stiffness = fs.stiffness;
    sd.damping = fs.damping;
    sd.rest = fs.rest;
    sd.preload = fs.preload;
    sd.table_length = fs.table_length;
    sd.table_force = fs.table_force;
    if (sd.torsional) {
      sd.q = -1;
      for (int i = 0; i < m.nq; ++i)
        if (m.q_joint[i] == fs.joint) sd.q = i;
      if (sd.q < 0) {
        errors.push_back(diag(fs.mark, fs.name, "the spring's joint is not present at the levels in force"));
        continue;
      }
    } else {
      sd.link_a = compiled_index[fs.link_a];
      sd.link_b = compiled_index[fs.link_b];
      if (sd.link_a < 0 || sd.link_b < 0) {
        errors.push_back(diag(fs.mark, fs.name, "an end of the spring is on a link not present at the levels in force"));
        continue;
      }
      sd.point_a = fs.point_a;
      sd.point_b = fs.point_b;
    }
    m.springs.push_back(sd);
  }
  if (!errors.empty()) throw SceneError(errors);

  // ---- 6. independent coordinates, assembly, rank and degrees of freedom
  // A main joint driven through a transmission follows it when its module is at the low level,
  // or when a present transmission couples it (a gear loop, or a joint loop through a
  // transmission joint); a motor joint present is driven.
  std::vector<bool> coupled(m.nq, false);
  for (const GearLoop& gl : m.gear_loops)
    for (int i : gl.q) coupled[i] = true;
  for (const LoopMap& l : m.loops) {
    bool through_transmission = false;
    for (int i : l.q) through_transmission = through_transmission || m.q_role[i] == Role::Transmission;
    if (through_transmission)
      for (int i : l.q) coupled[i] = true;
  }
  for (int i = 0; i < m.nq; ++i) {
    const FlatJoint& fj = g.joints[m.q_joint[i]];
    const bool low = g.modules[fj.module].level == Level::Low;
    const bool driven = fj.actuation == Actuation::Direct ||
                        (fj.actuation == Actuation::Transmission && !low && !coupled[i]) ||
                        fj.actuation == Actuation::Motor;
    (driven ? m.independent : m.dependent).push_back(i);
  }
  if (m.nc == 0) {
    m.dof = m.nq;
    m.rank = 0;
    m.actuated = static_cast<int>(m.independent.size()) == m.nq ? Actuated::Exact : Actuated::Under;
    return m;
  }
  Data data(m);
  VecX q = m.q_init;
  const LoopSolveResult closed = solveLoops(m, data, q, 1e-12, 100);
  if (!closed.converged) {
    std::ostringstream msg;
    msg << "the loop(s) closed by this joint cannot be assembled from the joints' initial values (residual "
        << closed.residual << " after " << closed.iterations
        << " Newton steps); give `initial` values near an assembled configuration";
    const FlatJoint& fj = g.joints[m.ncut > 0 ? m.cuts[0].joint : m.q_joint[m.gear_loops[0].q[0]]];
    throw SceneError({diag(fj.mark, fj.name, msg.str())});
  }
  m.q_init = q;
  loopJacobian(m, data, q);
  m.rank = numericalRank(data.constraint_jacobian);
  m.dof = m.nq - m.rank;
  MatX phi_v(m.nc, m.dependent.size());
  for (size_t i = 0; i < m.dependent.size(); ++i) phi_v.col(i) = data.constraint_jacobian.col(m.dependent[i]);
  const int rank_v = numericalRank(phi_v);
  if (rank_v < static_cast<int>(m.dependent.size()))
    m.actuated = Actuated::Under;
  else if (rank_v < m.rank)
    m.actuated = Actuated::Redundant;
  else
    m.actuated = Actuated::Exact;
  return m;
}

/// The reflected inertia of the motor rotors of intermediate-level modules (DESIGN.md §3):
/// with the rotors present (those modules at the low level), the motor rates follow from the
/// independent coordinates P of the intermediate model, q̇_m = h_m q̇_P (the row of G_P⁻¹, G_P
/// the rates of P per actuator rate of the low model), and each rotor's spin energy ½ I_a q̇_m²
/// adds I_a h_mᵀ h_m to the armature on P. For one motor geared N:1 onto one joint, N² I_a.
static void addReflectedRotorInertia(const FlatGraph& g, Model& m) {
  bool any = false;
  FlatGraph low = g;
  for (FlatModule& mod : low.modules)
    if (mod.level == Level::Intermediate) {
      mod.level = Level::Low;
      any = true;
    }
  if (!any) return;
  bool has_rotor = false;
  for (const FlatLink& l : g.links)
    has_rotor |= l.motor.has_value() && g.modules[l.module].level == Level::Intermediate;
  if (!has_rotor) return;
  const Model ml = compileStructure(low);
  Data dl(ml);
  loopVelocityMap(ml, dl, ml.q_init);
  const int nP = static_cast<int>(m.independent.size());
  const int nu = static_cast<int>(ml.independent.size());
  // G_P: rates of the intermediate model's independent coordinates per actuator rate of the low model.
  MatX G(nP, nu);
  for (int r = 0; r < nP; ++r) {
    const int i = ml.findCoordinate(m.q_name[m.independent[r]]);
    for (int c = 0; c < nu; ++c) {
      if (i < 0) {
        G(r, c) = 0.0;
      } else if (ml.independent[c] == i) {
        G(r, c) = 1.0;
      } else {
        const auto it = std::find(ml.dependent.begin(), ml.dependent.end(), i);
        G(r, c) = it == ml.dependent.end() ? 0.0 : dl.gamma(it - ml.dependent.begin(), c);
      }
    }
  }
  const MatX H = G.completeOrthogonalDecomposition().pseudoInverse();  // actuator rates per P rate
  m.armature = MatX::Zero(m.nq, m.nq);
  for (const MotorRotor& rotor : ml.motors) {
    const FlatLink& fl = low.links[ml.link_flat[rotor.link]];
    if (g.modules[fl.module].level != Level::Intermediate) continue;  // already a body of its own
    const auto it = std::find(ml.independent.begin(), ml.independent.end(), rotor.q);
    if (it == ml.independent.end()) continue;
    double Ia = rotor.rotor_inertia;
    if (!(Ia > 0.0) && fl.has_inertia) {
      // About its own axis when no rotor inertia is written: sᵀ I_c s with s the joint axis in the link frame.
      const Vec3 s = ml.link_S[rotor.link].head<3>();
      Ia = s.dot(fl.inertia.I_com * s);
    }
    const Eigen::Index c = it - ml.independent.begin();
    const VecX h = H.row(c).transpose();
    for (int a = 0; a < nP; ++a)
      for (int b = 0; b < nP; ++b) m.armature(m.independent[a], m.independent[b]) += Ia * h[a] * h[b];
    // The joint its drive actuates: Σ_a h_a G_ac = 1 (H G = 1) splits the rotor's own motor rate
    // over P; the largest share h_a G_ac is the reducer's output. (The HR120's U rotor follows
    // q_L + q_U through the parallelogram, h_L = h_U, yet its motor moves U alone: G_Lc = 0.)
    ReflectedRotor rr;
    rr.name = fl.name;
    rr.inertia = Ia;
    double share = -1.0;
    for (int a = 0; a < nP; ++a) {
      if (h[a] == 0.0) continue;
      rr.q.push_back(m.independent[a]);
      rr.h.push_back(h[a]);
      if (std::abs(h[a] * G(a, c)) > share) {
        share = std::abs(h[a] * G(a, c));
        rr.joint = m.independent[a];
      }
    }
    m.reflected_rotors.push_back(std::move(rr));
  }
}

/// The losses of intermediate-level modules' transmissions, lumped at the joints they drive
/// (engine/solve/losses.hpp): with those modules at the low level (model ml, at its assembly
/// configuration), the rates of the intermediate model's independent coordinates P and the
/// motors are related by q̇_P = G q̇_u, q̇_u = H q̇_P (H = G⁺, as for the reflected inertia).
///   - friction of a rotor or a transmission joint present only at the low level: its rate is
///     q̇_e = (row e of [1; Γ]) H q̇_P, so it acts on P through h = that row (ReflectedFriction);
///   - each P's train efficiency: with q̇_P = e_P (the other main joints held) and a unit load on
///     P's coordinate, η_P = 1 / (τ_u·q̇_u) through the lossy meshes, and with the load reversed
///     η'_P = −τ_u·q̇_u (gearLoopForces).
static void addLumpedTrains(const FlatGraph& g, Model& m) {
  bool any_intermediate = false;
  for (const FlatModule& mod : g.modules) any_intermediate |= mod.level == Level::Intermediate;
  if (!any_intermediate) return;
  // Anything to lump: a lossy mesh, a rotor's or a transmission joint's friction in such a module.
  bool any_loss = false;
  for (const FlatMesh& fm : g.meshes)
    any_loss |= g.modules[fm.module].level == Level::Intermediate && (fm.efficiency < 1.0 || fm.reverse_efficiency < 1.0);
  for (const FlatLink& l : g.links)
    any_loss |= g.modules[l.module].level == Level::Intermediate && l.motor && l.motor->friction && l.motor->friction->any();
  for (const FlatJoint& j : g.joints)
    any_loss |= g.modules[j.module].level == Level::Intermediate && j.role == Role::Transmission && j.friction.any();
  if (!any_loss) return;
  FlatGraph low = g;
  for (FlatModule& mod : low.modules)
    if (mod.level == Level::Intermediate) mod.level = Level::Low;
  const Model ml = compileStructure(low);
  Data dl(ml);
  loopVelocityMap(ml, dl, ml.q_init);
  const int nP = static_cast<int>(m.independent.size());
  const int nu = static_cast<int>(ml.independent.size());
  // The rate of each ml coordinate per actuator rate: [1; Γ] rows.
  auto rateRow = [&](int i, int c) {
    if (i < 0) return 0.0;
    if (dl.independent_index[i] >= 0) return dl.independent_index[i] == c ? 1.0 : 0.0;
    const int v = dl.dependent_index[i];
    return v >= 0 && ml.nc > 0 ? dl.gamma(v, c) : 0.0;
  };
  MatX G(nP, nu);
  for (int r = 0; r < nP; ++r) {
    const int i = ml.findCoordinate(m.q_name[m.independent[r]]);
    for (int c = 0; c < nu; ++c) G(r, c) = rateRow(i, c);
  }
  const MatX H = G.completeOrthogonalDecomposition().pseudoInverse();  // actuator rates per P rate

  // Frictions of elements present only at the low level, reflected through h = [1; Γ]_e H.
  auto reflect = [&](int i, const Friction& f) {
    ReflectedFriction rf;
    rf.name = ml.q_name[i];
    rf.friction = f;
    for (int r = 0; r < nP; ++r) {
      double h = 0.0;
      for (int c = 0; c < nu; ++c) h += rateRow(i, c) * H(c, r);
      if (std::abs(h) > 1e-12) {
        rf.q.push_back(m.independent[r]);
        rf.h.push_back(h);
      }
    }
    if (!rf.q.empty()) m.reflected_friction.push_back(rf);
  };
  for (const MotorRotor& rotor : ml.motors) {
    const FlatLink& fl = low.links[ml.link_flat[rotor.link]];
    if (g.modules[fl.module].level == Level::Intermediate && rotor.friction.any()) reflect(rotor.q, rotor.friction);
  }
  for (int i = 0; i < ml.nq; ++i) {
    const FlatJoint& fj = low.joints[ml.q_joint[i]];
    if (g.modules[fj.module].level == Level::Intermediate && fj.role == Role::Transmission && ml.q_friction[i].any() &&
        m.findCoordinate(ml.q_name[i]) < 0)  // a joint present in m has its own friction already
      reflect(i, ml.q_friction[i]);
  }

  // Train efficiencies seen from each driven main joint of an intermediate-level module.
  if (!meshesLosePower(ml) || ml.actuated != Actuated::Exact) return;
  std::vector<GearMeshForce> meshes;
  VecX qd = VecX::Zero(ml.nq), tau_u = VecX::Zero(nu), qd_u(nu);
  for (int r = 0; r < nP; ++r) {
    const int P = m.independent[r];
    if (g.modules[g.joints[m.q_joint[P]].module].level != Level::Intermediate) continue;
    const int i = ml.findCoordinate(m.q_name[P]);
    if (i < 0) continue;
    // q̇_P = e_r: the motors' rates, and every coordinate's.
    qd.setZero();
    for (int c = 0; c < nu; ++c) qd[ml.independent[c]] = qd_u[c] = H(c, r);
    completeVelocity(ml, dl, qd);
    if (std::abs(qd[i] - 1.0) > 1e-9 || qd_u.norm() == 0.0) continue;  // the motors cannot move P alone
    double motor_power[2];
    for (int sense = 0; sense < 2; ++sense) {
      dl.tau.setZero();
      dl.tau[i] = sense == 0 ? 1.0 : -1.0;  // a unit load on P, resisting (0) or driving (1) its motion
      gearLoopForces(ml, dl, qd, true, meshes, &tau_u);
      motor_power[sense] = tau_u.dot(qd_u);
    }
    // Forward: the load takes 1 W for η_P = 1 / P_motor; reverse: the motors receive η'_P = −P_motor.
    if (motor_power[0] > 0.0) m.q_efficiency[P] = std::min(1.0, 1.0 / motor_power[0]);
    if (motor_power[1] < 0.0) m.q_reverse_efficiency[P] = std::min(1.0, -motor_power[1]);
  }
}

/// The joint frame of a tree joint with screw S = (ω, v) in its link's frame: z along the
/// axis, origin on it. A turning screw has its axis through r = ω × v / |ω|² with pitch
/// h = ω·v / |ω|², so S' = Ad_{X⁻¹} S = (|ω| ẑ, h|ω| ẑ); a sliding one (ω = 0) gives (0, |v| ẑ).
static JointFrame jointFrameOf(const Vec6& S) {
  JointFrame f;
  const Vec3 w = S.head<3>(), v = S.tail<3>();
  Vec3 z;
  if (w.squaredNorm() > 0.0) {
    f.w = w.norm();
    f.v = w.dot(v) / f.w;
    z = w / f.w;
    f.X.p = w.cross(v) / w.squaredNorm();
  } else if (v.squaredNorm() > 0.0) {
    f.v = v.norm();
    z = v / f.v;
  } else {
    return f;  // fixed: the link's own frame
  }
  // x: the coordinate axis least aligned with z, made orthogonal to it; y = z × x.
  Eigen::Index least = 0;
  z.cwiseAbs().minCoeff(&least);
  Vec3 x = Vec3::Unit(least) - z * z[least];
  x.normalize();
  f.X.R.col(0) = x;
  f.X.R.col(1) = z.cross(x);
  f.X.R.col(2) = z;
  return f;
}

/// Joint frames for the RNEA: X_k, M'_k = X_p⁻¹ M_k X_k, S'_k and the inertia in the joint
/// frame, J'_k = Ad_{X_k}ᵀ J_k Ad_{X_k}.
static void addJointFrames(Model& m) {
  m.link_joint_frame.assign(m.nlinks, JointFrame{});
  for (int k = 1; k < m.nlinks; ++k) {
    JointFrame f = m.link_q[k] >= 0 ? jointFrameOf(m.link_S[k]) : JointFrame{};
    const SE3& X_parent = m.link_joint_frame[m.link_parent[k]].X;
    f.M = X_parent.inverse() * m.link_M[k] * f.X;
    f.inertia = transformInertia(f.X.inverse(), m.link_inertia[k]);
    m.link_joint_frame[k] = f;
  }
}

Model compile(const FlatGraph& g) {
  Model m = compileStructure(g);
  addReflectedRotorInertia(g, m);
  addLumpedTrains(g, m);
  addJointFrames(m);
  // Payloads in the RNEA's frame of their link: J' = Ad_Xᵀ J Ad_X, X = T_link,joint.
  for (PayloadBody& p : m.payloads) p.joint_inertia = transformInertia(m.link_joint_frame[p.link].X.inverse(), p.inertia);
  return m;
}

}  // namespace rs
