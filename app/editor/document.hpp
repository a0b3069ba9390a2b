// The editor's document: the rs::Scene being edited, its file, whether it has unsaved changes,
// the undo and redo history (whole-Scene snapshots: scenes are small, and a snapshot cannot get
// out of step with the edit that made it), and the compiled form of the scene. Every edit goes
// through edit(); after each the scene is flattened and compiled again, and when that fails the
// last good compiled scene is kept together with the errors. Knows nothing of ImGui.
#pragma once

#include "engine/format/model.hpp"
#include "engine/model/graph.hpp"
#include "engine/model/scene_io.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rs::app::editor {

/// A scene flattened at the levels it names and compiled: what the viewport and analyses use.
struct CompiledScene {
  FlatGraph graph;  ///< resolved graph
  Model model;      ///< compiled model
};

/// The document (see the header comment).
class Document {
 public:
  /// An empty document: no scene, nothing to undo.
  Document() = default;

  /// Opens a scene file. On success the document holds it, clean, with an empty history. On
  /// failure returns false and lists the problems in loadErrors(); an open scene is kept as it
  /// was (nothing is lost), and an empty document remembers the path it failed to open.
  bool open(const std::string& path);
  /// The files saving to `path` would write with `options`, each new, changed or unchanged
  /// (rs::planSave). Throws std::runtime_error when it cannot be planned.
  SavePlan planSave(const std::string& path, const SaveOptions& options = {}) const;
  /// Saves to the document's path: changed files only (atomically, see rs::writeSave), the
  /// included module files in place. "" on success, else the reason.
  std::string save();
  /// Saves to `path` (atomically) and makes it the document's path. An included module or
  /// motion file whose content would change is saved as `options` says, else as its suggested
  /// new file beside `path` (PlannedFile::suggested); the original is never overwritten unless
  /// `options` allows it. Afterwards the scene (and its undo history) names the files written,
  /// so the next save goes there. "" or the reason.
  std::string saveAs(const std::string& path, const SaveOptions& options = {});

  /// Applies an edit to a copy of the scene; when `change` throws, nothing changes and the
  /// message is returned. Otherwise the copy becomes the scene, the previous scene goes on the
  /// undo stack under `what`, the redo stack is cleared, and the scene is compiled again.
  std::string edit(const std::string& what, const std::function<void(Scene&)>& change);
  /// Undoes the last edit; false when there is none.
  bool undo();
  /// Redoes the last undone edit; false when there is none.
  bool redo();
  /// True when there is an edit to undo.
  bool canUndo() const { return !undo_.empty(); }
  /// True when there is an edit to redo.
  bool canRedo() const { return !redo_.empty(); }
  /// What the next undo would undo ("" when none).
  std::string undoLabel() const { return undo_.empty() ? "" : undo_.back().what; }
  /// What the next redo would redo ("" when none).
  std::string redoLabel() const { return redo_.empty() ? "" : redo_.back().what; }

  /// True when a scene is open.
  bool hasScene() const { return scene_.has_value(); }
  /// The scene (null when none is open).
  const Scene* scene() const { return scene_ ? &*scene_ : nullptr; }
  /// The file the document is saved to ("" when never named).
  const std::string& path() const { return path_; }
  /// True when the scene differs from the file (an undo back to the saved state makes it clean).
  bool dirty() const { return scene_.has_value() && revision_ != saved_revision_; }
  /// Changes every time the scene changes (edit, undo, redo, open): views rebuild on change.
  std::uint64_t revision() const { return revision_; }

  /// The last scene that compiled (may be older than scene() when compileErrors() is not
  /// empty); null when none has.
  std::shared_ptr<const CompiledScene> compiled() const { return compiled_; }
  /// Why the current scene does not compile (empty when it does).
  const std::vector<Diagnostic>& compileErrors() const { return compile_errors_; }
  /// Why the last open() failed (empty after a successful open).
  const std::vector<Diagnostic>& loadErrors() const { return load_errors_; }

  /// Writes the scene to the autosave location of its path (see autosavePath), when it has
  /// unsaved changes. "" on success or when there was nothing to write, else the reason.
  std::string autosave();
  /// The autosave of a scene path: `.rstation-autosave/NAME/NAME` in the file's directory (a
  /// copy of its included module files beside it, as their include entries name them).
  static std::string autosavePath(const std::string& path);
  /// True when an autosave of the document's path exists and is newer than the file.
  bool hasRecoverableAutosave() const;
  /// Replaces the scene by its autosave, as one undoable edit (the document is then dirty).
  /// "" on success, else the reason.
  std::string recoverAutosave();
  /// Deletes the autosave of the document's path, if any.
  void discardAutosave() const;

 private:
  /// A scene as it was before an edit (or after an undone one).
  struct Snapshot {
    Scene scene;             ///< the whole scene
    std::uint64_t revision;  ///< its revision
    std::string what;        ///< the edit that leaves or restores it
  };
  void recompile();

  std::optional<Scene> scene_;
  std::string path_;
  std::uint64_t revision_ = 0, saved_revision_ = 0, next_revision_ = 1, autosaved_revision_ = 0;
  std::vector<Snapshot> undo_, redo_;
  std::shared_ptr<const CompiledScene> compiled_;
  std::vector<Diagnostic> compile_errors_, load_errors_;
};

/// The module at a path ("" the top, "base", "base/gearbox") of a scene, or null.
Module* findModule(Scene& scene, const std::string& path);
/// The module at a path of a scene, or null.
const Module* findModule(const Scene& scene, const std::string& path);

}  // namespace rs::app::editor
