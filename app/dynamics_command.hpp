// `rstation dynamics`: inverse dynamics along a motion at the chosen levels.
#pragma once

#include "app/commands.hpp"
#include "engine/solve/dynamics.hpp"

#include <iosfwd>
#include <string>

namespace rs::app {

/// Options of `rstation dynamics`.
struct DynamicsOptions : SceneOptions {
  std::string motion;   ///< a motion the scene names (`motions:` in the scene file)
  std::string traj;     ///< CSV of time and joint positions
  std::string profile;  ///< YAML of point-to-point segments
  std::string level;    ///< every module at this level before --set
  int samples = 101;    ///< evenly spaced samples over the motion
  std::string csv;      ///< where to write the samples
};

/// The samples as CSV: t, then q_, qd_, qdd_, tau_ per main joint, then tau_motor_ per motor,
/// then the gateway wrenches F_GATEWAY_{mx,..,fz} (what `--csv` writes).
std::string dynamicsCsv(const DynamicsRun& run, const Model& model);

/// Runs inverse dynamics and prints peak and RMS torques (or JSON); writes the CSV.
int runDynamics(const DynamicsOptions& options, std::ostream& out, std::ostream& err);

}  // namespace rs::app
