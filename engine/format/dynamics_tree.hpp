// The tree the inverse dynamics and the mass matrix walk: the compiled links folded into fewer
// bodies, with the same results.
//
// Two kinds of link need no body of their own:
// - A fixed link (no coordinate on its tree joint) moves with its parent: its inertia adds to the
//   parent's body, in that body's frame, once.
// - A rotor: a link on a revolute joint whose inertia, with the fixed links it carries, does not
//   change as it turns (Ad_{exp(S'θ)}ᵀ J Ad_{exp(S'θ)} = J, i.e. ad_{S'}ᵀ J + J ad_{S'} = 0: mass
//   centred on its axis and an axial inertia tensor), and that carries nothing that moves: a
//   gear, shaft or motor rotor turning about an axis fixed in its carrier. Expressed in the
//   carrying body's frame its inertia J is constant, its screw S is constant, and with b = J S
//   (its momentum per unit rate) and its rate q̇, the wrench it passes to the carrier is
//     F_r = J V̇_c + b q̈ − ad_{V_c}ᵀ (J V_c + b q̇),
//   (V_c, V̇_c the carrier's twist and acceleration), and its joint torque is
//     τ_r = Sᵀ F_r = bᵀ V̇_c + Sᵀ b q̈ − q̇ (ad_{V_c} S)ᵀ b,
//   since Sᵀ ad_Vᵀ (J V) = 0 for such a J. Its gyroscopic torque on the carrier is the
//   −ad_{V_c}ᵀ b q̇ term: nothing is left out. J adds to the carrier's body like a fixed link's.
// Main links, the links of gateways, payloads and spring-dampers keep their own bodies, so that
// their joint wrenches (Data::body_wrench) stay readable and their external wrenches apply as
// before. The HR120 at the low level: 40 links, 10 bodies and 17 rotors.
#pragma once

#include "engine/lie/se3.hpp"

#include <cmath>
#include <vector>

namespace rs {

struct Model;

/// T = M exp([S'] q) for a screw along z, S' = (0, 0, w, 0, 0, v): R = R_M Rz(w q),
/// p = p_M + v q · (R_M ẑ). The joint transform of a body or a rotor in its carrier's frame.
inline void zScrewMotion(const SE3& M, double w, double v, double q, SE3& T) {
  // M read into locals first: T and M could alias, and the compiler would reload M after each write.
  const Vec3 x = M.R.col(0), y = M.R.col(1), z = M.R.col(2), p = M.p;
  if (w != 0.0) {
    double s, c;
    sincos(w * q, &s, &c);
    T.R.col(0) = c * x + s * y;
    T.R.col(1) = c * y - s * x;
  } else {
    T.R.col(0) = x;
    T.R.col(1) = y;
  }
  T.R.col(2) = z;
  T.p = p + (v * q) * z;
}

/// A body of the dynamics tree: a compiled link, the fixed links folded into it and its rotors'
/// inertia. Its frame is its link's joint frame (Model::link_joint_frame).
struct TreeBody {
  int link = 0;                   ///< the compiled link whose tree joint is this body's
  int parent = -1;                ///< the body it hangs from (index into DynamicsTree::bodies), −1 for the ground
  int q = -1;                     ///< its joint's coordinate, −1 when fixed
  SE3 M;                          ///< its frame in the parent body's frame at q = 0
  double w = 0.0, v = 0.0;        ///< its screw S' = (0, 0, w, 0, 0, v) in its own frame
  Mat6 inertia = Mat6::Zero();    ///< its link's, its folded links' and its rotors' inertia, in its frame
  int first_rotor = 0;            ///< its rotors: DynamicsTree::rotors[first_rotor, end_rotor)
  int end_rotor = 0;
};

/// A rotor folded into the body that carries it (see the header comment).
struct TreeRotor {
  int link = 0;                   ///< its compiled link
  int q = -1;                     ///< its joint's coordinate
  int body = 0;                   ///< the carrying body (index into DynamicsTree::bodies; 0 is the ground)
  Vec6 S = Vec6::Zero();          ///< its screw in the carrier's frame
  Vec6 momentum = Vec6::Zero();   ///< b = J S in the carrier's frame
  double inertia = 0.0;           ///< Sᵀ J S, its inertia about its own axis
  SE3 M;                          ///< its joint frame in the carrier's frame at q = 0
  double w = 0.0, v = 0.0;        ///< its screw in its own joint frame, (0, 0, w, 0, 0, v)
};

/// The bodies and rotors of one model, in tree order (a parent before its children).
struct DynamicsTree {
  std::vector<TreeBody> bodies;   ///< [0] is the ground (link 0), then the bodies by ascending link
  std::vector<TreeRotor> rotors;  ///< grouped by carrying body, in body order
  std::vector<int> link_body;     ///< per link: the body it is or is folded into, −1 when it is in a rotor
  std::vector<int> link_rotor;    ///< per link: the rotor it is or is folded into, −1 otherwise
  std::vector<SE3> link_to_frame; ///< per link: T_{link frame, carrier frame}, the carrier its body's or its rotor's joint frame
};

/// Folds the model's links into bodies and rotors (every link its own body when none folds).
DynamicsTree dynamicsTreeOf(const Model& model);

}  // namespace rs
