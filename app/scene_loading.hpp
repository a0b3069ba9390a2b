// Loading a scene for a command: file → Scene → FlatGraph (levels) → Model, and parsing of
// the command-line values that go with it.
#pragma once

#include "engine/format/model.hpp"
#include "engine/model/graph.hpp"
#include "engine/model/scene_io.hpp"

#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace rs::app {

/// Bad command-line usage (exit status 2), as opposed to a bad scene file (also 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A scene as every command needs it.
struct LoadedScene {
  Scene scene;      ///< what the files say
  FlatGraph graph;  ///< resolved at the levels in force
  Model model;      ///< compiled
};

/// Loads, flattens and compiles a scene. Throws SceneError (bad file) or UsageError.
LoadedScene loadCompiled(const std::string& path, const LevelOverrides& overrides, const LoadOptions& options = {});

/// Parses "--set MODULE=LEVEL" values. Throws UsageError naming the bad value.
LevelOverrides parseLevelSets(const std::vector<std::string>& sets);

/// Parses whitespace- or comma-separated numbers. Throws UsageError naming the option.
std::vector<double> parseNumbers(const std::string& text, const std::string& option);

/// Runs a command body, turning every failure into "rstation: error: …" on err: a bad scene
/// (SceneError) or bad usage gives 2, any other failure `otherwise` (1: the analysis failed).
int runReportingErrors(std::ostream& err, const std::function<int()>& body, int otherwise);

/// Coordinates from one "--q" configuration: all nq values, or the independent ones (the
/// dependent ones then start from the assembly configuration), angles in degrees when `deg`;
/// empty text gives q_init. Loops are closed. Throws UsageError for a wrong count and
/// std::runtime_error when the loops do not close.
VecX parseConfiguration(const Model& model, Data& data, const std::string& text, bool deg);

/// All modules of a flat graph set to one level (for per-level counts).
LevelOverrides uniformLevel(const FlatGraph& graph, Level level);

}  // namespace rs::app
