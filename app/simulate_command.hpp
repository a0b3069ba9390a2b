// `rstation simulate` and `rstation modes`: the virtual plant (issue 14). The scene's drives made
// elastic from the catalogue (engine/design/elastic_drives.hpp) at the levels in force, then
// simulated under joint-space control along a motion, or linearised at a pose for its modes.
#pragma once

#include "app/commands.hpp"

#include <iosfwd>
#include <string>

namespace rs::app {

/// Options of `rstation simulate`.
struct SimulateOptions : SceneOptions {
  std::string motion;                       ///< a motion the scene names
  std::string controller = "computed-torque"; ///< pd or computed-torque
  std::string ff_level;                     ///< level of the feed-forward's inverse dynamics ("" the plant's own)
  std::string level;                        ///< every module at this level before --set
  double rate = 1000.0;                     ///< controller rate [Hz]
  double duration = 0.0;                    ///< simulated time from the motion's start [s] (0: the motion and 0.5 s)
  double bandwidth = 10.0;                  ///< PD bandwidth [Hz]
  double tolerance = 0.1;                   ///< settling tolerance of the tool point [mm]
  std::string frame;                        ///< tool frame ("" the workspace's default)
  bool rigid = false;                       ///< no elastic transmissions
  bool elastic_high = false;                ///< drives of high-level modules elastic too
  std::string integrator = "rk4";           ///< rk4 (fixed step) or bdf (CVODE, stiff)
  double rtol = 0.0;                        ///< BDF relative tolerance (0: SimulationOptions' default)
  double atol = 0.0;                        ///< BDF absolute tolerance (0: SimulationOptions' default)
  std::string csv;                          ///< where to write the samples
};

/// Options of `rstation modes`.
struct ModesOptions : SceneOptions {
  std::string q;             ///< pose as fk's --q ("" q_init)
  bool deg = false;          ///< --q angles in degrees
  std::string motion;        ///< the motion whose first pose to take
  std::string level;         ///< every module at this level before --set
  bool elastic_high = false; ///< drives of high-level modules elastic too
  int shown = 3;             ///< largest coordinates listed per mode
  std::string output;        ///< PNG of the mode shapes, or of the frequency map with --map ("" none)
  std::string size;          ///< WIDTHxHEIGHT of each mode's picture ("": 640x480), or of the map's ("": 1200x900)
  std::string payload;       ///< a payload of the scene carried ("" or "none": nothing)
  bool map = false;          ///< the first natural frequency over a grid of poses instead (frequency_map.hpp)
  std::string map_joints;    ///< "J1,J2": the two joints stepped ("": the second and third driven main joints)
  int map_grid = 24;         ///< poses per joint
};

/// Simulates the motion, prints tracking errors, residual vibration, torques and timing (or JSON);
/// writes the CSV. Exit 2 on bad input (with the file and line where there is one).
int runSimulate(const SimulateOptions& options, std::ostream& out, std::ostream& err);

/// Prints the modes of the elastic plant at a pose (or JSON); with --map, the first natural
/// frequency over a grid of poses: its range and where, JSON with every pose, the map's picture.
int runModes(const ModesOptions& options, std::ostream& out, std::ostream& err);

}  // namespace rs::app
