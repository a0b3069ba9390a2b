// `rstation import` and `rstation export`: URDF in, URDF and MJCF out (engine/exchange).
#pragma once

#include "app/commands.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace rs::app {

/// `rstation import ROBOT.urdf -o SCENE.yaml`.
struct ImportCommandOptions {
  std::string urdf;                        ///< URDF file
  std::string output;                      ///< scene file to write
  std::vector<std::string> package_paths;  ///< search path for package:// and relative meshes
  bool allow_missing_meshes = false;       ///< a mesh not found only warns
  bool accept_unphysical_inertia = false;  ///< an unphysical inertia only warns (published data)
  std::string flange;                      ///< link of the flange gateway ("": chosen by the importer)
};

/// `rstation export SCENE --format urdf|mjcf [--level L] [--set M=L] -o FILE`.
struct ExportCommandOptions : SceneOptions {
  std::string format;          ///< "urdf" or "mjcf"
  std::string level = "high";  ///< every module at this level (then --set)
  std::string output;          ///< file to write
};

/// Imports a URDF into a scene file (written atomically), printing its warnings and which
/// link became the flange, and why.
int runImport(const ImportCommandOptions& options, std::ostream& out, std::ostream& err);
/// Exports a scene's compiled tree to URDF or MJCF (written atomically), printing what the
/// format cannot hold; for MJCF, the fixed links merged into their bodies and the mesh files
/// converted to STL (into OUTPUT-STEM_meshes/ beside the file) for MuJoCo.
int runExport(const ExportCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace rs::app
