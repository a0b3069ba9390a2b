// Internal to the engine: what the save planner (scene_save.cpp) uses of the loader
// (scene_load.cpp) and the emitter (scene_emit.cpp). Public headers must not include this file.
#pragma once

#include "engine/model/graph.hpp"

#include <map>
#include <string>
#include <vector>

namespace rs::detail {

/// A file as the emitter writes it.
struct EmittedFile {
  std::string target;      ///< where it goes
  std::string content;     ///< the emitter's text
  std::string module;      ///< the module, for messages
  std::string path;        ///< module path ("" for the top)
  std::string written_as;  ///< how its including file names it ("" for the top)
};

/// The key of a file in a map of stand-in texts: its absolute, lexically normal path.
std::string fileKey(const std::string& path);

/// Emits `m` (the scene's top module when `top`) as the file `target` and, when `recurse`,
/// every file-included module below it. A module's file is `module_targets[its path]`, else
/// where its include entry resolves from its including file's target; a motion's file is
/// `motion_targets[its name]`, else its resolved file. Include and motion entries name those
/// files relative to the including file. Throws std::runtime_error naming the file.
std::vector<EmittedFile> emitFiles(const Scene& scene, const Module& m, const std::string& target, bool top,
                                   const std::string& module_path, const std::map<std::string, std::string>& module_targets,
                                   const std::map<std::string, std::string>& motion_targets, bool recurse);

/// loadScene without the flatten check, a missing mesh only a warning, and `texts` (by
/// fileKey) read instead of the files on disk.
Scene loadSceneFrom(const std::string& path, const std::map<std::string, std::string>& texts);

/// loadModuleFile with the same differences as loadSceneFrom.
Module loadModuleFrom(const std::string& path, const std::string& name, const std::map<std::string, std::string>& texts);

}  // namespace rs::detail
