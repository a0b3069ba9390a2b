// `rstation workspace`: the reachable set of a frame by sampling (engine/solve/workspace.hpp),
// printed as a table or JSON, and drawn as one PNG of four panels: an iso view of the voxels
// (the quadrant facing the camera cut away) with the robot at its assembly pose, and the xy, xz
// and yz sections through the first joint's axis, every voxel coloured by its manipulability.
#pragma once

#include "app/commands.hpp"
#include "engine/model/graph.hpp"
#include "engine/solve/workspace.hpp"
#include "render/image.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace rs::render {
class Renderer;
}

namespace rs::app {

/// Options of `rstation workspace`.
struct WorkspaceCommandOptions : SceneOptions {
  std::string frame;            ///< frame to sample ("" = the engine's default, a tool port)
  long long samples = 1000000;  ///< configurations drawn
  double voxel = 0.0;           ///< voxel edge [m] (0: reach / 64)
  int threads = 0;              ///< 0: every core
  std::uint64_t seed = 1;       ///< sampling seed
  std::string level;            ///< every module at this level before --set (default kinematic)
  std::string size = "1600x1200"; ///< picture size WIDTHxHEIGHT (four panels)
  std::string output;           ///< PNG file; none: numbers only
  bool exclude_self_collision = false; ///< drop samples where bodies that may not touch overlap
};

/// The four-panel picture of a sampled workspace (see the header comment), width × height.
/// Needs a current GL context for `renderer`; robot mesh problems are appended to `warnings`
/// and the procedural shape stands in.
render::Image workspaceImage(const FlatGraph& graph, const Model& model, const WorkspaceResult& result,
                             render::Renderer& renderer, int width, int height, std::vector<Diagnostic>& warnings);

/// The result as rows of a two-column table (quantity, value with unit).
std::vector<std::vector<std::string>> workspaceTable(const WorkspaceResult& result);

/// `rstation workspace`.
int runWorkspace(const WorkspaceCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace rs::app
