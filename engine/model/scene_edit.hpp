// Structural edits of a Scene, as the editor makes them: grouping elements into a module and
// ungrouping it, moving a module to its own file and inserting one from a file, renaming with
// every reference updated, removing with the list of dependents, adding links, ports and joints.
//
// Every operation is all or nothing: it works on a copy and assigns it only when the result
// still flattens (when the scene flattened before; otherwise when it adds no new problem), and
// otherwise throws std::invalid_argument naming the element and the reference concerned. The
// scene is then exactly as it was. Operations return what the designer should be told (names
// prefixed to avoid a clash, hosts made explicit, levels that change), possibly nothing.
//
// References are rewritten in the scope they are written in (graph.hpp): a module's joints,
// meshes, springs, allowed contacts, gateways, hosts and its sub-module entries' hosts name
// "link", "link.port" or "sub.gateway" of that module. Motion files name joints by full name
// ("base/U"): an edit that changes full joint names (renaming a joint or a module, grouping,
// ungrouping) renames them in the motion files' texts too (edited_text, written on save).
#pragma once

#include "engine/model/graph.hpp"

#include <string>
#include <vector>

namespace rs {

/// What an ElementRef names.
enum class ElementKind { Link, Port, Joint, Mesh, Spring, Gateway, Module, Contact };

/// An element of a scene: its kind, the module it belongs to and its name there.
struct ElementRef {
  ElementKind kind = ElementKind::Link;
  std::string module;  ///< path of the module holding it ("" top, "base", "base/gb"); for a Module, its parent
  std::string name;    ///< its name in that module (the link, for a port; the index, for a contact)
  std::string port;    ///< Port only: the port's name
  bool operator==(const ElementRef& o) const = default;
  bool operator<(const ElementRef& o) const;
};

/// "link 'base/lower_arm'", "port 'L6.tool'", "module 'base/gb'": an element as messages name it.
std::string describe(const ElementRef& element);

/// What to tell the designer about an edit that succeeded.
using EditNotes = std::vector<std::string>;

/// The module at `path` ("" the top), or null.
Module* moduleAt(Scene& scene, const std::string& path);
/// The module at `path` ("" the top), or null.
const Module* moduleAt(const Scene& scene, const std::string& path);

/// A port of the group that the new module shows: the gateway's name and the inner port
/// ("link", "link.port" or "sub.gateway", as written inside the group).
struct GatewaySpec {
  std::string name;
  std::string port;
};

/// Elements of one module to group: names of its links, joints, meshes, springs, sub-modules.
struct GroupSelection {
  std::vector<std::string> links, joints, meshes, springs, modules;
};

/// Moves the selected elements of module `parent` into a new inline sub-module `name` of it
/// that shows `gateways`. Allowed contacts between two grouped bodies move with them. Every
/// reference from outside the group to one of its ports becomes "name.gateway"; a joint uses a
/// gateway no other outside joint uses (a gateway is connected once). Transmission elements of
/// the group whose host stays outside keep it as the new module's default host. Throws
/// std::invalid_argument when an outside element names a port of the group that is not a
/// gateway (naming both), when a grouped element names something that stays outside, when the
/// ground link would leave the top module, or when a name is taken or unknown. The grouped
/// joints' full names gain "name/": motion files naming them are rewritten (see rename).
EditNotes groupIntoModule(Scene& scene, const std::string& parent, const GroupSelection& elements,
                          const std::string& name, const std::vector<GatewaySpec>& gateways);

/// Inlines sub-module `path` into its parent (the inverse of groupIntoModule): references
/// "sub.gateway" become the gateway's inner port; an element whose name is taken in the parent
/// is renamed "sub_name" (said in the notes), its default host becomes explicit, a level it had
/// that differs from the parent's is said. Throws std::invalid_argument for the top or an
/// unknown module. Its joints' full names lose "sub/": motion files naming them are rewritten.
EditNotes ungroup(Scene& scene, const std::string& path);

/// Makes module `path` an included file entry: `file` is written relative to the directory of
/// the file that includes it (an absolute path is made relative when that is known), and
/// saveScene writes the module there. Files of modules it includes are re-based. Throws
/// std::invalid_argument for the top, an unknown module or an empty file name.
EditNotes saveModuleToFile(Scene& scene, const std::string& path, const std::string& file);

/// Reads the module file `file` (relative to the including file's directory, or absolute) and
/// includes it in module `parent` as `name` ("" : the name the file declares). Throws
/// std::invalid_argument with the file's problems, or when the name is taken.
EditNotes insertModuleFromFile(Scene& scene, const std::string& parent, const std::string& file,
                               const std::string& name);

/// Renames an element and every reference to it (joints, meshes, springs, contacts, gateways,
/// hosts, the ground). Throws std::invalid_argument when the name is invalid or taken.
/// Renaming a joint or a module changes full joint names: the scene's motion files that name
/// them get their new text (Scene::NamedMotion::edited_text, saved with the scene), as grouping
/// and ungrouping do; the notes say which files change.
EditNotes rename(Scene& scene, const ElementRef& element, const std::string& new_name);

/// The elements that name `element` and would break without it (joints on a link's ports,
/// meshes, springs, contacts, gateways, hosts), each once, directly or through a gateway that
/// depends on it. Throws std::invalid_argument for an unknown element.
std::vector<ElementRef> dependentsOf(const Scene& scene, const ElementRef& element);

/// Removes an element that nothing depends on. Throws std::invalid_argument listing the
/// dependents otherwise (see dependentsOf), or for the ground link.
void removeElement(Scene& scene, const ElementRef& element);

/// Removes an element and all its dependents; returns the dependents removed.
std::vector<ElementRef> removeWithDependents(Scene& scene, const ElementRef& element);

/// Adds a link to a module. Throws std::invalid_argument when its name is invalid or taken.
void addLink(Scene& scene, const std::string& module, const Link& link);
/// Adds a port to a link. Throws std::invalid_argument when the name is invalid or taken.
void addPort(Scene& scene, const std::string& module, const std::string& link, const Port& port);
/// Adds a joint to a module, checked by flattening: an unknown port, a port already the child
/// of a joint or a bad axis is refused with flatten's reason.
void addJoint(Scene& scene, const std::string& module, const Joint& joint);

/// A uniform box (full extents x, y, z) of mass m: its inertia about the centre.
RigidInertia boxInertia(double mass, const Vec3& size);
/// A uniform cylinder of mass m, radius r, length l along z: its inertia about the centre.
RigidInertia cylinderInertia(double mass, double radius, double length);

}  // namespace rs
