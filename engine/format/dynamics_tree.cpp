// Folding the compiled links into the dynamics tree's bodies and rotors.
#include "engine/format/dynamics_tree.hpp"

#include "engine/format/model.hpp"

#include <algorithm>

namespace rs {

namespace {

/// ad_{S} as a 6×6 matrix for S = (0, 0, w, 0, 0, v): [[ω] 0; [v] [ω]].
Mat6 adOfZScrew(double w, double v) {
  Mat6 ad = Mat6::Zero();
  ad(0, 1) = -w;
  ad(1, 0) = w;
  ad(3, 4) = -w;
  ad(4, 3) = w;
  ad(3, 1) = -v;
  ad(4, 0) = v;
  return ad;
}

/// True when J does not change as its link turns by S' = (0, 0, w, 0, 0, v): ad_{S'}ᵀ J + J ad_{S'} = 0,
/// to round-off (1e-12 of |J|; a massless link keeps its zero inertia).
bool invariantUnder(const Mat6& J, double w, double v) {
  const Mat6 ad = adOfZScrew(w, v);
  const double size = J.norm();
  return (ad.transpose() * J + J * ad).norm() <= 1e-12 * size;
}

}  // namespace

DynamicsTree dynamicsTreeOf(const Model& model) {
  const int n = model.nlinks;
  DynamicsTree tree;
  tree.link_body.assign(n, -1);
  tree.link_rotor.assign(n, -1);
  tree.link_to_frame.assign(n, SE3());
  // A model still being compiled (compile() closes its loops with a Data before the joint frames
  // and inertias exist) has no dynamics yet: no bodies.
  if (n == 0 || static_cast<int>(model.link_joint_frame.size()) != n) return tree;

  // Links whose own wrench or external wrench a caller may use keep their own bodies.
  std::vector<bool> kept(n, false);
  for (int k = 1; k < n; ++k) kept[k] = model.link_role[k] == Role::Main;
  for (const GatewayJoint& g : model.gateway_joints)
    if (g.link > 0) kept[g.link] = true;
  for (const PayloadBody& p : model.payloads)
    if (p.link > 0) kept[p.link] = true;
  for (const SpringDamper& s : model.springs)
    if (!s.torsional) {
      if (s.link_a > 0) kept[s.link_a] = true;
      if (s.link_b > 0) kept[s.link_b] = true;
    }
  // carries_only_fixed[k]: every link outboard of k is fixed and foldable (children come after parents).
  std::vector<bool> carries_only_fixed(n, true);
  for (int k = n - 1; k > 0; --k) {
    const int p = model.link_parent[k];
    if (model.link_q[k] >= 0 || kept[k] || !carries_only_fixed[k]) carries_only_fixed[p] = false;
  }

  // own_and_fixed[k]: the inertia of k and the fixed links it carries, in k's joint frame (whole
  // where carries_only_fixed[k]: a rotor candidate's).
  std::vector<Mat6> own_and_fixed(n);
  for (int k = 0; k < n; ++k) own_and_fixed[k] = model.link_joint_frame[k].inertia;
  for (int k = n - 1; k > 0; --k)
    if (model.link_q[k] < 0 && !kept[k])
      own_and_fixed[model.link_parent[k]] += transformInertia(model.link_joint_frame[k].M, own_and_fixed[k]);

  // frame[k]: T_{carrier frame, k's joint frame}, the carrier being k's body's or rotor's frame.
  std::vector<SE3> frame(n);
  std::vector<Mat6> rotor_inertia;  // per rotor, about its own joint frame
  tree.bodies.push_back(TreeBody{});  // the ground
  tree.link_body[0] = 0;
  for (int k = 1; k < n; ++k) {
    const int p = model.link_parent[k];
    const JointFrame& f = model.link_joint_frame[k];
    if (tree.link_rotor[p] >= 0) {
      // A fixed link on a rotor (carries_only_fixed): part of that rotor.
      tree.link_rotor[k] = tree.link_rotor[p];
      frame[k] = frame[p] * f.M;
      continue;
    }
    const int carrier = tree.link_body[p];
    if (model.link_q[k] < 0 && !kept[k]) {
      tree.link_body[k] = carrier;
      frame[k] = frame[p] * f.M;
      continue;
    }
    // A rotor when it turns, carries only fixed links and keeps its inertia as it turns: its
    // inertia with theirs, in its joint frame, tested.
    if (model.link_q[k] >= 0 && !kept[k] && carries_only_fixed[k]) {
      const Mat6& J = own_and_fixed[k];
      if (invariantUnder(J, f.w, f.v)) {
        TreeRotor r;
        r.link = k;
        r.q = model.link_q[k];
        r.body = carrier;
        r.M = frame[p] * f.M;
        r.w = f.w;
        r.v = f.v;
        tree.link_rotor[k] = static_cast<int>(tree.rotors.size());
        tree.rotors.push_back(r);
        rotor_inertia.push_back(J);
        frame[k] = SE3();
        continue;
      }
    }
    TreeBody b;
    b.link = k;
    b.parent = carrier;
    b.q = model.link_q[k];
    b.M = frame[p] * f.M;
    b.w = f.w;
    b.v = f.v;
    tree.link_body[k] = static_cast<int>(tree.bodies.size());
    tree.bodies.push_back(b);
    frame[k] = SE3();
  }

  // Inertias: each link's into its body, each rotor's (constant in its carrier's frame) into its carrier.
  for (int k = 1; k < n; ++k) {
    if (tree.link_body[k] < 0) continue;
    TreeBody& b = tree.bodies[tree.link_body[k]];
    b.inertia += b.link == k ? model.link_joint_frame[k].inertia : transformInertia(frame[k], model.link_joint_frame[k].inertia);
  }
  for (size_t i = 0; i < tree.rotors.size(); ++i) {
    TreeRotor& r = tree.rotors[i];
    const Mat6 J = transformInertia(r.M, rotor_inertia[i]);
    Vec6 S_own;
    S_own << 0.0, 0.0, r.w, 0.0, 0.0, r.v;
    r.S = Ad(r.M, S_own);
    r.momentum = J * r.S;
    r.inertia = r.S.dot(r.momentum);
    tree.bodies[r.body].inertia += J;
  }
  // Link k's frame in its carrier's: T_{link, carrier} = X_k · frame[k]⁻¹.
  for (int k = 1; k < n; ++k) tree.link_to_frame[k] = model.link_joint_frame[k].X * frame[k].inverse();

  // Rotors grouped by carrier, in body order, and each body's range.
  std::vector<int> order(tree.rotors.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return tree.rotors[a].body < tree.rotors[b].body; });
  std::vector<TreeRotor> sorted;
  std::vector<int> new_index(order.size());
  for (size_t i = 0; i < order.size(); ++i) {
    sorted.push_back(tree.rotors[order[i]]);
    new_index[order[i]] = static_cast<int>(i);
  }
  tree.rotors = sorted;
  for (int k = 1; k < n; ++k)
    if (tree.link_rotor[k] >= 0) tree.link_rotor[k] = new_index[tree.link_rotor[k]];
  for (TreeBody& b : tree.bodies) b.first_rotor = b.end_rotor = 0;
  for (size_t i = 0; i < tree.rotors.size(); ++i) {
    TreeBody& b = tree.bodies[tree.rotors[i].body];
    if (b.end_rotor == 0) b.first_rotor = static_cast<int>(i);
    b.end_rotor = static_cast<int>(i) + 1;
  }
  return tree;
}

}  // namespace rs
