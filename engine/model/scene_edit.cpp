// Structural edits of a Scene (see scene_edit.hpp): the helpers they share (declared in
// scene_edit_detail.hpp), rename, dependents and removal, adding links, ports, joints, and the
// primitive inertias. Group, ungroup and the module-file edits are in scene_edit_group.cpp.
//
// [SECTION] helpers: modules by path, names, references in a module's scope, validation
// [SECTION] rename
// [SECTION] dependents and removal
// [SECTION] adding links, ports, joints
#include "engine/model/scene_edit.hpp"

#include "engine/model/motion_io.hpp"
#include "engine/model/scene_edit_detail.hpp"
#include "engine/model/scene_io.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>

namespace rs {

namespace fs = std::filesystem;

// ----------------------------------------------------------------------------------------
// [SECTION] helpers: modules by path, names, references in a module's scope, validation
// ----------------------------------------------------------------------------------------

bool ElementRef::operator<(const ElementRef& o) const {
  return std::tie(kind, module, name, port) < std::tie(o.kind, o.module, o.name, o.port);
}

namespace scene_edit_detail {

[[noreturn]] void refuse(const std::string& message) { throw std::invalid_argument(message); }

/// Calls `fn` on every reference written in module m's scope (see the header comment).
void forEachRef(Module& m, const std::function<void(std::string& ref, const RefSite& site)>& fn) {
  auto visit = [&](std::string& ref, ElementKind kind, const std::string& name, const char* field) {
    if (!ref.empty()) fn(ref, RefSite{kind, name, field});
  };
  for (Link& l : m.links) visit(l.host, ElementKind::Link, l.name, "host");
  for (Joint& j : m.joints) {
    visit(j.parent, ElementKind::Joint, j.name, "parent");
    visit(j.child, ElementKind::Joint, j.name, "child");
    visit(j.host, ElementKind::Joint, j.name, "host");
  }
  for (Mesh& me : m.meshes) {
    visit(me.a, ElementKind::Mesh, me.name, "gear a");
    visit(me.b, ElementKind::Mesh, me.name, "gear b");
  }
  for (Spring& sp : m.springs) {
    if (sp.type != SpringType::Torsional) {
      visit(sp.a, ElementKind::Spring, sp.name, "end a");
      visit(sp.b, ElementKind::Spring, sp.name, "end b");
    }
    visit(sp.host, ElementKind::Spring, sp.name, "host");
  }
  for (std::size_t i = 0; i < m.allowed_contacts.size(); ++i) {
    visit(m.allowed_contacts[i].a, ElementKind::Contact, std::to_string(i), "a");
    visit(m.allowed_contacts[i].b, ElementKind::Contact, std::to_string(i), "b");
  }
  for (Gateway& g : m.gateways) visit(g.port, ElementKind::Gateway, g.name, "port");
  for (Module& sub : m.modules) visit(sub.host, ElementKind::Module, sub.name, "host");
}

/// "joint 'j4' parent 'L3'": a reference as messages name it.
std::string siteText(const std::string& module, const RefSite& site, const std::string& ref, const Module* m) {
  std::string who;
  if (site.kind == ElementKind::Contact && m) {
    const AllowedContact& c = m->allowed_contacts[std::stoul(site.name)];
    who = "allowed contact '" + c.a + "' – '" + c.b + "'";
  } else {
    who = describe({site.kind, module, site.name, ""});
  }
  return who + " " + site.field + " '" + ref + "'";
}

/// Whether a module has a link or a sub-module of this name (they share the namespace of heads).
bool headTaken(const Module& m, const std::string& name) {
  return std::any_of(m.links.begin(), m.links.end(), [&](const Link& l) { return l.name == name; }) ||
         std::any_of(m.modules.begin(), m.modules.end(), [&](const Module& s) { return s.name == name; });
}

std::string quoted(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out;
}

namespace {

/// The messages of what flattening `scene` reports (empty when it flattens).
std::vector<std::string> problems(const Scene& scene) {
  try {
    flatten(scene);
    return {};
  } catch (const SceneError& e) {
    std::vector<std::string> out;
    for (const Diagnostic& d : e.diagnostics()) out.push_back(d.element.empty() ? d.message : d.element + ": " + d.message);
    return out;
  }
}

}  // namespace

/// Throws when `after` has a problem `before` did not have (the edit would break the scene).
void checkNoNewProblem(const Scene& before, const Scene& after, const std::string& what) {
  const std::vector<std::string> after_problems = problems(after);
  if (after_problems.empty()) return;
  const std::vector<std::string> before_problems = problems(before);
  std::string fresh;
  for (const std::string& p : after_problems)
    if (std::find(before_problems.begin(), before_problems.end(), p) == before_problems.end())
      fresh += (fresh.empty() ? "" : "; ") + p;
  if (!fresh.empty()) refuse(what + " would break the scene: " + fresh);
}

Module& requireModule(Scene& scene, const std::string& path) {
  Module* m = moduleAt(scene, path);
  if (!m) refuse("there is no module '" + path + "'");
  return *m;
}

/// The directory of the file a module is written in ("" when unknown): an included module's
/// own file, an inline module's including file, the scene's for the top.
fs::path directoryOf(const Scene& scene, const std::string& path) {
  // Walk down from the top: the last module on the way that came from a file decides.
  fs::path file = scene.top.source_path.empty() ? fs::path(scene.path) : fs::path(scene.top.source_path);
  const Module* m = &scene.top;
  std::string rest = path;
  while (!rest.empty()) {
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    rest = slash == std::string::npos ? "" : rest.substr(slash + 1);
    const Module* next = nullptr;
    for (const Module& s : m->modules)
      if (s.name == name) next = &s;
    if (!next) break;
    m = next;
    if (!m->file.empty()) file = m->source_path.empty() ? file.parent_path() / m->file : fs::path(m->source_path);
  }
  return file.parent_path();
}

/// A name not in `taken`: `base`, else `base_2`, `base_3`, ...
std::string freeName(const std::string& base, const std::set<std::string>& taken) {
  if (!taken.count(base)) return base;
  for (int i = 2;; ++i)
    if (!taken.count(base + "_" + std::to_string(i))) return base + "_" + std::to_string(i);
}

namespace {

/// The new full name of joint `name` after `changes`, or nullopt when it keeps its name.
std::optional<std::string> changedJointName(const std::string& name, const std::vector<JointNameChange>& changes) {
  for (const JointNameChange& c : changes) {
    if (c.module) {
      if (name.rfind(c.from + "/", 0) == 0) return c.to + name.substr(c.from.size());
    } else if (name == c.from || name.rfind(c.from + "~", 0) == 0) {
      return c.to + name.substr(c.from.size());
    }
  }
  return std::nullopt;
}

}  // namespace

/// Renames the changed joints in every motion file of the scene that names one: sets its
/// edited_text (from the edited text when an earlier edit set it), saved with the scene, or
/// unsets it when the text is back to the file's. The notes say which files change; a file
/// that cannot be read is said and left alone; a name the file cannot hold refuses the edit
/// (`what`).
void renameJointsInMotions(Scene& s, const std::vector<JointNameChange>& changes, EditNotes& notes,
                           const std::string& what) {
  for (Scene::NamedMotion& m : s.motions) {
    const bool csv = isMotionCsv(m.resolved);
    std::string text;
    std::vector<MotionJointName> names;
    try {
      text = sceneMotionText(m);
      names = motionJointNames(text, csv, m.resolved);
    } catch (const SceneError& e) {
      notes.push_back("motion '" + m.name + "' ('" + m.file + "') cannot be read, so joint names are not renamed in it: " +
                      e.diagnostics().front().str());
      continue;
    }
    std::map<std::string, std::string> renames;
    for (const MotionJointName& n : names)
      if (auto to = changedJointName(n.name, changes); to && *to != n.name) renames[n.name] = *to;
    if (renames.empty()) continue;
    std::string renamed;
    try {
      renamed = renameJointsInMotionText(text, csv, renames, m.resolved);
    } catch (const SceneError& e) {
      refuse(what + " would leave motion '" + m.name + "' naming the old joint: " + e.diagnostics().front().str());
    }
    // Back to what the file says (an edit undone by its inverse): nothing to write.
    Scene::NamedMotion on_disk = m;
    on_disk.edited_text.reset();
    try {
      if (renamed == sceneMotionText(on_disk)) {
        m.edited_text.reset();
        continue;
      }
    } catch (const SceneError&) {
      // the file is gone: the new text is written on save
    }
    m.edited_text = std::move(renamed);
    std::string list;
    for (const auto& [from, to] : renames) list += (list.empty() ? "'" : ", '") + from + "' → '" + to + "'";
    notes.push_back("motion file '" + m.file + "' (motion '" + m.name + "') names " + list +
                    "; it is rewritten when the scene is saved");
  }
}

}  // namespace scene_edit_detail

using namespace scene_edit_detail;

std::string describe(const ElementRef& e) {
  const std::string full = prefixOf(e.module) + e.name;
  switch (e.kind) {
    case ElementKind::Link: return "link '" + full + "'";
    case ElementKind::Port: return "port '" + full + "." + e.port + "'";
    case ElementKind::Joint: return "joint '" + full + "'";
    case ElementKind::Mesh: return "mesh '" + full + "'";
    case ElementKind::Spring: return "spring '" + full + "'";
    case ElementKind::Gateway: return "gateway '" + moduleName(e.module) + "." + e.name + "'";
    case ElementKind::Module: return "module '" + full + "'";
    case ElementKind::Contact: return "allowed contact " + e.name + " of module '" + moduleName(e.module) + "'";
  }
  return full;
}

Module* moduleAt(Scene& scene, const std::string& path) {
  return const_cast<Module*>(moduleAt(static_cast<const Scene&>(scene), path));
}

const Module* moduleAt(const Scene& scene, const std::string& path) {
  const Module* m = &scene.top;
  std::string rest = path;
  while (!rest.empty()) {
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    rest = slash == std::string::npos ? "" : rest.substr(slash + 1);
    const Module* next = nullptr;
    for (const Module& s : m->modules)
      if (s.name == name) next = &s;
    if (!next) return nullptr;
    m = next;
  }
  return m;
}

RigidInertia boxInertia(double mass, const Vec3& size) {
  RigidInertia r;
  r.mass = mass;
  const double x2 = size.x() * size.x(), y2 = size.y() * size.y(), z2 = size.z() * size.z();
  r.I_com = (Vec3(y2 + z2, x2 + z2, x2 + y2) * (mass / 12.0)).asDiagonal();
  return r;
}

RigidInertia cylinderInertia(double mass, double radius, double length) {
  RigidInertia r;
  r.mass = mass;
  const double across = mass * (3 * radius * radius + length * length) / 12.0;
  r.I_com = Vec3(across, across, 0.5 * mass * radius * radius).asDiagonal();
  return r;
}

// ----------------------------------------------------------------------------------------
// [SECTION] rename
// ----------------------------------------------------------------------------------------

EditNotes rename(Scene& scene, const ElementRef& e, const std::string& new_name) {
  if (!validName(new_name)) refuse("name '" + new_name + "' must be non-empty without '.' or '/'");
  Scene s = scene;
  EditNotes notes;
  const std::string what = "renaming " + describe(e) + " to '" + new_name + "'";
  if (e.kind == ElementKind::Module) {
    Module& P = requireModule(s, e.module);
    Module* m = findNamed(P.modules, e.name);
    if (!m) refuse("there is no " + describe(e));
    if (new_name != e.name && headTaken(P, new_name))
      refuse("'" + new_name + "' is already a link or a module of module '" + moduleName(e.module) + "'");
    m->name = new_name;
    forEachRef(P, [&](std::string& ref, const RefSite&) {
      if (headOf(ref) == e.name) ref = new_name + "." + tailOf(ref);
    });
    notes.push_back("the full names of its elements change ('" + joinPath(e.module, e.name) + "/…' → '" +
                    joinPath(e.module, new_name) + "/…')");
    renameJointsInMotions(s, {{joinPath(e.module, e.name), joinPath(e.module, new_name), true}}, notes, what);
  } else if (e.kind == ElementKind::Gateway) {
    if (e.module.empty()) {
      Module& M = s.top;
      Gateway* g = findNamed(M.gateways, e.name);
      if (!g) refuse("there is no " + describe(e));
      if (hasNamed(M.gateways, new_name) && new_name != e.name) refuse("gateway '" + new_name + "' exists already");
      g->name = new_name;
    } else {
      Module& M = requireModule(s, e.module);
      Gateway* g = findNamed(M.gateways, e.name);
      if (!g) refuse("there is no " + describe(e));
      if (hasNamed(M.gateways, new_name) && new_name != e.name) refuse("gateway '" + new_name + "' exists already");
      g->name = new_name;
      const std::string sub = leafOf(e.module);
      forEachRef(requireModule(s, parentOf(e.module)), [&](std::string& ref, const RefSite&) {
        if (ref == sub + "." + e.name) ref = sub + "." + new_name;
      });
    }
  } else {
    Module& M = requireModule(s, e.module);
    switch (e.kind) {
      case ElementKind::Link: {
        Link* l = findNamed(M.links, e.name);
        if (!l) refuse("there is no " + describe(e));
        if (new_name != e.name && headTaken(M, new_name))
          refuse("'" + new_name + "' is already a link or a module of module '" + moduleName(e.module) + "'");
        l->name = new_name;
        forEachRef(M, [&](std::string& ref, const RefSite&) {
          if (headOf(ref) == e.name) ref = new_name + (ref.find('.') == std::string::npos ? "" : "." + tailOf(ref));
        });
        if (e.module.empty() && s.ground == e.name) s.ground = new_name;
        break;
      }
      case ElementKind::Port: {
        Link* l = findNamed(M.links, e.name);
        if (!l) refuse("there is no link '" + joinPath(e.module, e.name) + "'");
        Port* p = findNamed(l->ports, e.port);
        if (!p) refuse("there is no " + describe(e));
        if (new_name != e.port && hasNamed(l->ports, new_name))
          refuse("link '" + joinPath(e.module, e.name) + "' has a port '" + new_name + "' already");
        p->name = new_name;
        forEachRef(M, [&](std::string& ref, const RefSite&) {
          if (ref == e.name + "." + e.port) ref = e.name + "." + new_name;
        });
        break;
      }
      case ElementKind::Joint: {
        Joint* j = findNamed(M.joints, e.name);
        if (!j) refuse("there is no " + describe(e));
        if (new_name != e.name && hasNamed(M.joints, new_name))
          refuse("joint '" + new_name + "' exists already in module '" + moduleName(e.module) + "'");
        j->name = new_name;
        for (Spring& sp : M.springs)
          if (sp.type == SpringType::Torsional && sp.joint == e.name) sp.joint = new_name;
        renameJointsInMotions(s, {{joinPath(e.module, e.name), joinPath(e.module, new_name), false}}, notes, what);
        break;
      }
      case ElementKind::Mesh: {
        Mesh* m = findNamed(M.meshes, e.name);
        if (!m) refuse("there is no " + describe(e));
        if (new_name != e.name && hasNamed(M.meshes, new_name)) refuse("mesh '" + new_name + "' exists already");
        m->name = new_name;
        break;
      }
      case ElementKind::Spring: {
        Spring* sp = findNamed(M.springs, e.name);
        if (!sp) refuse("there is no " + describe(e));
        if (new_name != e.name && hasNamed(M.springs, new_name)) refuse("spring '" + new_name + "' exists already");
        sp->name = new_name;
        break;
      }
      default: refuse(describe(e) + " cannot be renamed");
    }
  }
  checkNoNewProblem(scene, s, what);
  scene = std::move(s);
  return notes;
}

// ----------------------------------------------------------------------------------------
// [SECTION] dependents and removal
// ----------------------------------------------------------------------------------------

namespace {

/// Whether `ref`, written in a module, names the element (a link, one of its ports, a
/// sub-module or one of its gateways) `head`.`tail` ("" tail: the element as a whole).
bool refNames(const std::string& ref, const std::string& head, const std::string& tail) {
  if (headOf(ref) != head) return false;
  return tail.empty() || tailOf(ref) == tail;
}

/// The direct dependents of one element (not through gateways).
std::vector<ElementRef> directDependents(Scene& s, const ElementRef& e) {
  std::vector<ElementRef> out;
  auto collect = [&](Module& scope, const std::string& scope_path, const std::string& head, const std::string& tail,
                     const std::string& self) {
    forEachRef(scope, [&](std::string& ref, const RefSite& site) {
      if (!refNames(ref, head, tail)) return;
      if (site.kind == ElementKind::Link && site.name == self) return;
      ElementRef d{site.kind, scope_path, site.name, ""};
      if (std::find(out.begin(), out.end(), d) == out.end()) out.push_back(d);
    });
  };
  switch (e.kind) {
    case ElementKind::Link: collect(requireModule(s, e.module), e.module, e.name, "", e.name); break;
    case ElementKind::Port: collect(requireModule(s, e.module), e.module, e.name, e.port, ""); break;
    case ElementKind::Module: collect(requireModule(s, e.module), e.module, e.name, "", ""); break;
    case ElementKind::Gateway:
      if (!e.module.empty())
        collect(requireModule(s, parentOf(e.module)), parentOf(e.module), leafOf(e.module), e.name, "");
      break;
    case ElementKind::Joint:
      for (const Spring& sp : requireModule(s, e.module).springs)
        if (sp.type == SpringType::Torsional && sp.joint == e.name)
          out.push_back({ElementKind::Spring, e.module, sp.name, ""});
      break;
    default: break;
  }
  // A contact site names its index; a gateway of a module depends through the module's parent.
  return out;
}

void requireElement(const Scene& scene, const ElementRef& e) {
  const Module* M = moduleAt(scene, e.module);
  if (!M) refuse("there is no module '" + e.module + "'");
  bool ok = false;
  switch (e.kind) {
    case ElementKind::Link: ok = hasNamed(M->links, e.name); break;
    case ElementKind::Port:
      for (const Link& l : M->links)
        if (l.name == e.name) ok = hasNamed(l.ports, e.port);
      break;
    case ElementKind::Joint: ok = hasNamed(M->joints, e.name); break;
    case ElementKind::Mesh: ok = hasNamed(M->meshes, e.name); break;
    case ElementKind::Spring: ok = hasNamed(M->springs, e.name); break;
    case ElementKind::Gateway: ok = hasNamed(M->gateways, e.name); break;
    case ElementKind::Module: ok = hasNamed(M->modules, e.name); break;
    case ElementKind::Contact: ok = e.name.find_first_not_of("0123456789") == std::string::npos && !e.name.empty() &&
                                    std::stoul(e.name) < M->allowed_contacts.size();
      break;
  }
  if (!ok) refuse("there is no " + describe(e));
}

}  // namespace

std::vector<ElementRef> dependentsOf(const Scene& scene, const ElementRef& element) {
  requireElement(scene, element);
  Scene s = scene;  // forEachRef visits mutable references; nothing is changed
  std::vector<ElementRef> out;
  std::vector<ElementRef> todo{element};
  std::set<ElementRef> seen{element};
  while (!todo.empty()) {
    const ElementRef e = todo.back();
    todo.pop_back();
    for (const ElementRef& d : directDependents(s, e)) {
      if (!seen.insert(d).second) continue;
      out.push_back(d);
      todo.push_back(d);  // a gateway (or a joint with a torsional spring) has dependents of its own
    }
  }
  return out;
}

void removeElement(Scene& scene, const ElementRef& element) {
  const std::vector<ElementRef> deps = dependentsOf(scene, element);
  if (!deps.empty()) {
    std::string list;
    for (const ElementRef& d : deps) list += (list.empty() ? "" : ", ") + describe(d);
    refuse(describe(element) + " is used by " + list + ": remove them first, or remove it with its dependents");
  }
  removeWithDependents(scene, element);
}

std::vector<ElementRef> removeWithDependents(Scene& scene, const ElementRef& element) {
  if (element.kind == ElementKind::Link && element.module.empty() && element.name == scene.ground)
    refuse("link '" + element.name + "' is the ground of the scene: it cannot be removed");
  const std::vector<ElementRef> deps = dependentsOf(scene, element);
  for (const ElementRef& d : deps)
    if (d.kind == ElementKind::Link && d.module.empty() && d.name == scene.ground)
      refuse("removing " + describe(element) + " would remove the ground link '" + scene.ground + "'");
  Scene s = scene;
  std::vector<ElementRef> all = deps;
  all.push_back(element);
  // Removed all at once per module (contacts are named by their index).
  std::map<std::string, std::vector<ElementRef>> by_module;
  for (const ElementRef& e : all) by_module[e.module].push_back(e);
  for (auto& [path, module_elems] : by_module) {
    Module& M = requireModule(s, path);
    const std::vector<ElementRef>& elems = module_elems;  // a plain name: lambdas may not capture a structured binding before C++20's P1091 (clang 14)
    auto gone = [&](ElementKind kind, const std::string& name) {
      return std::any_of(elems.begin(), elems.end(), [&](const ElementRef& e) { return e.kind == kind && e.name == name; });
    };
    std::erase_if(M.links, [&](const Link& l) { return gone(ElementKind::Link, l.name); });
    for (Link& l : M.links)
      std::erase_if(l.ports, [&](const Port& p) {
        return std::any_of(elems.begin(), elems.end(), [&](const ElementRef& e) {
          return e.kind == ElementKind::Port && e.name == l.name && e.port == p.name;
        });
      });
    std::erase_if(M.joints, [&](const Joint& j) { return gone(ElementKind::Joint, j.name); });
    std::erase_if(M.meshes, [&](const Mesh& m) { return gone(ElementKind::Mesh, m.name); });
    std::erase_if(M.springs, [&](const Spring& sp) { return gone(ElementKind::Spring, sp.name); });
    std::erase_if(M.gateways, [&](const Gateway& g) { return gone(ElementKind::Gateway, g.name); });
    std::erase_if(M.modules, [&](const Module& m) { return gone(ElementKind::Module, m.name); });
    std::vector<AllowedContact> keep;
    for (std::size_t i = 0; i < M.allowed_contacts.size(); ++i)
      if (!gone(ElementKind::Contact, std::to_string(i))) keep.push_back(M.allowed_contacts[i]);
    M.allowed_contacts = std::move(keep);
  }
  // A link that named a removed link as its host is removed with it (it is a dependent);
  // a transmission element whose host is gone would not flatten.
  checkNoNewProblem(scene, s, "removing " + describe(element));
  scene = std::move(s);
  return deps;
}

// ----------------------------------------------------------------------------------------
// [SECTION] adding links, ports, joints
// ----------------------------------------------------------------------------------------

void addLink(Scene& scene, const std::string& module, const Link& link) {
  Scene s = scene;
  Module& M = requireModule(s, module);
  if (!validName(link.name)) refuse("link name '" + link.name + "' must be non-empty without '.' or '/'");
  if (headTaken(M, link.name))
    refuse("'" + link.name + "' is already a link or a module of module '" + moduleName(module) + "'");
  M.links.push_back(link);
  checkNoNewProblem(scene, s, "adding link '" + joinPath(module, link.name) + "'");
  scene = std::move(s);
}

void addPort(Scene& scene, const std::string& module, const std::string& link, const Port& port) {
  Scene s = scene;
  Module& M = requireModule(s, module);
  Link* l = findNamed(M.links, link);
  if (!l) refuse("there is no link '" + joinPath(module, link) + "'");
  if (!validName(port.name)) refuse("port name '" + port.name + "' must be non-empty without '.' or '/'");
  if (hasNamed(l->ports, port.name)) refuse("link '" + joinPath(module, link) + "' has a port '" + port.name + "' already");
  l->ports.push_back(port);
  checkNoNewProblem(scene, s, "adding port '" + joinPath(module, link) + "." + port.name + "'");
  scene = std::move(s);
}

void addJoint(Scene& scene, const std::string& module, const Joint& joint) {
  Scene s = scene;
  Module& M = requireModule(s, module);
  if (!validName(joint.name)) refuse("joint name '" + joint.name + "' must be non-empty without '.' or '/'");
  if (hasNamed(M.joints, joint.name))
    refuse("joint '" + joint.name + "' exists already in module '" + moduleName(module) + "'");
  M.joints.push_back(joint);
  checkNoNewProblem(scene, s, "adding joint '" + joinPath(module, joint.name) + "'");
  scene = std::move(s);
}

}  // namespace rs
