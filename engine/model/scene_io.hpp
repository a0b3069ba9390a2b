// Scene files (scenes/FORMAT.md): loading a scene and the module files it includes into a
// Scene (scene_load.cpp, scene_load_links.cpp, scene_load_dynamics.cpp), and saving a Scene
// back, one file per included module, emitted (scene_emit.cpp) and planned before it is
// written (scene_save.cpp). The YAML libraries stay out of here.
#pragma once

#include "engine/model/graph.hpp"

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace rs {

struct Catalog;

/// How lenient loading is.
struct LoadOptions {
  bool missing_mesh_is_warning = false;  ///< a mesh file that does not exist only warns (renderer stand-ins)
  const Catalog* catalog = nullptr;      ///< the catalogue the drives' ids must be in (null: the shipped one, defaultCatalog())
};

/// Reads the scene file at `path` and every module file it includes, and checks that the
/// result flattens. Throws SceneError listing every problem, each with file:line:col and the
/// element; never returns half a scene.
Scene loadScene(const std::string& path, const LoadOptions& options = {});

/// Reads a module file (and the files it includes) on its own, to be included in a scene
/// under `name` ("" : the name it declares, else its file's stem). Throws SceneError listing
/// every problem, as loadScene; the module is checked to flatten by itself.
Module loadModuleFile(const std::string& path, const std::string& name = "", const LoadOptions& options = {});

/// Choices for a save (planSave): where Save As puts module and motion files whose contents
/// change. Keys: a module's path ("base", "base/gearbox"), a motion's name.
struct SaveOptions {
  std::map<std::string, std::string> module_files;  ///< module -> file to write it to instead of its own ("save module as")
  std::set<std::string> overwrite_modules;           ///< modules whose own file Save As may overwrite
  std::map<std::string, std::string> motion_files;  ///< edited motion -> file to write it to instead of its own
  std::set<std::string> overwrite_motions;           ///< edited motions whose own file Save As may overwrite
  /// Every file-included module goes where its include entry (as written) resolves from the
  /// new top file, as a copy (the autosave); a module's own file still needs a decision.
  bool copy_modules = false;
};

/// One file a save would write.
struct PlannedFile {
  enum class Kind { Top, Module, Motion };
  enum class State { New, Changed, Unchanged };
  Kind kind = Kind::Top;
  State state = State::New;
  std::string owner;      ///< module path ("" for the top) or motion name
  std::string path;       ///< where it goes
  std::string original;   ///< the file the module or motion was read from ("" for none)
  std::string written_as; ///< how the including file names it (include entry `file`, motion `file`)
  std::string content;    ///< what it will say
  /// Save As would overwrite `original` with changed content: the caller redirects it
  /// (SaveOptions::module_files / motion_files) or allows the overwrite; writeSave refuses.
  bool needs_decision = false;
  std::string suggested;  ///< for Save As: a new file for it beside the new top file (`<newstem>_<module>.yaml`)
  /// The original's comments and layout were kept outside the changed elements; false when
  /// it was written afresh by the emitter (no original, or the original could not be merged).
  bool comments_kept = false;
};

/// Every file a save would write, top file first, each once.
struct SavePlan {
  std::string top;                  ///< the top file
  bool save_as = false;             ///< the top file is not the one the scene was read from
  std::vector<PlannedFile> files;   ///< including unchanged ones (state Unchanged: not written)
  /// Every file-included module path -> (its include entry's `file` as written, its file), for adoptSave.
  std::map<std::string, std::pair<std::string, std::string>> module_entries;
  /// The modules and motions that need a decision ("module base (scenes/hr120_base.yaml)"); empty when none.
  std::vector<std::string> undecided() const;
};

/// Plans saving `scene` with its top file at `path`: the top file, every file-included module
/// (its own file, or where `options` redirects it) and every motion with edited_text, each
/// with its state and content. Include and motion paths are re-based so that they reach the
/// same files from the new top file. A file that exists keeps its comments and layout except
/// in the elements that changed (patchYaml). Reads files; writes nothing. Throws
/// std::runtime_error naming the file when two modules would be written to one file with
/// different contents.
SavePlan planSave(const Scene& scene, const std::string& path, const SaveOptions& options = {});

/// Writes the New and Changed files of `plan` (Unchanged ones are not touched): each to a
/// temporary file in its directory, renamed into place only when all were written; on any
/// failure the temporaries are removed and every old file stays as it was. Throws
/// std::runtime_error naming the file, or naming the modules when plan.undecided() is not empty.
void writeSave(const SavePlan& plan);

/// Records in `scene` the file names a written plan gave it: its path, each module's include
/// `file` and source_path, each motion's file (and clears their edited_text), so that the next
/// save goes to the same files.
void adoptSave(Scene& scene, const SavePlan& plan);

/// planSave with no options, then writeSave: a plain save in place writes the changed files;
/// saving elsewhere writes the top file (re-based) and throws, naming them, when an included
/// module's own file would change.
void saveScene(const Scene& scene, const std::string& path);

}  // namespace rs
