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
// of ∂G/∂x (∂J_p/∂q by central differences); corrector: chord-Newton minimum-norm steps to
// |G| ≤ tol; the step halves on a failed correction or a tangent that turns more than 25°, and
// grows by 1.5 after an easy one; a branch stops at a joint limit (landing on it), where ∂G/∂x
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

/// A frame's position and its positional Jacobian on the sampled coordinates, loops closed
/// (one per thread: it owns the Data).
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
