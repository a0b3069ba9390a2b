// Internal to the tree's structural editing (structure_actions.cpp, structure_dialogs.cpp): the
// dialog kinds, the state of the open dialog, and the module-path helpers both files use.
#pragma once

#include "app/editor/structure_actions.hpp"

#include <string>
#include <utility>
#include <vector>

namespace rs::app::editor {

namespace structure {

/// The dialogs of the context menu (kNone: none open); indexes the dialogs' titles.
enum Kind { kNone, kGroup, kRename, kDelete, kSaveModule, kInsertModule, kAddLink, kAddPort, kAddJoint,
           kAddGear, kAddMotor, kAddMesh, kAddSpring };

/// `name` inside module `parent` ("" the top): "parent/name".
inline std::string joinPath(const std::string& parent, const std::string& name) {
  return parent.empty() ? name : parent + "/" + name;
}

/// The module path an element's edits happen in: its own module, or a module node's own path.
inline std::string ownPath(const ElementRef& e) { return e.kind == ElementKind::Module ? joinPath(e.module, e.name) : e.module; }

}  // namespace structure

/// The dialog being shown and what is typed in it.
struct StructureActions::DialogState {
  int kind = structure::kNone;       // a structure::Kind
  bool opening = false;               // to be opened on the next frame
  ElementRef element;                 // the node it was opened from
  std::string error;                  // why the last OK was refused
  // Group
  std::string parent;                 // module the grouped elements are in
  GroupSelection group;              // the elements grouped
  std::vector<std::pair<std::string, bool>> ports;  // candidate gateway ports, chosen or not
  // Text fields
  std::string name, file, parent_port, child;  // the text fields (by dialog: see structure_dialogs.cpp)
  int shape = 0;                      // add link: 0 box, 1 cylinder, 2 mesh file
  int joint_type = 0;                 // add joint: index into kJointTypes
  double mass = 1.0;                  // add link [kg]
  double size[3] = {0.1, 0.1, 0.3};   // box extents, or radius and length
  double xyz[3] = {0, 0, 0};          // add port: position; add joint: axis
  std::vector<ElementRef> dependents; // delete
  // Transmission elements
  int teeth = 20;                     // add gear
  double gear_module = 0.002;         // add gear: module [m]
  double rotor_inertia = 1e-4;        // add motor [kg·m²]
  std::string motor_joint;            // add motor: the joint turning the link ("" none)
  bool set_motor_actuation = true;    // add motor: make that joint's actuation motor
  int mesh_type = 0;                  // add gear mesh: index into kMeshTypes
  int spring_type = 0;                // add spring: 0 linear, 1 torsional
  double stiffness = 1000, damping = 0, rest = 0, preload = 0;  // add spring: its coefficients
};

}  // namespace rs::app::editor
