// Structural editing from the assembly tree: the context menu of every tree node and the
// dialogs it opens (Group into module…, Ungroup, Save module to file…, Insert module from
// file…, Rename…, Delete…, Add link…, Add port…, Add joint…, Add gear to link…, Add motor to
// link…, Add gear mesh…, Add spring/damper…; the last four refused unless the scene still
// flattens and compiles), each applied through
// Document::edit with the engine's scene_edit operations, so undo and redo work and a refused
// edit changes nothing and says why. Also the tree's multi-selection (ctrl+click adds or
// removes a node) and which modules included from files are open for editing (closed ones are
// read-only until "Open module for editing").
//
// Widget names: "<node>/context" (the menu), "<node>/context/Group", ".../Ungroup", ".../Save",
// ".../Insert", ".../Rename", ".../Delete", ".../AddLink", ".../AddPort", ".../AddJoint",
// ".../AddGear", ".../AddMotor", ".../AddMesh", ".../AddSpring", ".../Open"; "Dialog/Group/name", "Dialog/Group/gateway/L3.tool", "Dialog/Group/OK",
// "Dialog/Group/error"; "Dialog/Rename/name"; "Dialog/Delete/dependents"; "Dialog/<kind>/OK",
// "Dialog/<kind>/Cancel". ImGui stays inside structure_actions.cpp and structure_dialogs.cpp.
#pragma once

#include "app/editor/document.hpp"
#include "engine/model/scene_edit.hpp"

#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace rs::app::editor {

/// A module as a tree node: its parent's path and its name (the top: "" and "").
inline ElementRef moduleElement(const std::string& path) {
  const auto slash = path.rfind('/');
  return {ElementKind::Module, slash == std::string::npos ? "" : path.substr(0, slash),
          slash == std::string::npos ? path : path.substr(slash + 1), ""};
}

/// The tree's structural actions (see the header comment). One per editor.
class StructureActions {
 public:
  /// Registers the last ImGui item under a widget name with the text it shows.
  using Record = std::function<void(const std::string& name, std::string text)>;
  /// Sets the status bar's message (error: drawn in red).
  using Status = std::function<void(std::string text, bool error)>;

  StructureActions(Document& doc, Record record, Status status);
  ~StructureActions();

  /// Call right after drawing a tree node (`widget` its registered name): ctrl+click adds it to
  /// or removes it from the multi-selection, a plain click makes it the only one, a right click
  /// opens its context menu.
  void node(const ElementRef& element, const std::string& widget);
  /// Draws the open dialog; call once per frame outside any window.
  void dialogs();

  /// True when elements of module `path` are read-only: it or a module around it was included
  /// from a file and is not open for editing.
  bool readOnly(const std::string& path) const;
  /// The outermost closed module around `path` (itself included), "" when none.
  std::string closedModule(const std::string& path) const;
  /// Why an edit of `element` (its full name, e.g. "base/lower_arm"; "" for the module itself)
  /// in module `path` is refused, with the way to open it ("" when editable): "base/lower_arm is
  /// in module 'base', read-only (included from hr120_base.yaml): right-click base › Open module
  /// for editing". Every editing path (inspector, context menu, dialogs) refuses with it.
  std::string readOnlyReason(const std::string& path, const std::string& element) const;
  /// The nodes selected for grouping (ctrl+click), in the order picked.
  const std::vector<ElementRef>& multiSelection() const { return multi_; }

 private:
  struct DialogState;
  void contextMenu(const ElementRef& element, const std::string& widget);
  void open(int kind, const ElementRef& element);
  bool apply(const std::string& what, const std::function<EditNotes(Scene&)>& change);

  Document& doc_;
  Record record_;
  Status status_;
  std::vector<ElementRef> multi_;
  std::set<std::string> opened_;     // module paths open for editing
  std::string opened_for_;           // the document path they belong to
  std::uint64_t multi_revision_ = 0; // the document revision the multi-selection was made at
  std::unique_ptr<DialogState> dialog_;
};

}  // namespace rs::app::editor
