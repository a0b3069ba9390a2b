// `rstation interference`: the clearance of every pair of bodies that may not touch, at a pose
// or along a motion, with FCL (engine/collide/interference.hpp).
#pragma once

#include "app/commands.hpp"
#include "engine/collide/interference.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace rs::app {

/// Options of `rstation interference`.
struct InterferenceOptions : SceneOptions {
  std::string q;                    ///< a pose: all or the independent coordinates ("" = assembly)
  bool deg = false;                 ///< --q in degrees
  std::string motion;               ///< a motion the scene names (instead of --q)
  double margin = kDefaultDesignMargin;  ///< design margin [m]
  std::vector<std::string> allow;   ///< "LINK_A:LINK_B" pairs the designer allows to touch
  std::string output;               ///< PNG of the pose (or the motion's worst moment), offending pairs red
  std::string size = "800x600";     ///< its size
};

/// Runs the check; prints the excluded pairs with their reasons, then the pairs found.
int runInterference(const InterferenceOptions& options, std::ostream& out, std::ostream& err);

}  // namespace rs::app
