// The editor's inspector (its right panel): every property of the selected element, checked as
// the designer types (inspector_fields.hpp) and applied as one undoable document edit, refused
// with the reason when the edited scene would no longer compile (when it compiled before):
//   module      its key, file, level in force and counts (read-only here)
//   link        role, host, mass, centre of mass, inertia, inertia_check; its first visual's file,
//               scale and offset, "Inertia from mesh" (the closed mesh's volume properties, or
//               the CAD solid's, shown until applied); gear and motor specs; its ports (a click
//               selects one)
//   port        xyz and rpy [deg]
//   joint       type, axis, pitch, role, host, actuation, initial value and limits
//   gear mesh   type, gears, crossed, centre distance
//   spring      type, ends or joint, stiffness, damping, rest, preload (a gas table read-only)
// An element of a module included from a file and not open for editing is shown disabled, with
// the reason (StructureActions::readOnlyReason). Under it, the joint sliders: the pose of every
// independent coordinate (view state, loops closed at each pose; never a document edit).
//
// Widget names: "Inspector/title", "Inspector/readonly", "Inspector/<field>" (mass, com_x, Ixx,
// role, host, mesh_file, mesh_scale, gear_teeth, rotor_inertia, port_xyz, type, axis, lower,
// upper, stiffness, ... as in inspector_panel.cpp) and "Inspector/<field>/error",
// "Inspector/ports/<port>", "Inspector/mesh_inertia" (/result, /apply, /error), "Pose/<coordinate>",
// "Pose/reset". ImGui stays inside inspector_panel.cpp.
#pragma once

#include "app/editor/inspector_fields.hpp"
#include "app/editor/tree_panel.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace rs::app::editor {

class SceneView;

/// What the inspector needs from the editor around it.
struct InspectorHost {
  Document& doc;                                                          ///< the document inspected
  StructureActions& structure;                                            ///< the read-only rule
  SceneView& view;                                                        ///< the pose (sliders), the mesh cache
  std::function<void(const std::string& name, std::string text)> record;  ///< registers the last ImGui item
  std::function<void(std::string text, bool error)> status;               ///< the status bar
  std::function<const Selection&()> selection;                            ///< the current selection
  std::function<void(const Selection&)> select;                           ///< selects an element (a port)
  /// Applies a document edit through the editor (status bar, undo): "" when applied, else why not.
  std::function<std::string(const std::string& what, const std::function<void(Scene&)>& change)> apply_edit;
};

/// The inspector panel (see the header comment).
class InspectorPanel {
 public:
  /// An inspector over the host's document and selection.
  explicit InspectorPanel(InspectorHost host);

  /// Draws the panel as a fixed window at (x, y), w × h.
  void draw(float x, float y, float w, float h);
  /// Forgets what the fields are being typed to (the selection or the document changed).
  void clearFields() { fields_.clear(); }

 private:
  /// "Inertia from mesh": the result for a link (full name) at a document revision, or why not.
  struct MeshInertiaResult {
    std::string link;
    std::uint64_t revision = 0;
    std::optional<RigidInertia> inertia;
    double volume = 0, density = 0;
    std::string error;
  };

  const Selection& selection() const { return host_.selection(); }
  void record(const std::string& name, std::string text = {}) { host_.record(name, std::move(text)); }
  void setStatus(std::string text, bool error = false) { host_.status(std::move(text), error); }
  bool button(const char* label, const std::string& name);
  std::string readOnlyReason() const;
  void applyChecked(const std::string& what, const std::function<void(Scene&)>& change);
  void inspectModule(const Scene& s, const Module& m);
  void inspectLink(const Scene& s, const Link& link);
  void meshInertiaTool(const Link& link, const std::function<void(const std::string&, std::function<void(Link&)>)>& editLink);
  void inspectPort(const Link& link, const Port& port);
  void inspectJoint(const Joint& joint);
  void inspectMesh(const Mesh& mesh);
  void inspectSpring(const Spring& spring);
  void posePanel();

  InspectorHost host_;
  InspectorFields fields_;
  MeshInertiaResult mesh_inertia_;
};

}  // namespace rs::app::editor
