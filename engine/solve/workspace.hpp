// The workspace of a frame by dense sampling of the joint space (issue 6, "Workspace").
//
//   q_u ~ U(lower, upper)          independent coordinates uniformly within their limits
//                                  (±π, with a warning, for a revolute without finite limits)
//   q_v = solveLoops(q_u)          loops closed from the assembly configuration; a sample whose
//                                  loops do not close or whose dependent coordinates break their
//                                  limits is dropped, as is one the optional filter rejects
//   p = p_0F(q),  J_p = R_0F J_b,v  position of the frame and its 3 × n positional Jacobian
//                                  (ground axes; with loops J_p = J_p,u + J_p,v Γ)
//   w = σ_1 ⋯ σ_m                   Yoshikawa's manipulability, m = the generic rank of J_p
//                                  (m = 3 in space: w = sqrt(det(J_p J_pᵀ)); m = 2 for a planar arm)
// Every sample lands in a voxel (centres on a lattice through the frame's assembly position);
// a voxel keeps its hit count and its largest w. The volume is the occupied voxels times v³
// (v² when the grid is one voxel thick: a planar workspace, its area); a boundary voxel is an
// occupied one with an empty face neighbour (the thin axis of a planar grid not counted).
// Singular set (engine/solve/singular_set.hpp): where rank J_p < m over the coordinates that
// move the frame (for a wrist centre in effect the 3 × 3 of the arm's joints; for a tool point
// with the wrist free the 3 × 6), the zero set of the smooth augmented system
//   G(q, η) = [ J_pᵀ E η ; (ηᵀη − 1) / 2 ] = 0      (E: 3 × m, the basis of the plane of motion
//                                                    when m = 2, I when m = 3)
// A sample with σ_m(J_p) below the threshold is moved onto it by minimum-norm Newton steps on G
// in (q, η), projected onto the joint limits, and kept as a singular point when it gets there.
// From the singular points the set is traced (Haug, Luh, Adkins & Wang 1996) by
// predictor–corrector continuation on G: curves for a planar arm; for m = 3 a surface, sliced
// into curves by holding one coordinate fixed (one family of curves per coordinate: for the
// PUMA's wrist centre q1 fixed gives meridians, q2 fixed circles about axis 1); a branch stops
// at a joint limit, where ∂G/∂x loses rank, or back at its start. The curves map to task space
// by p(q). Not traced: m = 1, and m = 2 without a fixed plane of motion (a tool point on a
// sphere).
// Samples are drawn in fixed chunks, each with its own generator seeded from (seed, chunk) (a
// counter: sample s, coordinate c is draw s · n + c, so only the coordinates that move the frame
// are drawn unless the sample is kept or filtered); the voxels of the pilot run's box, padded,
// are one array shared by the threads (hits added and w raised atomically), the few outside it
// per-thread maps merged at the end: the result depends on the seed only, not on the number of
// threads. On an open tree p and J_p come from one pass along the frame's path
// (ChainKinematics, singular_set.hpp), only over the joints that move the frame.
#pragma once

#include "engine/format/model.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rs {

/// What to sample and how.
struct WorkspaceOptions {
  std::string frame;               ///< frame (link or link.port); "" = on the link with most joints below it, the port farthest from its origin
  long long samples = 200000;      ///< configurations drawn (> 0)
  double voxel = 0.0;              ///< voxel edge [m]; 0 = the largest extent of a pilot run / voxel_divisions
  int voxel_divisions = 128;       ///< with voxel = 0: voxels across the extent (128 ≈ reach / 64 for an arm about its axis)
  int threads = 0;                 ///< worker threads; 0 = std::thread::hardware_concurrency()
  std::uint64_t seed = 1;          ///< the result is a function of the seed (and the model) only
  std::function<bool(const VecX& q)> filter;  ///< optional: false drops a sample (e.g. a self-colliding one); called from several threads
  double singular_threshold = 0.0; ///< σ_m below which a sample is refined onto the singular surface [m]; 0 = 2 % of the pilot's reach
  int max_singular_points = 2000;  ///< refinements attempted at most (spread over the chunks)
  int refine_steps = 12;           ///< Newton steps per refinement
  int max_singular_curves = 64;    ///< curves traced at most by continuation from the singular points (0 = none)
  double trace_step = 0.05;        ///< largest continuation step in (q, η) [rad, m, 1]
  double trace_spacing = 0.2;      ///< a start this close (in q) to a curve of its family is not traced again
  int max_curve_points = 4000;     ///< points per curve at most
};

/// Occupancy and manipulability on a regular grid.
struct VoxelGrid {
  Vec3 origin = Vec3::Zero();        ///< centre of voxel (0, 0, 0) [m]
  double size = 0.0;                 ///< edge v [m]
  std::array<int, 3> dims{0, 0, 0};  ///< voxels along x, y, z
  std::vector<std::uint32_t> hits;   ///< samples per voxel, x fastest (dims product)
  std::vector<float> manipulability; ///< largest w per voxel (0 when empty)

  /// Linear index of voxel (i, j, k).
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * dims[1] + j) * dims[0] + i;
  }
  /// Centre of voxel (i, j, k) [m].
  Vec3 center(int i, int j, int k) const { return origin + size * Vec3(i, j, k); }
  /// Centre of the voxel with linear index n [m].
  Vec3 center(std::size_t n) const;
  /// True when voxel (i, j, k) is inside the grid and was hit.
  bool occupied(int i, int j, int k) const;
};

/// A configuration on a singular surface and where it puts the frame.
struct SingularPoint {
  Vec3 position = Vec3::Zero();  ///< p_0F(q) [m]
  VecX q;                        ///< the configuration (all nq)
  double sigma = 0.0;            ///< σ_m(J_p) there, after refinement [m]
};

/// A curve of the singular set traced by continuation, in joint space and in task space.
struct SingularCurve {
  std::vector<Vec3> points;  ///< p_0F(q) along the curve, in order [m]
  std::vector<VecX> q;       ///< the configurations (all nq), same order
  int fixed = -1;            ///< the coordinate held constant (an index into q); −1 = none (m = 2)
  bool closed = false;       ///< came back to its start (the last point is the first)
  int limit_ends = 0;        ///< ends stopped at a joint limit (0, 1 or 2)
};

/// The sampled workspace.
struct WorkspaceResult {
  std::string frame;                 ///< the frame sampled
  int frame_index = -1;              ///< into Model::frame_name
  VoxelGrid grid;                    ///< occupancy and manipulability
  long long samples = 0;             ///< drawn
  long long accepted = 0;            ///< landed in the grid
  long long rejected_loops = 0;      ///< loops did not close
  long long rejected_limits = 0;     ///< a dependent coordinate left its limits
  long long rejected_filter = 0;     ///< the filter said no
  long long occupied = 0;            ///< voxels hit
  std::vector<std::size_t> boundary; ///< linear indices of the boundary voxels
  int dimension = 3;                 ///< 3; 2 when the grid is one voxel thick (planar); 1 when J_p has rank 1 (a curve)
  double volume = 0.0;               ///< occupied · v^dimension [m³; m² when planar; m, roughly, for a curve]
  Vec3 axis_point = Vec3::Zero();    ///< a point on the first joint's axis (ground frame)
  Vec3 axis = Vec3::UnitZ();         ///< its direction (zero when the first joint slides)
  double reach = 0.0;                ///< max distance of the frame from the first joint's axis [m]
  double reach_origin = 0.0;         ///< max distance of the frame from the ground origin [m]
  int rank = 0;                      ///< m: generic rank of J_p
  double max_manipulability = 0.0;   ///< largest w over the samples
  double singular_threshold = 0.0;   ///< σ_m threshold used [m]
  long long singular_candidates = 0; ///< samples with σ_m below the threshold
  std::vector<SingularPoint> singular; ///< refined points on singular surfaces
  std::vector<SingularCurve> singular_curves; ///< the singular set traced from them (see the header comment)
  long long curve_points = 0;        ///< points over all singular_curves
  long long continuation_steps = 0;  ///< predictor–corrector steps tried (accepted or not)
  double continuation_seconds = 0.0; ///< wall time of the continuation (part of seconds)
  int threads = 1;                   ///< threads used
  double seconds = 0.0;              ///< wall time of the sampling (pilot, refinement and continuation included)
  double samples_per_second = 0.0;   ///< samples / seconds
  std::vector<std::string> warnings; ///< e.g. a revolute joint without limits sampled over ±π
};

/// Samples the workspace (see the header comment). When motors drive the model (a module at
/// the low level), the driven main joints are sampled and the transmission follows through
/// its gear loops, each coordinate held to its own limits (a motor's included). Throws std::invalid_argument for an unknown
/// frame (with a suggestion), samples ≤ 0, a negative voxel size, a prismatic coordinate
/// without finite limits, or a frame that does not move; std::runtime_error when no sample
/// closes the loops.
WorkspaceResult computeWorkspace(const Model& model, const WorkspaceOptions& options);

/// σ_1 ⋯ σ_m and σ_m of a 3 × n positional Jacobian (m ≤ 3): the manipulability and the
/// smallest of the first m singular values.
void positionalSingularValues(const Eigen::Matrix<double, 3, Eigen::Dynamic>& Jp, int m, double& w, double& sigma_m);

}  // namespace rs
