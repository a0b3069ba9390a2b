// Structural editing from the assembly tree (see structure_actions.hpp): the read-only state of
// modules included from files, the multi-selection, the context menu of every tree node and the
// opening of its dialogs (drawn and applied in structure_dialogs.cpp).
//
// [SECTION] helpers
// [SECTION] tree nodes: selection and context menu
#include "app/editor/structure_actions.hpp"

#include "app/editor/structure_dialog_state.hpp"

#include <imgui.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

namespace rs::app::editor {

// ----------------------------------------------------------------------------------------
// [SECTION] helpers
// ----------------------------------------------------------------------------------------

using namespace structure;

namespace {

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

/// The joint of module m whose child is the link (its body or one of its ports), "" when none.
std::string jointTurning(const Module& m, const std::string& link) {
  for (const Joint& j : m.joints)
    if (j.child == link || j.child.rfind(link + ".", 0) == 0) return j.name;
  return "";
}
}  // namespace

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

}  // namespace rs::app::editor
