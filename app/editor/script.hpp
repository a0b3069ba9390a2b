// Scripted input for the editor, as a person would use it: a small line-based format run frame
// by frame against the widgets the editor registered in the last frame (editor.hpp).
//
//   # a comment
//   click "Tree/base/lower_arm"          press and release over a widget's centre
//   click "Viewport" at 0.5 0.4          ... at a fraction of its width and height
//   click "Pose/base/S" ctrl             ... with ctrl held (right, middle: other buttons)
//   double-click NAME                    two clicks
//   drag "Viewport" 120 -40 [right]      press at the centre, move by (dx, dy) px, release
//   drag "Viewport" 60 0 shift           ... with shift held (moves the IK target)
//   scroll "Viewport" 2                  turn the wheel over a widget
//   key ctrl+z                           press and release a key with modifiers
//   type "152.5"                         type characters
//   set "Inspector/mass" 152.5           click a field, select all, type, enter
//   slide "Pose/base/S" 30               ctrl+click a slider, type the value, enter
//   combo "Tree/wrist/level" low         open a combo, pick an item
//   menu "Edit/Undo"                     open a menu, click an item
//   frames 3                             let frames pass
//   wait                                 until background analyses finish
//   expect "Status" contains "mass"      also: equals TEXT, exists, missing
//   screenshot out.png                   write the last frame
//   quit                                 ask the editor to quit
//
// A widget not there yet (a popup opening) is waited for a few frames; one scrolled out of its
// panel is scrolled into view first. A failing expectation stops the script.
#pragma once

#include "app/editor/editor.hpp"

#include <deque>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rs::app::editor {

/// A script that cannot be parsed or a step that failed: "FILE:LINE: message".
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One line of a script.
struct ScriptCommand {
  std::string file;               ///< script file ("<inline>" for text)
  int line = 0;                   ///< 1-based line
  std::string verb;               ///< "click", "set", ...
  std::vector<std::string> args;  ///< its words, quotes removed
  /// "FILE:LINE".
  std::string where() const { return file + ":" + std::to_string(line); }
};

/// Parses script text. Throws ScriptError naming the line for an unknown verb or bad arguments.
std::vector<ScriptCommand> parseScript(const std::string& text, const std::string& file = "<inline>");
/// Reads and parses a script file. Throws ScriptError.
std::vector<ScriptCommand> loadScript(const std::string& path);

/// What the host does for the runner: write the last frame drawn.
struct ScriptHost {
  std::function<void(const std::string& path)> screenshot;  ///< writes the last frame to a PNG
};

/// Runs a script frame by frame (see the header comment).
class ScriptRunner {
 public:
  /// Takes the commands to run.
  explicit ScriptRunner(std::vector<ScriptCommand> commands);

  /// Runs the script up to the next frame and fills that frame's input from the widgets of the
  /// last frame; false when the script has ended (or failed: see failure()).
  bool next(Editor& editor, FrameInput& input, const ScriptHost& host);
  /// Why the script stopped early ("" when it did not): "FILE:LINE: message".
  const std::string& failure() const { return failure_; }
  /// Expectations checked and met.
  int expectationsMet() const { return met_; }

 private:
  /// One frame of input: a change of the held state, and what happens in that frame only.
  struct Step {
    std::function<void(FrameInput& held, FrameInput& now)> apply;
    std::function<bool()> until;  ///< repeat this step until it returns true (null: once)
    int limit = 0;                ///< at most this many repeats
    std::string on_limit;         ///< when set: the script fails with this if `until` is still false after `limit`
  };
  bool execute(Editor& editor, const ScriptCommand& c, const ScriptHost& host);
  void fail(const ScriptCommand& c, const std::string& message);
  void clickSteps(float x, float y, int button, bool ctrl, int clicks);

  std::deque<ScriptCommand> commands_;
  std::deque<Step> steps_;
  FrameInput held_;
  int retries_ = 0;
  int met_ = 0;
  std::string failure_;
};

}  // namespace rs::app::editor
