// Interference checking of the bodies of a compiled model with FCL (the only file that
// includes FCL: its headers are slow to compile).
//
// Each link carries collision shapes fixed to it: triangle meshes (the same meshes the
// renderer draws, as BVH models of oriented/rectangle-swept bounding volumes, built once per
// mesh and shared) or primitives (box, sphere, capsule, cylinder). The pairs checked are every
// pair of links present at the levels in force except those the model says may touch, each
// exclusion kept with its reason:
//   - joined by a joint (tree, cut or fixed),
//   - meshing gears (a gear mesh, belt or chain between them),
//   - listed by the designer (the scene's `allowed_contacts`, or the caller's list),
//   - touching at the assembly configuration q_init (modelled contact, as a designer's
//     "disabled by default" pair; reported so that a real clash there is not hidden).
// At a pose: the clearance of every checked pair (minimum distance between their shapes),
// and for colliding pairs the penetration depth and a contact point.
// Along a motion: a broad phase (FCL's dynamic AABB tree, each box grown by half the margin)
// hands over only the pairs that can be within the margin; the sampling step bounds how far
// any point may move between samples (see MotionCheckOptions), so no pair tunnels. A pair is
// not measured at the samples where it cannot be within the margin (conservative advancement:
// a lower bound on its distance, less how far the joints between its two links can close it
// since), so the result is that of measuring every pair at every sample.
#pragma once

#include "engine/format/model.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace rs {

class Motion;

/// A triangle soup in a link's frame (scale already applied).
struct TriangleMesh {
  std::string name;                        ///< where it came from (file), for messages
  std::vector<Vec3> vertices;              ///< [m]
  std::vector<std::array<int, 3>> triangles;  ///< vertex indices, counter-clockwise outwards
};

/// What is wrong with a collision mesh: "" when it is a closed 2-manifold, otherwise why not
/// (open edges, edges shared by more than two triangles); vertices are welded by position
/// first, since files repeat a vertex per face. Still usable for checking either way.
std::string meshManifoldProblem(const TriangleMesh& mesh);

/// One collision shape fixed to a link.
struct CollisionShape {
  enum class Kind { Box, Sphere, Capsule, Cylinder, Mesh };
  Kind kind = Kind::Sphere;
  /// Box: full extents x, y, z. Sphere: (r, –, –). Capsule, cylinder: (r, length along z, –).
  Vec3 size = Vec3::Zero();
  SE3 pose;                                ///< T_link_shape (capsule and cylinder centred on their z axis)
  std::shared_ptr<const TriangleMesh> mesh;///< Kind::Mesh only
};

/// A pair of links that is not checked, and why.
struct ExcludedPair {
  int a = -1, b = -1;   ///< compiled link indices, a < b
  std::string reason;   ///< "joint L3", "gear mesh wrist/m1", "designer", "touching at q_init"
};

/// What a pair of links showed at a pose.
struct PairClearance {
  int a = -1, b = -1;          ///< compiled link indices, a < b
  double distance = 0.0;       ///< minimum distance between their shapes [m]; 0 when they collide
  bool colliding = false;      ///< the shapes overlap
  double depth = 0.0;          ///< penetration depth when colliding [m]
  Vec3 point_a = Vec3::Zero(); ///< nearest point on a (contact point when colliding), ground frame
  Vec3 point_b = Vec3::Zero(); ///< nearest point on b, ground frame
};

/// The design margin every interference check starts from unless told otherwise [m]:
/// `rstation interference --margin`, the editor's Interference panel and the report's
/// interference section. 10 mm, because the shapes checked are the meshes as drawn (and
/// capsule stand-ins), not the parts as built: tessellation of curved surfaces, machining and
/// assembly tolerances (tenths of a millimetre), the deflection of a metre-scale arm under its
/// payload (millimetres at the wrist), and cables and covers not modelled. Two bodies closer
/// than this are reported; along a motion the samples are then dense enough that no point
/// moves more than half of it (5 mm) between two.
inline constexpr double kDefaultDesignMargin = 0.010;

/// How densely a motion is checked.
struct MotionCheckOptions {
  double margin = 0.0;      ///< design margin [m]: pairs closer than this are reported
  /// Largest distance any point of a body may move relative to another between two samples
  /// [m]; 0: half the margin, or 2 mm with no margin. The step is Δt = step_distance / v,
  /// v ≥ Σ_j |q̇_j| ρ_j (ρ_j: reach of the shapes outboard of joint j from its axis point,
  /// revolute; 1 for prismatic), taken over the motion's coordinates at each sample.
  double step_distance = 0.0;
  int min_samples = 50;     ///< at least this many samples over the motion
};

/// What a pair showed along a motion (only pairs that came within the margin).
struct PairAlongMotion {
  int a = -1, b = -1;            ///< compiled link indices, a < b
  double first_time = 0.0;       ///< first sample time it came within the margin [s]
  double min_distance = 0.0;     ///< its minimum clearance over the motion [m] (0: collided)
  double min_time = 0.0;         ///< when [s]
  double max_depth = 0.0;        ///< deepest penetration [m] (0: never collided)
};

/// The result of a motion check.
struct MotionInterference {
  std::vector<PairAlongMotion> pairs;   ///< within the margin at some sample, by first time
  int samples = 0;                      ///< poses checked
  double step_distance = 0.0;           ///< the displacement bound used [m]
  long narrow_phase_queries = 0;        ///< pair distance queries made (the broad phase's candidates not skipped)
  long narrow_phase_skipped = 0;        ///< candidates skipped: too far at their last query to reach the threshold since
  std::vector<std::string> warnings;    ///< coordinates the motion takes past their limits (first time each)
};

/// Collision geometry of a compiled model and the pairs it checks.
class InterferenceChecker {
 public:
  /// `shapes[k]`: the shapes of compiled link k (nlinks entries; may be empty). `excluded`:
  /// pairs not to check besides those the model implies (designer's list). Pairs touching at
  /// q_init are found here and excluded. Throws std::invalid_argument for a mesh with no
  /// triangles (naming it) or a shape with a non-positive size.
  InterferenceChecker(const Model& model, const FlatGraph& graph, std::vector<std::vector<CollisionShape>> shapes,
                      const std::vector<ExcludedPair>& designer_pairs);
  ~InterferenceChecker();
  InterferenceChecker(const InterferenceChecker&) = delete;
  InterferenceChecker& operator=(const InterferenceChecker&) = delete;

  /// Pairs not checked, with their reasons.
  const std::vector<ExcludedPair>& excluded() const;
  /// Pairs checked (both links have shapes, not excluded).
  const std::vector<std::array<int, 2>>& checked() const;

  /// Clearance of every checked pair at the link poses in `data` (forwardKinematics run).
  std::vector<PairClearance> atPose(const Data& data) const;

  /// Checks a motion of the model's coordinates (as DynamicsRun would drive it), sampled so
  /// that no point moves more than the step distance between samples.
  MotionInterference alongMotion(const Motion& motion, const MotionCheckOptions& options) const;

  /// True when any checked pair overlaps at the link poses in `data` (no distances: the
  /// quick test for filtering samples). Not thread-safe: one checker per thread.
  bool anyCollision(const Data& data) const;

  /// Distance between the shapes of links a and b at the poses in `data` (benchmarks).
  double pairDistance(const Data& data, int a, int b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rs
