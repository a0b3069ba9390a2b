// Loading a scene for a command: file → Scene → FlatGraph (levels) → Model, and parsing of
// the command-line values that go with it.
#pragma once

#include "engine/format/model.hpp"
#include "engine/model/graph.hpp"
#include "engine/model/scene_io.hpp"

#include <functional>
#include <ostream>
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

/// Prints warnings on err as "rstation: warning: FILE:LINE:COL: element: message", at most
/// `shown_each` of each message; the rest of a message's warnings are summed up in one line
/// naming how many and the first of their elements (an imported 10,000-joint chain without
/// limits gives 6 lines, not 9,999).
void printWarnings(const std::vector<Diagnostic>& warnings, std::ostream& err, size_t shown_each = 5);

/// Runs a command body, turning every failure into "rstation: error: …" on err: a bad scene
/// (SceneError) or bad usage gives 2, any other failure `otherwise` (1: the analysis failed).
int runReportingErrors(std::ostream& err, const std::function<int()>& body, int otherwise);

/// Coordinates from one "--q" configuration, angles in degrees when `deg` (prismatic values
/// stay in metres); empty text gives q_init. Two forms:
///   positional  all nq values in Model order, or the independent ones (the dependent ones
///               then start from the assembly configuration): see positionalOrder
///   named       "NAME=VALUE ..." with NAME a coordinate's full joint name ("base/S"), or its
///               last part when no other coordinate ends so ("S"); the coordinates not named
///               stay at the assembly configuration. A named dependent coordinate (a main
///               joint driven through its gears at the low level) is reached by moving the
///               independent ones not named while the other driven main joints keep their
///               assembly values: Newton on q_v,rows(q_u,free) = target with
///               Δq_u,free = Γ_rows,free⁺ r (Γ = ∂q_v/∂q_u, data.gamma; least squares).
/// Loops are closed. Throws UsageError (naming `option`) for a wrong count, an unknown or
/// repeated name (with a did-you-mean) or names mixed with bare numbers, and
/// std::runtime_error when the loops do not close or named values cannot all be reached.
VecX parseConfiguration(const Model& model, Data& data, const std::string& text, bool deg,
                        const std::string& option = "--q");

/// The order positional "--q" values take, at the levels in force.
struct PositionalOrder {
  std::vector<std::string> all;          ///< the nq coordinates, Model order
  std::vector<std::string> independent;  ///< the independent ones, Model::independent order
};

/// The coordinates' full names in the orders "--q" takes positionally.
PositionalOrder positionalOrder(const Model& model);

/// The frame `name` stands for: a frame of the model ("link", "link.port"), a gateway of the
/// top module ("tool"), or "module.gateway" with the module's path ("wrist.flange",
/// "base/gearbox.out"), a gateway resolved down to the port it names. Throws UsageError
/// naming `option`, with a did-you-mean over frames and gateways, when it is none of these.
int resolveFrame(const LoadedScene& scene, const std::string& name, const std::string& option = "--frame");

/// All modules of a flat graph set to one level (for per-level counts).
LevelOverrides uniformLevel(const FlatGraph& graph, Level level);

}  // namespace rs::app
