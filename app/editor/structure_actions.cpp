// Structural editing from the assembly tree (see structure_actions.hpp).
//
// [SECTION] helpers
// [SECTION] tree nodes: selection and context menu
// [SECTION] dialogs
#include "app/editor/structure_actions.hpp"

#include "engine/format/model.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace rs::app::editor {

namespace fs = std::filesystem;

// ----------------------------------------------------------------------------------------
// [SECTION] helpers
// ----------------------------------------------------------------------------------------

namespace {

enum Kind { kNone, kGroup, kRename, kDelete, kSaveModule, kInsertModule, kAddLink, kAddPort, kAddJoint,
           kAddGear, kAddMotor, kAddMesh, kAddSpring };

/// Widget-name word of each dialog.
const char* dialogWord(int kind) {
  switch (kind) {
    case kGroup: return "Group";
    case kRename: return "Rename";
    case kDelete: return "Delete";
    case kSaveModule: return "SaveModule";
    case kInsertModule: return "Insert";
    case kAddLink: return "AddLink";
    case kAddPort: return "AddPort";
    case kAddJoint: return "AddJoint";
    case kAddGear: return "AddGear";
    case kAddMotor: return "AddMotor";
    case kAddMesh: return "AddMesh";
    case kAddSpring: return "AddSpring";
    default: return "";
  }
}

std::string joinPath(const std::string& parent, const std::string& name) {
  return parent.empty() ? name : parent + "/" + name;
}

/// The module path an element's edits happen in: its own module, or a module node's own path.
std::string ownPath(const ElementRef& e) { return e.kind == ElementKind::Module ? joinPath(e.module, e.name) : e.module; }

/// A text field over a std::string; returns true when edited.
bool textField(const char* label, std::string& value, float width = -1) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, "%s", value.c_str());
  ImGui::SetNextItemWidth(width);
  const bool changed = ImGui::InputText(label, buf, sizeof buf);
  if (changed) value = buf;
  return changed;
}

/// Every reference in module m's scope written by an element not in `inside` (links, joints,
/// meshes, springs, modules of the group): the ports the outside uses.
std::set<std::string> outsideRefs(const Module& m, const GroupSelection& g) {
  auto in = [](const std::vector<std::string>& v, const std::string& n) { return std::find(v.begin(), v.end(), n) != v.end(); };
  std::set<std::string> out;
  for (const Link& l : m.links)
    if (!in(g.links, l.name) && !l.host.empty()) out.insert(l.host);
  for (const Joint& j : m.joints)
    if (!in(g.joints, j.name)) out.insert({j.parent, j.child, j.host});
  for (const Mesh& me : m.meshes)
    if (!in(g.meshes, me.name)) out.insert({me.a, me.b});
  for (const Spring& sp : m.springs)
    if (!in(g.springs, sp.name)) out.insert({sp.a, sp.b, sp.host});
  for (const Gateway& gw : m.gateways) out.insert(gw.port);
  for (const AllowedContact& c : m.allowed_contacts) out.insert({c.a, c.b});
  for (const Module& sub : m.modules)
    if (!in(g.modules, sub.name) && !sub.host.empty()) out.insert(sub.host);
  return out;
}

}  // namespace

/// The dialog being shown and what is typed in it.
struct StructureActions::DialogState {
  int kind = kNone;
  bool opening = false;
  ElementRef element;                 // the node it was opened from
  std::string error;                  // why the last OK was refused
  // Group
  std::string parent;                 // module the grouped elements are in
  GroupSelection group;
  std::vector<std::pair<std::string, bool>> ports;  // candidate gateway ports, chosen or not
  // Text fields
  std::string name, file, parent_port, child;
  int shape = 0;                      // add link: 0 box, 1 cylinder, 2 mesh file
  int joint_type = 0;                 // add joint: index into kJointTypes
  double mass = 1.0;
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
  double stiffness = 1000, damping = 0, rest = 0, preload = 0;
};

namespace {
constexpr JointType kJointTypes[] = {JointType::Revolute, JointType::Prismatic, JointType::Fixed, JointType::Screw,
                                     JointType::Spherical, JointType::Universal};
constexpr MeshType kMeshTypes[] = {MeshType::Spur, MeshType::Internal, MeshType::Bevel, MeshType::Rack, MeshType::Belt,
                                   MeshType::Chain};

/// Throws std::invalid_argument with flatten's (or compile's) first reason when the scene does
/// not compile; used after an edit of a scene that compiled before.
void requireCompiles(const Scene& s) {
  try {
    (void)compile(flatten(s));
  } catch (const SceneError& e) {
    throw std::invalid_argument(e.diagnostics().empty() ? std::string(e.what()) : e.diagnostics().front().message);
  }
}

/// The link's element in module m, or null.
Link* linkIn(Scene& s, const std::string& module, const std::string& name) {
  if (Module* m = findModule(s, module))
    for (Link& l : m->links)
      if (l.name == name) return &l;
  throw std::invalid_argument("link '" + name + "' is gone");
}

/// The joint of module m whose child is the link (its body or one of its ports), "" when none.
std::string jointTurning(const Module& m, const std::string& link) {
  for (const Joint& j : m.joints)
    if (j.child == link || j.child.rfind(link + ".", 0) == 0) return j.name;
  return "";
}
}

StructureActions::StructureActions(Document& doc, Record record, Status status)
    : doc_(doc), record_(std::move(record)), status_(std::move(status)), dialog_(std::make_unique<DialogState>()) {}

StructureActions::~StructureActions() = default;

std::string StructureActions::closedModule(const std::string& path) const {
  const Scene* s = doc_.scene();
  if (!s || path.empty()) return "";
  std::string prefix;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t slash = path.find('/', start);
    prefix = path.substr(0, slash);
    const Module* m = findModule(*s, prefix);
    if (m && !m->file.empty() && !(opened_for_ == doc_.path() && opened_.count(prefix))) return prefix;
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return "";
}

bool StructureActions::readOnly(const std::string& path) const { return !closedModule(path).empty(); }

std::string StructureActions::readOnlyReason(const std::string& path, const std::string& element) const {
  const std::string closed = closedModule(path);
  if (closed.empty()) return "";
  const Scene* s = doc_.scene();
  const Module* m = s ? findModule(*s, closed) : nullptr;
  const std::string from = m ? " (included from " + m->file + ")" : "";
  const std::string how = ": right-click " + closed + " › Open module for editing";
  if (element.empty() || element == closed) return "module '" + closed + "' is read-only" + from + how;
  return element + " is in module '" + closed + "', read-only" + from + how;
}

namespace {
/// The module an action of the context menu (a dialog kind) writes into: the node's own module,
/// or for a module node its own path where the action adds inside it.
std::string writesInto(int kind, const ElementRef& e) {
  switch (kind) {
    case kInsertModule:
    case kAddLink:
    case kAddMesh: return ownPath(e);
    case kAddJoint:
    case kAddSpring: return e.kind == ElementKind::Module ? ownPath(e) : e.module;
    default: return e.module;
  }
}

/// The element's full name as the read-only reason gives it ("base/lower_arm", "base/L1.tool").
std::string fullName(const ElementRef& e) {
  return joinPath(e.module, e.name) + (e.kind == ElementKind::Port ? "." + e.port : std::string());
}
}  // namespace

bool StructureActions::apply(const std::string& what, const std::function<EditNotes(Scene&)>& change) {
  EditNotes notes;
  const std::string error = doc_.edit(what, [&](Scene& s) { notes = change(s); });
  if (!error.empty()) {
    dialog_->error = error;
    status_(what + " refused: " + error, true);
    return false;
  }
  std::string text = what;
  for (const std::string& n : notes) text += "; " + n;
  if (!doc_.compileErrors().empty())
    status_(text + "; the scene does not compile: " + doc_.compileErrors().front().str(), true);
  else
    status_(text, false);
  multi_.clear();
  return true;
}

// ----------------------------------------------------------------------------------------
// [SECTION] tree nodes: selection and context menu
// ----------------------------------------------------------------------------------------

void StructureActions::node(const ElementRef& element, const std::string& widget) {
  if (doc_.revision() != multi_revision_) {
    multi_.clear();
    multi_revision_ = doc_.revision();
  }
  if (opened_for_ != doc_.path()) {
    opened_.clear();
    opened_for_ = doc_.path();
  }
  if (ImGui::IsItemClicked(ImGuiMouseButton_Left) && !ImGui::IsItemToggledOpen()) {
    const auto it = std::find(multi_.begin(), multi_.end(), element);
    if (ImGui::GetIO().KeyCtrl) {
      if (it == multi_.end())
        multi_.push_back(element);
      else
        multi_.erase(it);
    } else {
      multi_ = {element};
    }
  }
  // The multi-selection is shown over the rows (the single selection keeps its own look).
  if (multi_.size() > 1 && std::find(multi_.begin(), multi_.end(), element) != multi_.end()) {
    ImVec4 c = ImGui::GetStyleColorVec4(ImGuiCol_Header);
    c.w = 0.45f;
    ImGui::GetWindowDrawList()->AddRectFilled(ImGui::GetItemRectMin(), ImGui::GetItemRectMax(),
                                              ImGui::ColorConvertFloat4ToU32(c));
  }
  contextMenu(element, widget);
}

void StructureActions::contextMenu(const ElementRef& e, const std::string& widget) {
  // Opened on the right button's release over the node (as BeginPopupContextItem), by an id
  // of its own: rows of different modules may share an ImGui id.
  const std::string popup = "ctx:" + widget;
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Right) && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenBlockedByPopup)) {
    ImGui::OpenPopup(popup.c_str());
  }
  if (!ImGui::BeginPopup(popup.c_str())) return;
  record_(widget + "/context", "context menu");
  const std::string base = widget + "/context/";
  auto item = [&](const char* label, const std::string& word, bool enabled = true) {
    const bool clicked = ImGui::MenuItem(label, nullptr, false, enabled);
    record_(base + word, label);
    return clicked;
  };
  // An editing item whose module (`into`) is read-only is drawn dimmed and, clicked, refuses
  // with the reason in the status bar instead of acting.
  auto edit = [&](const char* label, const std::string& word, const std::string& into, bool enabled = true) {
    const std::string why = readOnlyReason(into, into == e.module ? fullName(e) : into);
    if (!why.empty()) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    const bool clicked = item(label, word, enabled);
    if (!why.empty()) ImGui::PopStyleColor();
    if (clicked && !why.empty()) status_(why, true);
    return clicked && why.empty();
  };
  // A node inside a closed module: the reason, the way to open it, then the (refusing) actions.
  const bool is_module = e.kind == ElementKind::Module;
  const std::string where = e.module;  // structural edits of the node happen in its module
  const std::string closed = closedModule(where);
  const Scene* s = doc_.scene();
  if (!closed.empty()) {
    const std::string why = readOnlyReason(where, fullName(e));
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 340);
    ImGui::TextDisabled("%s", why.c_str());
    ImGui::PopTextWrapPos();
    record_(base + "readonly", why);
    if (item(("Open module '" + closed + "' for editing").c_str(), "Open")) {
      opened_.insert(closed);
      status_("module '" + closed + "' is open for editing (saving writes its file)", false);
    }
    ImGui::Separator();
  }
  const bool top = is_module && e.name.empty();
  if (is_module && !top) {
    const Module* m = s ? findModule(*s, ownPath(e)) : nullptr;
    if (m && !m->file.empty()) {
      const std::string path = ownPath(e);
      const bool open = opened_.count(path) > 0;
      if (item(open ? "Close module (read-only)" : "Open module for editing", "Open")) {
        if (open)
          opened_.erase(path);
        else
          opened_.insert(path);
        status_(std::string("module '") + path + (open ? "' is read-only" : "' is open for editing"), false);
      }
      ImGui::Separator();
    }
  }
  // Grouping: the multi-selection when this node is in it, else this node.
  if (!top) {
    const bool in_multi = std::find(multi_.begin(), multi_.end(), e) != multi_.end();
    const std::vector<ElementRef> members = in_multi ? multi_ : std::vector<ElementRef>{e};
    bool one_module = std::all_of(members.begin(), members.end(), [&](const ElementRef& m) {
      return m.module == e.module && m.kind != ElementKind::Port;
    });
    const std::string label = members.size() > 1 ? "Group " + std::to_string(members.size()) + " elements into module…"
                                                 : std::string("Group into module…");
    if (edit(label.c_str(), "Group", e.module, one_module && e.kind != ElementKind::Port)) {
      DialogState& d = *dialog_;
      d = DialogState{};
      d.kind = kGroup;
      d.opening = true;
      d.element = e;
      d.parent = e.module;
      d.name = "group";
      for (const ElementRef& m : members) {
        switch (m.kind) {
          case ElementKind::Link: d.group.links.push_back(m.name); break;
          case ElementKind::Joint: d.group.joints.push_back(m.name); break;
          case ElementKind::Mesh: d.group.meshes.push_back(m.name); break;
          case ElementKind::Spring: d.group.springs.push_back(m.name); break;
          case ElementKind::Module: d.group.modules.push_back(m.name); break;
          default: break;
        }
      }
      // Candidate gateways: every port of the grouped links and the grouped modules' gateways,
      // chosen at first when something outside names it.
      const Module* parent = s ? findModule(*s, d.parent) : nullptr;
      if (parent) {
        const std::set<std::string> used = outsideRefs(*parent, d.group);
        for (const Link& l : parent->links) {
          if (std::find(d.group.links.begin(), d.group.links.end(), l.name) == d.group.links.end()) continue;
          d.ports.push_back({l.name, used.count(l.name) > 0});
          for (const Port& p : l.ports) d.ports.push_back({l.name + "." + p.name, used.count(l.name + "." + p.name) > 0});
        }
        for (const Module& sub : parent->modules) {
          if (std::find(d.group.modules.begin(), d.group.modules.end(), sub.name) == d.group.modules.end()) continue;
          for (const Gateway& g : sub.gateways)
            d.ports.push_back({sub.name + "." + g.name, used.count(sub.name + "." + g.name) > 0});
        }
      }
    }
    if (is_module && edit("Ungroup", "Ungroup", e.module)) {
      const std::string path = ownPath(e);
      apply("ungroup module '" + path + "'", [path](Scene& sc) { return ungroup(sc, path); });
    }
    if (is_module && edit("Save module to file…", "Save", e.module)) open(kSaveModule, e);
    if (edit("Rename…", "Rename", e.module)) open(kRename, e);
    if (edit("Delete…", "Delete", e.module)) open(kDelete, e);
  }
  if (is_module) {
    ImGui::Separator();
    if (edit("Insert module from file…", "Insert", writesInto(kInsertModule, e))) open(kInsertModule, e);
    if (edit("Add link…", "AddLink", writesInto(kAddLink, e))) open(kAddLink, e);
    if (edit("Add joint…", "AddJoint", writesInto(kAddJoint, e))) open(kAddJoint, e);
    if (edit("Add gear mesh…", "AddMesh", writesInto(kAddMesh, e))) open(kAddMesh, e);
    if (edit("Add spring/damper…", "AddSpring", writesInto(kAddSpring, e))) open(kAddSpring, e);
  }
  if (e.kind == ElementKind::Link) {
    if (edit("Add port…", "AddPort", e.module)) open(kAddPort, e);
    if (edit("Add joint from this link…", "AddJoint", e.module)) open(kAddJoint, e);
    if (edit("Add gear to link…", "AddGear", e.module)) open(kAddGear, e);
    if (edit("Add motor to link…", "AddMotor", e.module)) open(kAddMotor, e);
    if (edit("Add spring/damper from this link…", "AddSpring", e.module)) open(kAddSpring, e);
  }
  ImGui::EndPopup();
}

void StructureActions::open(int kind, const ElementRef& e) {
  // Every dialog that writes into a read-only module is refused before it opens.
  const std::string into = writesInto(kind, e);
  if (const std::string why = readOnlyReason(into, into == e.module ? fullName(e) : into); !why.empty())
    return status_(why, true);
  DialogState& d = *dialog_;
  d = DialogState{};
  d.kind = kind;
  d.opening = true;
  d.element = e;
  const Scene* s = doc_.scene();
  switch (kind) {
    case kRename: d.name = e.kind == ElementKind::Port ? e.port : e.name; break;
    case kDelete:
      if (s) {
        try {
          d.dependents = dependentsOf(*s, e);
        } catch (const std::exception& ex) {
          d.error = ex.what();
        }
      }
      break;
    case kSaveModule: d.file = e.name + ".yaml"; break;
    case kAddLink: d.name = "link"; break;
    case kAddPort: d.name = "port"; break;
    case kAddJoint:
      d.name = "joint";
      d.xyz[2] = 1;  // axis z
      if (e.kind == ElementKind::Link) d.parent_port = e.name;
      break;
    case kAddGear:
      d.xyz[0] = d.xyz[1] = d.xyz[2] = 0;  // axis 0: the axis of the joint that carries it
      break;
    case kAddMotor:
      if (const Module* m = s ? findModule(*s, e.module) : nullptr) d.motor_joint = jointTurning(*m, e.name);
      break;
    case kAddMesh: d.name = "mesh"; break;
    case kAddSpring:
      d.name = "spring";
      if (e.kind == ElementKind::Link) d.parent_port = e.name;
      break;
    default: break;
  }
}

// ----------------------------------------------------------------------------------------
// [SECTION] dialogs
// ----------------------------------------------------------------------------------------

void StructureActions::dialogs() {
  DialogState& d = *dialog_;
  if (d.kind == kNone) return;
  const std::string word = dialogWord(d.kind);
  const std::string base = "Dialog/" + word + "/";
  const char* titles[] = {"", "Group into module", "Rename", "Delete", "Save module to file", "Insert module from file",
                          "Add link", "Add port", "Add joint", "Add gear to link", "Add motor to link",
                          "Add gear mesh", "Add spring/damper"};
  const std::string title = std::string(titles[d.kind]) + "###structure";
  if (d.opening) {
    ImGui::OpenPopup(title.c_str());
    d.opening = false;
  }
  ImGui::SetNextWindowSize(ImVec2(460, 0));
  if (!ImGui::BeginPopupModal(title.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    d.kind = kNone;
    return;
  }
  record_("Dialog/" + word, titles[d.kind]);
  const ElementRef& e = d.element;
  const std::string own = ownPath(e);
  bool ok = false;
  auto field = [&](const char* label, std::string& value, const std::string& name) {
    ImGui::TextUnformatted(label);
    if (ImGui::IsWindowAppearing() && name == "name") ImGui::SetKeyboardFocusHere();
    textField(("##" + name).c_str(), value);
    record_(base + name, value);
  };
  auto number = [&](const char* label, double& value, const std::string& name) {
    ImGui::SetNextItemWidth(120);
    ImGui::InputDouble(label, &value, 0, 0, "%.6g");
    record_(base + name, std::to_string(value));
  };

  switch (d.kind) {
    case kGroup: {
      std::string what;
      for (const auto* v : {&d.group.links, &d.group.joints, &d.group.meshes, &d.group.springs, &d.group.modules})
        for (const std::string& n : *v) what += (what.empty() ? "" : ", ") + n;
      ImGui::TextWrapped("Group %s of module '%s' into a new module.", what.c_str(),
                         d.parent.empty() ? doc_.scene()->top.name.c_str() : d.parent.c_str());
      field("module name", d.name, "name");
      ImGui::TextUnformatted("gateways (the ports the outside may connect to):");
      if (d.ports.empty()) ImGui::TextDisabled("(no ports)");
      for (auto& [port, chosen] : d.ports) {
        ImGui::Checkbox(port.c_str(), &chosen);
        record_(base + "gateway/" + port, chosen ? "on" : "off");
        if (chosen) {
          std::string gw = port;
          std::replace(gw.begin(), gw.end(), '.', '_');
          ImGui::SameLine();
          ImGui::TextDisabled("→ %s.%s", d.name.c_str(), gw.c_str());
        }
      }
      break;
    }
    case kRename:
      ImGui::TextWrapped("Rename %s; every reference to it is updated.", describe(e).c_str());
      field("new name", d.name, "name");
      break;
    case kDelete: {
      ImGui::TextWrapped("Delete %s?", describe(e).c_str());
      std::string list;
      for (const ElementRef& dep : d.dependents) list += (list.empty() ? "" : ", ") + describe(dep);
      if (d.dependents.empty()) {
        ImGui::TextDisabled("nothing depends on it");
      } else {
        ImGui::TextWrapped("These depend on it and are deleted with it:");
        for (std::size_t i = 0; i < d.dependents.size(); ++i) {
          ImGui::BulletText("%s", describe(d.dependents[i]).c_str());
          record_(base + "dependent/" + std::to_string(i), describe(d.dependents[i]));
        }
      }
      record_(base + "dependents", list);
      break;
    }
    case kSaveModule:
      ImGui::TextWrapped("Module '%s' goes into its own file (relative to the file that includes it); File › Save "
                         "writes it.", own.c_str());
      field("file", d.file, "file");
      break;
    case kInsertModule:
      ImGui::TextWrapped("Include a module file in module '%s'.", own.empty() ? doc_.scene()->top.name.c_str() : own.c_str());
      field("file", d.file, "file");
      field("name (empty: the file's)", d.name, "name");
      break;
    case kAddLink: {
      field("link name", d.name, "name");
      const char* shapes[] = {"box", "cylinder", "mesh file"};
      ImGui::SetNextItemWidth(160);
      ImGui::Combo("shape", &d.shape, shapes, 3);
      record_(base + "shape", shapes[d.shape]);
      number("mass [kg]", d.mass, "mass");
      if (d.shape == 0) {
        number("x [m]", d.size[0], "x");
        number("y [m]", d.size[1], "y");
        number("z [m]", d.size[2], "z");
      } else if (d.shape == 1) {
        number("radius [m]", d.size[0], "radius");
        number("length [m]", d.size[1], "length");
      } else {
        field("mesh file (relative to the module's file)", d.file, "mesh");
        number("x [m] (inertia box)", d.size[0], "x");
        number("y [m]", d.size[1], "y");
        number("z [m]", d.size[2], "z");
      }
      break;
    }
    case kAddPort:
      ImGui::TextWrapped("Add a port to link '%s'.", joinPath(e.module, e.name).c_str());
      field("port name", d.name, "name");
      number("x [m]", d.xyz[0], "x");
      number("y [m]", d.xyz[1], "y");
      number("z [m]", d.xyz[2], "z");
      break;
    case kAddJoint: {
      field("joint name", d.name, "name");
      const char* types[] = {"revolute", "prismatic", "fixed", "screw", "spherical", "universal"};
      ImGui::SetNextItemWidth(160);
      ImGui::Combo("type", &d.joint_type, types, 6);
      record_(base + "type", types[d.joint_type]);
      field("parent port (link, link.port or module.gateway)", d.parent_port, "parent");
      field("child (link, link.port or module.gateway)", d.child, "child");
      number("axis x", d.xyz[0], "axis_x");
      number("axis y", d.xyz[1], "axis_y");
      number("axis z", d.xyz[2], "axis_z");
      break;
    }
    case kAddGear: {
      ImGui::TextWrapped("Make link '%s' a gear body (pitch radius = module · teeth / 2).", joinPath(e.module, e.name).c_str());
      ImGui::SetNextItemWidth(120);
      ImGui::InputInt("teeth", &d.teeth, 0, 0);
      record_(base + "teeth", std::to_string(d.teeth));
      number("module [m]", d.gear_module, "module");
      number("axis x", d.xyz[0], "axis_x");
      number("axis y", d.xyz[1], "axis_y");
      number("axis z", d.xyz[2], "axis_z");
      ImGui::TextDisabled("axis 0, 0, 0: the axis of the revolute joint that carries it");
      break;
    }
    case kAddMotor: {
      ImGui::TextWrapped("Make link '%s' a motor rotor.", joinPath(e.module, e.name).c_str());
      number("rotor inertia [kg·m²]", d.rotor_inertia, "rotor_inertia");
      const Module* m = findModule(*doc_.scene(), e.module);
      const Joint* j = nullptr;
      if (m)
        for (const Joint& x : m->joints)
          if (x.name == d.motor_joint) j = &x;
      if (!j) {
        ImGui::TextWrapped("No joint turns this link: a rotor must be turned by a revolute joint with actuation motor.");
      } else if (j->type != JointType::Revolute) {
        ImGui::TextWrapped("Joint '%s' turning it is %s: a rotor needs a revolute joint.", j->name.c_str(), toString(j->type));
      } else if (j->actuation != Actuation::Motor) {
        ImGui::Checkbox(("set joint '" + j->name + "' to actuation motor").c_str(), &d.set_motor_actuation);
        record_(base + "set_actuation", d.set_motor_actuation ? "on" : "off");
      } else {
        ImGui::TextDisabled("turned by joint '%s' (actuation motor)", j->name.c_str());
      }
      record_(base + "joint", d.motor_joint);
      break;
    }
    case kAddMesh: {
      field("mesh name", d.name, "name");
      const char* types[] = {"spur", "internal", "bevel", "rack", "belt", "chain"};
      ImGui::SetNextItemWidth(160);
      ImGui::Combo("type", &d.mesh_type, types, 6);
      record_(base + "type", types[d.mesh_type]);
      field("gear a (link or module.gateway)", d.parent_port, "a");
      field("gear b", d.child, "b");
      break;
    }
    case kAddSpring: {
      field("spring name", d.name, "name");
      const char* types[] = {"linear (between two ports)", "torsional (on a joint)"};
      ImGui::SetNextItemWidth(220);
      ImGui::Combo("type", &d.spring_type, types, 2);
      record_(base + "type", d.spring_type == 0 ? "linear" : "torsional");
      if (d.spring_type == 0) {
        field("end a (link or link.port)", d.parent_port, "a");
        field("end b", d.child, "b");
      } else {
        field("joint", d.file, "joint");
      }
      number(d.spring_type == 0 ? "stiffness [N/m]" : "stiffness [N·m/rad]", d.stiffness, "stiffness");
      number(d.spring_type == 0 ? "damping [N·s/m]" : "damping [N·m·s/rad]", d.damping, "damping");
      number(d.spring_type == 0 ? "rest length [m]" : "rest angle [rad]", d.rest, "rest");
      number(d.spring_type == 0 ? "preload [N]" : "preload [N·m]", d.preload, "preload");
      break;
    }
    default: break;
  }
  if (!d.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.80f, 0.10f, 0.08f, 1));
    ImGui::TextWrapped("%s", d.error.c_str());
    ImGui::PopStyleColor();
    record_(base + "error", d.error);
  }
  const char* ok_label = d.kind == kDelete && !d.dependents.empty() ? "Delete with dependents" : "OK";
  ok = ImGui::Button(ok_label);
  record_(base + "OK", ok_label);
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel");
  record_(base + "Cancel", "Cancel");
  if (cancel) {
    d.kind = kNone;
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  if (ok) {
    bool done = false;
    switch (d.kind) {
      case kGroup: {
        std::vector<GatewaySpec> gateways;
        for (const auto& [port, chosen] : d.ports) {
          if (!chosen) continue;
          std::string name = port;
          std::replace(name.begin(), name.end(), '.', '_');
          gateways.push_back({name, port});
        }
        const std::string parent = d.parent, name = d.name;
        const GroupSelection group = d.group;
        done = apply("group into module '" + joinPath(parent, name) + "'", [=](Scene& s) {
          return groupIntoModule(s, parent, group, name, gateways);
        });
        break;
      }
      case kRename: {
        const std::string name = d.name;
        done = apply("rename " + describe(e) + " to '" + name + "'", [e, name](Scene& s) { return rename(s, e, name); });
        break;
      }
      case kDelete:
        if (d.dependents.empty())
          done = apply("delete " + describe(e), [e](Scene& s) {
            removeElement(s, e);
            return EditNotes{};
          });
        else
          done = apply("delete " + describe(e) + " and " + std::to_string(d.dependents.size()) + " dependent(s)",
                       [e](Scene& s) {
                         removeWithDependents(s, e);
                         return EditNotes{};
                       });
        break;
      case kSaveModule: {
        const std::string file = d.file;
        done = apply("move module '" + own + "' to its own file", [own, file](Scene& s) {
          return saveModuleToFile(s, own, file);
        });
        break;
      }
      case kInsertModule: {
        const std::string file = d.file, name = d.name;
        done = apply("insert module from '" + file + "'", [own, file, name](Scene& s) {
          return insertModuleFromFile(s, own, file, name);
        });
        break;
      }
      case kAddLink: {
        Link link;
        link.name = d.name;
        if (!(d.mass > 0) || !std::isfinite(d.mass)) {
          d.error = "mass must be positive";
          break;
        }
        link.has_inertia = true;
        link.inertia = d.shape == 1 ? cylinderInertia(d.mass, d.size[0], d.size[1])
                                    : boxInertia(d.mass, Vec3(d.size[0], d.size[1], d.size[2]));
        if (const std::string problem = inertiaProblem(link.inertia); !problem.empty()) {
          d.error = problem;
          break;
        }
        if (d.shape == 2) {
          const Scene* s = doc_.scene();
          const Module* m = s ? findModule(*s, own) : nullptr;
          const fs::path dir = m && !m->source_path.empty() ? fs::path(m->source_path).parent_path()
                                                             : fs::path(doc_.path()).parent_path();
          MeshRef mesh;
          mesh.file = d.file;
          mesh.resolved = (dir / d.file).lexically_normal().string();
          std::error_code ec;
          if (d.file.empty() || !fs::is_regular_file(mesh.resolved, ec)) {
            d.error = "mesh file '" + d.file + "' not found (looked for '" + mesh.resolved + "')";
            break;
          }
          link.visuals = {mesh};  // its one visual, collided with too
        }
        done = apply("add link '" + joinPath(own, link.name) + "'", [own, link](Scene& s) {
          addLink(s, own, link);
          return EditNotes{"connect it with Add joint…"};
        });
        break;
      }
      case kAddPort: {
        Port port;
        port.name = d.name;
        port.pose = SE3::Translation(Vec3(d.xyz[0], d.xyz[1], d.xyz[2]));
        const std::string module = e.module, link = e.name;
        done = apply("add port '" + joinPath(module, link) + "." + port.name + "'", [module, link, port](Scene& s) {
          addPort(s, module, link, port);
          return EditNotes{};
        });
        break;
      }
      case kAddJoint: {
        Joint joint;
        joint.name = d.name;
        joint.type = kJointTypes[d.joint_type];
        joint.parent = d.parent_port;
        joint.child = d.child;
        joint.axis = Vec3(d.xyz[0], d.xyz[1], d.xyz[2]);
        const std::string module = e.kind == ElementKind::Module ? own : e.module;
        done = apply("add joint '" + joinPath(module, joint.name) + "'", [module, joint](Scene& s) {
          addJoint(s, module, joint);
          return EditNotes{};
        });
        break;
      }
      case kAddGear: {
        if (d.teeth <= 0 || !(d.gear_module > 0)) {
          d.error = "teeth and module must be positive";
          break;
        }
        GearSpec g;
        g.teeth = d.teeth;
        g.module = d.gear_module;
        const Vec3 axis(d.xyz[0], d.xyz[1], d.xyz[2]);
        if (!axis.allFinite()) {
          d.error = "the axis must be finite";
          break;
        }
        if (axis.norm() > 0) g.axis = axis.normalized();
        const std::string module = e.module, link = e.name;
        const bool check = doc_.compileErrors().empty();
        done = apply("make link '" + joinPath(module, link) + "' a gear of " + std::to_string(g.teeth) + " teeth",
                     [module, link, g, check](Scene& s) {
                       linkIn(s, module, link)->gear = g;
                       if (check) requireCompiles(s);
                       return EditNotes{};
                     });
        break;
      }
      case kAddMotor: {
        if (!(d.rotor_inertia >= 0) || !std::isfinite(d.rotor_inertia)) {
          d.error = "the rotor inertia must not be negative";
          break;
        }
        const std::string module = e.module, link = e.name, joint = d.motor_joint;
        const double inertia = d.rotor_inertia;
        const bool set_actuation = d.set_motor_actuation, check = doc_.compileErrors().empty();
        done = apply("make link '" + joinPath(module, link) + "' a motor rotor", [=](Scene& s) {
          linkIn(s, module, link)->motor = MotorSpec{inertia, std::nullopt};
          EditNotes notes;
          if (set_actuation && !joint.empty())
            for (Joint& j : findModule(s, module)->joints)
              if (j.name == joint && j.actuation != Actuation::Motor) {
                j.actuation = Actuation::Motor;
                notes.push_back("joint '" + joint + "' is now driven by the motor");
              }
          if (check) requireCompiles(s);
          return notes;
        });
        break;
      }
      case kAddMesh: {
        Mesh mesh;
        mesh.name = d.name;
        mesh.type = kMeshTypes[d.mesh_type];
        mesh.a = d.parent_port;
        mesh.b = d.child;
        const std::string module = own;
        const bool check = doc_.compileErrors().empty();
        done = apply("add gear mesh '" + joinPath(module, mesh.name) + "'", [module, mesh, check](Scene& s) {
          Module* m = findModule(s, module);
          if (!m) throw std::invalid_argument("module '" + module + "' is gone");
          if (mesh.name.empty()) throw std::invalid_argument("the mesh needs a name");
          for (const Mesh& x : m->meshes)
            if (x.name == mesh.name) throw std::invalid_argument("a gear mesh '" + mesh.name + "' exists already");
          m->meshes.push_back(mesh);
          if (check) requireCompiles(s);
          return EditNotes{};
        });
        break;
      }
      case kAddSpring: {
        Spring sp;
        sp.name = d.name;
        sp.type = d.spring_type == 0 ? SpringType::Linear : SpringType::Torsional;
        if (d.spring_type == 0) {
          sp.a = d.parent_port;
          sp.b = d.child;
        } else {
          sp.joint = d.file;
        }
        sp.stiffness = d.stiffness;
        sp.damping = d.damping;
        sp.rest = d.rest;
        sp.preload = d.preload;
        if (!(sp.stiffness >= 0) || !(sp.damping >= 0) || !std::isfinite(sp.stiffness + sp.damping + sp.rest + sp.preload)) {
          d.error = "stiffness and damping must not be negative (and every value finite)";
          break;
        }
        const std::string module = e.kind == ElementKind::Module ? own : e.module;
        const bool check = doc_.compileErrors().empty();
        done = apply("add spring '" + joinPath(module, sp.name) + "'", [module, sp, check](Scene& s) {
          Module* m = findModule(s, module);
          if (!m) throw std::invalid_argument("module '" + module + "' is gone");
          if (sp.name.empty()) throw std::invalid_argument("the spring needs a name");
          for (const Spring& x : m->springs)
            if (x.name == sp.name) throw std::invalid_argument("a spring '" + sp.name + "' exists already");
          m->springs.push_back(sp);
          if (check) requireCompiles(s);
          return EditNotes{};
        });
        break;
      }
      default: break;
    }
    if (done) {
      d.kind = kNone;
      ImGui::CloseCurrentPopup();
    }
  }
  ImGui::EndPopup();
}

}  // namespace rs::app::editor
