// Dragging an end-effector target: the editor's IK handle. A target pose for one frame of the
// compiled model (by default the tool frame the workspace samples: on the main link with the
// most joints below it, its port farthest from the link origin), moved by the designer in the
// camera's plane; every frame a bounded, warm-started inverse-kinematics solve moves the
// joints towards it:
//   independent coordinates ≥ 6:  the full pose, by solveIk (engine/solve/ik.hpp: geometric
//                                 Newton–Raphson on SE(3), damped least squares)
//   fewer (a planar or 3-axis arm): the position only, e = p_target − p_0F(q),
//                                 Δq_u = J_uᵀ (J_u J_uᵀ + λ² 1)⁻¹ e with J_u = R_0F J_b,v (ground
//                                 axes), λ² = μ|e|² + 1e-12, steps clamped, limits respected
// Each frame stops after its iteration bound or its time budget, whichever comes first, so the
// UI never stalls; an unconverged solve goes on from where it stopped in the next frame while it
// still gains (its residual falls by more than kStallFraction of itself, or 1e-9). A solve that
// gains less has stalled (the target is out of reach, or a limit holds the arm): the pose is left
// at the best reached and nothing is solved again until the target moves. Nor is anything solved
// when the pose was moved by something else (a slider, playback) since the last solve while the
// target stayed: the designer took the pose over. The pose is view state: the document (and its
// undo history) never sees it. Knows nothing of ImGui.
#pragma once

#include "engine/format/model.hpp"

#include <string>

namespace rs::app::editor {

/// The default tool frame of a model (as WorkspaceOptions::frame = ""), or -1 without a moving link.
int defaultToolFrame(const Model& model);

/// The frame for a selected link (its port farthest from the origin when `port` is "", else
/// "link.port"), or -1 when the model has no such frame.
int selectedToolFrame(const Model& model, const std::string& link, const std::string& port);

/// What one frame's solve did.
struct IkDragStatus {
  bool converged = false;        ///< within 1e-9 m (and 1e-9 rad for a full-pose solve)
  bool position_only = false;    ///< fewer than 6 independent coordinates: orientation left free
  int iterations = 0;            ///< Newton steps this frame
  double error_position = 0.0;   ///< |p − p_target| [m]
  double error_rotation = 0.0;   ///< angle of R⁻¹ R_target [rad] (0 when position only)
  double seconds = 0.0;          ///< wall time of this frame's solve
  bool stalled = false;          ///< not converged and no gain over the seed: not solved again until the target moves
};

/// A frame's solve that lowers the residual by less than this fraction of it has stalled.
inline constexpr double kStallFraction = 1e-3;

/// The target handle and its solve (see the header comment).
class IkDrag {
 public:
  /// True while a target is shown.
  bool active() const { return frame_ >= 0; }
  /// Shows a target at the current pose of `frame` (data posed by forwardKinematics at q).
  void start(const Model& model, Data& data, const VecX& q, int frame);
  /// Hides the target.
  void stop() { frame_ = -1; pending_ = false; stalled_ = false; }
  /// The frame driven (-1 when none).
  int frame() const { return frame_; }
  /// The target pose (ground frame).
  const SE3& target() const { return target_; }
  /// Moves the target by a ground-frame displacement [m]; for a planar arm (every joint driving
  /// the frame a revolute about one direction n) only the part in its plane, δ − n (n·δ).
  void moveTarget(const Vec3& delta) {
    target_.p += delta - plane_normal_ * plane_normal_.dot(delta);
    pending_ = target_moved_ = true;
    stalled_ = false;
  }
  /// The normal of a planar arm's plane of motion (zero when the arm is not planar).
  const Vec3& planeNormal() const { return plane_normal_; }
  /// Sets the target pose.
  void setTarget(const SE3& target) {
    target_ = target;
    pending_ = target_moved_ = true;
    stalled_ = false;
  }
  /// True when the target moved since the solve last converged or stalled (solve() has work to do).
  bool pending() const { return pending_; }
  /// True when the last solve stalled short of the target and the target has not moved since.
  bool stalled() const { return stalled_; }
  /// True when q is the pose the last solve (or start) left: no slider or playback moved it since.
  bool atSolvedPose(const VecX& q) const { return solved_q_.size() == q.size() && q == solved_q_; }
  /// One bounded solve warm-started from q (in: the current pose, out: the new one); at most
  /// `max_iterations` steps and about `budget_seconds` of wall time. Solves nothing (and returns
  /// last()) when nothing is pending, or when q is not the pose the last solve left while the
  /// target stayed (a slider or playback moved it: pending ends).
  IkDragStatus solve(const Model& model, Data& data, VecX& q, int max_iterations = 40, double budget_seconds = 0.02);
  /// The last solve's outcome.
  const IkDragStatus& last() const { return last_; }
  /// Worst and total wall time of the solves so far [s] (for the README figures).
  double worstSeconds() const { return worst_; }
  double totalSeconds() const { return total_; }
  /// Solves run so far (calls that solved nothing are not counted).
  int solves() const { return solves_; }

 private:
  int frame_ = -1;
  SE3 target_;
  Vec3 plane_normal_ = Vec3::Zero();
  bool pending_ = false;
  bool stalled_ = false;
  bool target_moved_ = false;  // since the last solve
  VecX solved_q_;              // the pose the last solve left (or start's)
  IkDragStatus last_;
  double worst_ = 0, total_ = 0;
  int solves_ = 0;
};

}  // namespace rs::app::editor
