// The singular set of a frame's positional Jacobian J_p (3 × n, ground axes), for the workspace
// (engine/solve/workspace.hpp): singular points refined from the samples with a small σ_m, and
// curves traced from them by continuation (Haug, Luh, Adkins & Wang 1996).
//
// What "singular" means: rank J_p < m, m its generic rank, over every sampled coordinate that
// moves the frame. For a wrist centre the wrist joints do not move it (their columns are zero)
// and J_p is in effect the 3 × 3 of the positioning joints; for a tool point off the wrist
// centre the wrist joints move it too, and the set is where even the whole arm, wrist included,
// cannot move the point in some direction: rank of the 3 × 6 J_p < 3 (the points the workspace's
// boundary surfaces can come from), not the arm's own singular set carried along by the wrist.
// All of it is the zero set of the smooth augmented system
//   G(q, η) = [ J_pᵀ E η ; (ηᵀη − 1) / 2 ] = 0      (E: 3 × m, the basis of the plane of motion
//                                                    when m = 2, I when m = 3)
// in the effective coordinates (columns of J_p not identically zero): J_pᵀ E η = 0 with |η| = 1
// says η ⊥ range(J_p), whatever the number of columns.
// Refinement: minimum-norm Newton steps x ← Π(x − (∂G/∂x)⁺ G(x)), x = (q_eff, η), η started at
// the left singular vector of σ_m and Π the projection onto the joint limits, to |G| ≤ tol.
// This lands on the set whatever its codimension in joint space: 1 for a square J_p, where σ_m
// behaves as |det J_p| and the scalar Newton step q ← q − σ_m ∇σ_m / |∇σ_m|² would do; 3 for the
// tool point of a 6-axis arm (3 × 5 effective columns), where σ_m near the set is the norm of a
// 3-vector and that scalar step jumps from one side of the set to the other without converging
// (the HR120's tool point refined 1 candidate of 491 that way). A candidate that Newton drives
// through a limit, towards a singularity beyond it (the HR120's straight elbow at q_U = −80°,
// past its −70° limit), is held on the limit and kept only if the set crosses the limit there.
// Curves: the solutions form an (m − 1)-manifold (n_eff + m unknowns, n_eff + 1 equations): a
// curve for a planar arm; for m = 3 a surface, whether J_p is square or not, sliced into curves
// by holding one coordinate fixed (one family per coordinate: for the PUMA's wrist centre q1
// fixed gives meridians, q2 fixed circles about axis 1). Predictor: the tangent, the null vector
// of ∂G/∂x (∂J_p/∂q in closed form on an open chain, by central differences with loops), the
// last tangent projected onto it; corrector: chord-Newton minimum-norm steps to |G| ≤ tol (by
// Cholesky of the small ∂G/∂x ∂G/∂xᵀ); the step halves on a failed correction or a tangent that
// turns more than 25°, and grows by 1.5 after an easy one; a branch stops at a joint limit
// (landing on it), where ∂G/∂x
// loses rank (the set meeting itself, or the slice not transversal: a coordinate held fixed
// that is constant on the set, as R1 and B on parts of the HR120 tool point's), or back at its
// start (a closed curve). A start within trace_spacing of a curve already traced in the same
// family is skipped. A slice may not move the frame at all (the HR120's wrist centre on the S
// axis with q_L or q_U held: only q_S turns): its curve maps to one point. Not traced: m = 1,
// and m = 2 without a fixed plane of motion (a tool point on a sphere); for them σ_m is refined
// by the scalar Newton step above.
// With loops every evaluation closes them from the last closed configuration nearby (the same
// assembly branch, one or two Newton steps), else from the assembly configuration.
#pragma once

#include "engine/solve/workspace.hpp"

#include <functional>
#include <vector>

namespace rs {

/// 3 × n matrices: positional Jacobians and bases in task space.
using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// The sampled problem the singular set is searched in.
struct SingularSetProblem {
  const Model* model = nullptr;  ///< the sampling model (driven main joints independent at the low level)
  int frame = -1;                ///< into Model::frame_name
  std::vector<int> cols;         ///< the sampled coordinates (indices into q)
  std::vector<double> lo, hi;    ///< their limits
  int rank = 0;                  ///< m: generic rank of J_p
  std::vector<int> eff;          ///< indices into cols of the coordinates that move the frame
  Mat3X E;                       ///< 3 × m basis of η's space; no columns: the set is not traced (m = 1, or no fixed plane)
  double extent = 1.0;           ///< largest extent of the frame's positions [m], for tolerances
};

/// sin x and cos x at once, for joint angles (|x| < 1e6): reduction by π/2 in three parts
/// (Cody–Waite), then the Taylor series on |r| ≤ π/4 to r¹⁷ and r¹⁸ (truncation below 1e-19);
/// within 2.5 ulp, an absolute error below 2e-16 (checked against sinl, cosl on 2·10⁷ angles),
/// at a third of the cost of std::sin and std::cos.
void sinCos(double x, double& s, double& c);

/// The frame's position and the columns of its positional Jacobian on an open tree, in one pass
/// along the path ground → frame (no FK of the rest of the tree, no 6 × n Jacobian). Fixed links
/// are folded into the next joint's M, and so are the outermost joints that leave the frame's
/// point where it is (a revolute whose axis passes through it, as joint 4 of a wrist centre):
/// their columns of J_p are zero. For the joints j = 1 … n left, ground outwards,
///   T_j = T_{j−1} · M'_j exp([S_j] q_j) = T_{j−1} · (R_j(q), p_j(q)),
///   R_j(q) = R0 + cos q Rc + sin q Rs,  p_j(q) = p0 + q a + (1 − cos q) b + (q − sin q) d
/// (Rodrigues, as JointMotion), the last applied to the point x only:
///   T_n x = T_{n−1} (X0 + cos q Xc + sin q Xs + q Xq),
/// and the columns in ground axes, the joint's screw S'_j = Ad_{M'_j} S_j = (ω', v') carried by
/// the pose before it:
///   ω_j = R_{j−1} ω',  c_j = v_j + ω_j × p = R_{j−1} v' + ω_j × (p − p_{j−1}).
class ChainKinematics {
 public:
  /// True when the model has no loops and no two links on the frame's path share a coordinate.
  static bool applies(const Model& m, int frame);
  /// For a frame of a model that applies.
  ChainKinematics(const Model& m, int frame);
  /// Coordinates (indices into q) whose joints move the frame, ground outwards.
  const std::vector<int>& coordinates() const { return q_; }
  /// p = p_0F(q); the columns c_j of J_p for coordinates()[j] into columns() (ground axes).
  Vec3 evaluate(const VecX& q);
  /// The columns of the last evaluate, one per coordinates() entry.
  const std::vector<Vec3>& columns() const { return col_; }
  /// The joints' axes ω_j in ground axes at the last evaluate (zero for a slide).
  const std::vector<Vec3>& axes() const { return w_; }

 private:
  struct Joint {
    bool rotates = false;
    Mat3 R0, Rc, Rs;      // R_j(q) in the previous joint's link frame
    Vec3 p0, a, b, d;     // p_j(q)
    Vec3 w, v;            // S'_j in the previous joint's link frame
  };
  std::vector<Joint> joint_;
  std::vector<int> q_;
  Vec3 X0_, Xc_, Xs_, Xq_;  // the point through the last joint
  std::vector<Vec3> col_, w_, o_;  // columns, ω_j and p_{j−1} (scratch)
};

/// A frame's position and its positional Jacobian on the sampled coordinates, loops closed
/// (one per thread: it owns the Data). An open tree is evaluated by ChainKinematics.
class PositionEvaluator {
 public:
  /// For the problem's model, frame and sampled coordinates.
  explicit PositionEvaluator(const SingularSetProblem& p);

  /// How closing the loops went.
  enum class Closure { Ok, NoClose, Limits };

  /// Closes the loops of q from the assembly configuration (dependent coordinates reset); far
  /// from it, in eight steps along the way. With `warm`, first from q's own dependent
  /// coordinates (a closed configuration nearby: same branch, one or two Newton steps).
  Closure close(VecX& q, bool warm = false);

  /// Position of the frame at a closed q and, in Jp, its positional Jacobian on the sampled
  /// coordinates (with loops J_p = J_p,u + J_p,v Γ).
  Vec3 evaluate(const VecX& q, Mat3X& Jp);
  /// The same into the evaluator's own Jacobian.
  Vec3 evaluate(const VecX& q) { return evaluate(q, Jp_); }
  /// The Jacobian of the last evaluate(q).
  const Mat3X& jacobian() const { return Jp_; }
  /// True when the frame's path is an open chain: derivative() is available.
  bool chain() const { return use_chain_; }
  /// On a chain, ∂J_p/∂q_i at the last evaluate, for the sampled coordinate cols[c], exactly:
  ///   ∂c_j/∂q_i = ω_i × c_j  for j outboard of i,   ω_j × c_i  otherwise
  /// (c_j = v_j + ω_j × p; p moves by c_i; an outboard joint's screw turns with joint i,
  /// ∂ξ_j/∂q_i = ad_{ξ_i} ξ_j, and the two together leave ω_i × c_j by the Jacobi identity;
  /// an inboard one stays, and only p moves).
  void derivative(int c, Mat3X& dJ) const;

  /// σ_m and its gradient in the sampled coordinates at a closed q, ∂σ_m/∂q_i = u_mᵀ (∂J_p/∂q_i) v_m
  /// (central differences); −1 when a perturbed configuration does not close.
  double sigmaGradient(const VecX& q, int rank, VecX& grad);
  /// σ_m at a closed q (SVD).
  double sigma(const VecX& q, int rank);

 private:
  const Model& m_;
  Data data_;
  int frame_;
  const std::vector<int>& cols_;
  bool loops_;
  bool use_chain_;
  ChainKinematics chain_;
  std::vector<int> chain_col_;  // column of J_p (index into cols) of each chain coordinate
  Mat6X J_;
  Mat3X Jp_, Jplus_, Jminus_;
  VecX q_;
};

/// Moves each candidate (a closed configuration with small σ_m) onto the singular set (see the
/// header comment) with at most `steps` Newton steps, on `threads` threads; the points that get
/// there, in candidate order.
std::vector<SingularPoint> refineSingularPoints(const SingularSetProblem& p, const std::vector<VecX>& candidates, int steps,
                                                int threads);

/// Traces the singular set from r.singular by continuation (header comment): fills
/// r.singular_curves, r.curve_points and r.continuation_steps, at most o.max_singular_curves curves.
void traceSingularCurves(const SingularSetProblem& p, const WorkspaceOptions& o, WorkspaceResult& r);

/// Runs work(thread_index) on n threads and rethrows the first exception.
void runThreads(int n, const std::function<void(int)>& work);

}  // namespace rs
