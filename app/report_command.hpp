// `rstation report`: the analysis report of a robot — pictures, torque plots at every level
// and focused, the kinematic comparison of levels through the gear coupling, the table of
// computation time per level, and the CSVs behind every plot — as DIR/index.html and
// DIR/index.md.
#pragma once

#include "app/commands.hpp"

#include <iosfwd>
#include <string>

namespace rs::app {

/// Options of `rstation report`.
struct ReportOptions {
  std::string scene;            ///< scene file
  std::string output = "report";///< directory to write (created; files replaced atomically)
  std::string motion;           ///< a motion the scene names (default: its first)
  std::string profile;          ///< or a YAML point-to-point profile
  std::string traj;             ///< or a CSV of samples
  int samples = 201;            ///< samples of the motion for the plots
  bool progress = true;         ///< a progress bar on stderr
};

/// Writes the report; sections whose analysis cannot run say why.
int runReport(const ReportOptions& options, std::ostream& out, std::ostream& err);

}  // namespace rs::app
