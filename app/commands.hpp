// The commands of the `rstation` executable, free of any command-line library: each takes
// its parsed options and two streams, and returns the exit status
// (0 done, 1 analysis failed, 2 bad usage or bad input).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace rs::app {

/// Exit statuses shared by every command.
enum ExitStatus { kDone = 0, kAnalysisFailed = 1, kBadInput = 2 };

/// Options every scene command takes.
struct SceneOptions {
  std::string scene;              ///< scene file
  std::vector<std::string> sets;  ///< "MODULE=LEVEL" overrides
  bool json = false;              ///< print one JSON object instead of text
};

/// `rstation fk`: the pose of frames for given coordinates.
struct FkOptions : SceneOptions {
  std::string q;       ///< coordinates: all nq, or the independent ones
  bool deg = false;    ///< angles in degrees (input and output)
  std::string frame;   ///< one frame or gateway, or every link and port when empty
};

/// `rstation ik`: coordinates that bring a frame to a target pose.
struct IkCommandOptions : SceneOptions {
  std::string frame;   ///< the frame to move (a frame, or a gateway: "tool", "wrist.flange")
  std::string target;  ///< "x y z roll pitch yaw"
  std::string seed;    ///< starting coordinates (default: the assembly configuration)
  bool deg = false;    ///< angles in degrees (target, seed and output)
  int restarts = 50;   ///< random restarts allowed
  bool position_only = false;  ///< reach the position only (the default for a chain of fewer than 6 DoF)
  bool full_pose = false;      ///< reach the full pose even on a chain of fewer than 6 DoF
};

/// `rstation info`: modules, counts per level, loops, degrees of freedom.
int runInfo(const SceneOptions& options, std::ostream& out, std::ostream& err);
/// `rstation check`: loads and compiles, and loads every motion the scene names; prints
/// warnings (a motion past a joint's velocity or position limits among them); exit 0 when the
/// scene and its motions are sound, 2 when a motion does not load or names an unknown joint.
int runCheck(const SceneOptions& options, std::ostream& out, std::ostream& err);
/// `rstation fk`.
int runFk(const FkOptions& options, std::ostream& out, std::ostream& err);
/// `rstation ik`.
int runIk(const IkCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace rs::app
