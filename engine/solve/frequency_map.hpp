// The first natural frequency over the workspace (issue 14): where an elastic robot is softest.
//
// Two coordinates are stepped over a grid within their limits, every other coordinate stays at
// the assembly pose (q_init, or a pose given). At each pose the loops are closed (the dependent
// coordinates solved from that pose by continuation, so that a pose does not depend on the one
// before it, nor the map on the number of threads), the actuators hold the pose at rest against gravity and the payload
// carried, τ_u = h_r(q, 0), and the plant's modes with its motors held are computed
// (modalAnalysis, engine/solve/modes.hpp). A pose whose loops do not close, or where a dependent
// coordinate leaves its limits, is skipped and counted.
//
// Each pose's point (a tool frame's origin p) is seen in the section through the base axis that
// the stepped joints move it in: with e the base axis (the first joint on the path to the frame,
// pointing up) through a, and n the first stepped joint's axis at that pose,
//   u = (n × e) / |n × e|,   radial = (p − a)·u,   height = p·e,
// u's sign such that that pose's point has radial ≥ 0. For a 6-axis arm stepped over its
// shoulder and elbow (the HR120's L and U, the PUMA's shoulder and elbow) this is the vertical
// section of the workspace through the base axis, x radial and z up.
#pragma once

#include "engine/solve/modes.hpp"

#include <limits>
#include <string>
#include <vector>

namespace rs {

/// What a frequency map steps and where it looks.
struct FrequencyMapOptions {
  std::vector<int> joints;  ///< the two coordinates stepped (empty: the second and third driven main joints)
  int grid = 24;            ///< poses per coordinate (≥ 2), both limits included
  int frame = -1;           ///< frame whose origin is mapped (−1: the workspace's default, a tool port)
  int payload = -1;         ///< payload carried (index into Model::payloads), −1 none
  int threads = 1;          ///< worker threads, each with its own plant (0: every core)
  VecX pose;                ///< where the other coordinates stay, the loops closed (empty: q_init)
};

/// One pose of the grid.
struct FrequencyMapPose {
  double q[2] = {0.0, 0.0};  ///< values of the two stepped coordinates [rad or m]
  bool valid = false;        ///< the loops closed within the limits and the modes were found
  double frequency = std::numeric_limits<double>::quiet_NaN();      ///< f1 [Hz] (negative: unstable in it)
  double damping_ratio = std::numeric_limits<double>::quiet_NaN();  ///< ζ of the first mode
  int dominant = -1;         ///< the first mode's largest entry: index into FrequencyMap::coordinates
  int joint = -1;            ///< the main joint the first mode moves most, δq = Γ̃ φ (a coordinate of the model)
  VecX q_all;                ///< every coordinate at the pose, the loops closed (empty when skipped)
  Vec3 point = Vec3::Zero(); ///< the frame's origin in the ground frame [m]
  double radial = 0.0;       ///< (p − a)·u in the section [m]
  double height = 0.0;       ///< p·e [m]
};

/// The first natural frequency on a grid of poses.
struct FrequencyMap {
  int joints[2] = {-1, -1};           ///< the stepped coordinates
  std::string joint_names[2];         ///< their full names
  int grid = 0;                       ///< poses per coordinate
  std::vector<double> values[2];      ///< the grid's values of each stepped coordinate
  std::string frame;                  ///< the frame mapped
  int frame_index = -1;               ///< into Model::frame_name
  std::vector<std::string> coordinates;  ///< the free coordinates the modes are over (ModalAnalysis::coordinates)
  std::vector<FrequencyMapPose> poses;   ///< grid × grid: pose i·grid + j has values[0][i], values[1][j]
  int valid = 0;                      ///< poses mapped
  int open_loops = 0;                 ///< poses skipped: the loops did not close
  int outside_limits = 0;             ///< poses skipped: a dependent coordinate past its limits
  int failed = 0;                     ///< poses skipped: the modal analysis failed (its message in failure)
  std::string failure;                ///< the first such message
  int lowest = -1, highest = -1;      ///< poses of the smallest and largest f1 (−1: none valid)
  Vec3 axis_point = Vec3::Zero();     ///< a: a point on the base axis
  Vec3 axis = Vec3::UnitZ();          ///< e: the base axis, up
  Vec3 radial_direction = Vec3::UnitX(); ///< u: the section's horizontal
  int threads = 1;                    ///< threads used
  double seconds = 0.0;               ///< wall time
};

/// The second and third driven main joints (main joints driven directly or through a
/// transmission, in coordinate order), or the two there are. Throws std::invalid_argument when
/// the model has fewer than two.
std::vector<int> defaultFrequencyMapJoints(const Model& model);

/// The actuators' forces (model.independent order) that hold the model at rest at q (closed),
/// carrying payload p (−1 none): τ_u = h_r(q, 0) = Γ̃ᵀ (g(q) − Q(q, 0)).
VecX holdingTorques(const Model& model, const VecX& q, int payload = -1);

/// The main joint each of the first `count` modes (all when −1) moves most: δq = Γ̃ φ, Γ̃ at the
/// pose q under the actuator forces tau (θ of an elastic joint moves no joint); a coordinate of
/// the model per mode, −1 for a mode that moves no main joint. Runs Plant::accelerations once.
std::vector<int> mainJointOfModes(Plant& plant, const ModalAnalysis& modes, const VecX& q, const VecX& tau, int count = -1);

/// The map of the plant (rigid made elastic by spec) over the grid (see the header comment).
/// Throws std::invalid_argument for a stepped coordinate that is not a driven main joint (with the
/// model's own driven ones named), the same one twice, a grid below 2, an unknown frame or payload,
/// or a plant without modes (rigid with its motors held); std::runtime_error when no pose maps.
FrequencyMap frequencyMap(const Model& rigid, const PlantSpec& spec, const FrequencyMapOptions& options = {});

}  // namespace rs
