// Structural edits of a Scene (see scene_edit.hpp).
//
// [SECTION] helpers: modules by path, names, references in a module's scope, validation
// [SECTION] group and ungroup
// [SECTION] module files
// [SECTION] rename
// [SECTION] dependents and removal
// [SECTION] adding links, ports, joints
#include "engine/model/scene_edit.hpp"

#include "engine/model/motion_io.hpp"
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

namespace {

std::string prefixOf(const std::string& path) { return path.empty() ? "" : path + "/"; }

std::string joinPath(const std::string& parent, const std::string& name) { return prefixOf(parent) + name; }

std::string parentOf(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

std::string leafOf(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string moduleName(const std::string& path) { return path.empty() ? std::string("top") : path; }

bool validName(const std::string& name) {
  return !name.empty() && name.find('.') == std::string::npos && name.find('/') == std::string::npos;
}

[[noreturn]] void refuse(const std::string& message) { throw std::invalid_argument(message); }

/// "link", "link.port" or "sub.gateway": the part before the first '.'.
std::string headOf(const std::string& ref) { return ref.substr(0, ref.find('.')); }
/// The part after the first '.' ("" when none).
std::string tailOf(const std::string& ref) {
  const auto dot = ref.find('.');
  return dot == std::string::npos ? "" : ref.substr(dot + 1);
}

/// Who wrote a reference, in its module: the element and the field.
struct RefSite {
  ElementKind kind;
  std::string name;  // the element's name (a contact: its index)
  const char* field;
};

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

template <typename T>
bool hasNamed(const std::vector<T>& v, const std::string& name) {
  return std::any_of(v.begin(), v.end(), [&](const T& e) { return e.name == name; });
}

template <typename T>
T* findNamed(std::vector<T>& v, const std::string& name) {
  for (T& e : v)
    if (e.name == name) return &e;
  return nullptr;
}

std::string quoted(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out;
}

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

/// How an edit changes full joint names: one joint renamed (its library expansions "name~x"
/// with it), or a module moved or renamed (every name under "from/").
struct JointNameChange {
  std::string from, to;
  bool module = false;
};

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

}  // namespace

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
// [SECTION] group and ungroup
// ----------------------------------------------------------------------------------------

EditNotes groupIntoModule(Scene& scene, const std::string& parent, const GroupSelection& sel,
                          const std::string& name, const std::vector<GatewaySpec>& gateways) {
  Scene s = scene;
  Module& P = requireModule(s, parent);
  const std::string where = "module '" + moduleName(parent) + "'";
  const std::string new_path = joinPath(parent, name);
  if (!validName(name)) refuse("module name '" + name + "' must be non-empty without '.' or '/'");
  if (headTaken(P, name)) refuse("'" + name + "' is already a link or a module of " + where);

  const std::set<std::string> links(sel.links.begin(), sel.links.end()), joints(sel.joints.begin(), sel.joints.end()),
      meshes(sel.meshes.begin(), sel.meshes.end()), springs(sel.springs.begin(), sel.springs.end()),
      subs(sel.modules.begin(), sel.modules.end());
  if (links.empty() && joints.empty() && meshes.empty() && springs.empty() && subs.empty())
    refuse("nothing to group: select links, joints, meshes, springs or modules of " + where);
  for (const std::string& n : links)
    if (!hasNamed(P.links, n)) refuse("link '" + n + "' is not a link of " + where);
  for (const std::string& n : joints)
    if (!hasNamed(P.joints, n)) refuse("joint '" + n + "' is not a joint of " + where);
  for (const std::string& n : meshes)
    if (!hasNamed(P.meshes, n)) refuse("mesh '" + n + "' is not a mesh of " + where);
  for (const std::string& n : springs)
    if (!hasNamed(P.springs, n)) refuse("spring '" + n + "' is not a spring of " + where);
  for (const std::string& n : subs)
    if (!hasNamed(P.modules, n)) refuse("module '" + n + "' is not a sub-module of " + where);
  if (parent.empty() && links.count(s.ground))
    refuse("link '" + s.ground + "' is the ground: it stays in the top module");

  auto inner = [&](const std::string& ref) { return links.count(headOf(ref)) || subs.count(headOf(ref)); };
  // Allowed contacts between two grouped bodies move with them.
  std::set<std::size_t> contacts;
  for (std::size_t i = 0; i < P.allowed_contacts.size(); ++i)
    if (inner(P.allowed_contacts[i].a) && inner(P.allowed_contacts[i].b)) contacts.insert(i);
  auto grouped = [&](const RefSite& site) {
    switch (site.kind) {
      case ElementKind::Link: return links.count(site.name) > 0;
      case ElementKind::Joint: return joints.count(site.name) > 0;
      case ElementKind::Mesh: return meshes.count(site.name) > 0;
      case ElementKind::Spring: return springs.count(site.name) > 0;
      case ElementKind::Module: return subs.count(site.name) > 0;
      case ElementKind::Contact: return contacts.count(std::stoul(site.name)) > 0;
      default: return false;
    }
  };

  // Gateways: unique valid names, ports inside the group.
  std::set<std::string> gateway_names;
  for (const GatewaySpec& g : gateways) {
    if (!validName(g.name)) refuse("gateway name '" + g.name + "' must be non-empty without '.' or '/'");
    if (!gateway_names.insert(g.name).second) refuse("gateway name '" + g.name + "' is given twice");
    if (!inner(g.port)) refuse("gateway '" + g.name + "' port '" + g.port + "' is not a port of the group");
  }

  // Torsional springs act on a joint of their own module.
  for (const Spring& sp : P.springs) {
    if (sp.type != SpringType::Torsional) continue;
    if (springs.count(sp.name) && !joints.count(sp.joint))
      refuse("spring '" + sp.name + "' is grouped but acts on joint '" + sp.joint + "', which stays outside: group it too");
    if (!springs.count(sp.name) && joints.count(sp.joint))
      refuse("spring '" + sp.name + "' stays outside but acts on joint '" + sp.joint + "' of the group: group it too");
  }

  // Outside references to the group go through its gateways; grouped ones stay inside, except
  // hosts, which become the module's default host.
  std::vector<std::string> errors;
  std::map<std::string, std::string> gateway_joint;  // gateway -> the outside joint connecting it
  std::set<std::string> outside_hosts;
  std::vector<std::string*> hosts_to_clear;
  forEachRef(P, [&](std::string& ref, const RefSite& site) {
    const bool in = grouped(site);
    if (!in && inner(ref)) {
      const GatewaySpec* use = nullptr;
      for (const GatewaySpec& g : gateways) {
        if (g.port != ref) continue;
        if (site.kind == ElementKind::Joint && site.field != std::string("host")) {
          auto it = gateway_joint.find(g.name);
          if (it != gateway_joint.end() && it->second != site.name) continue;  // connected once
          gateway_joint[g.name] = site.name;
        }
        use = &g;
        break;
      }
      if (!use) {
        const bool taken = std::any_of(gateways.begin(), gateways.end(), [&](const GatewaySpec& g) { return g.port == ref; });
        errors.push_back(siteText(parent, site, ref, &P) + " names port '" + ref + "' inside the group, " +
                         (taken ? "whose gateway another outside joint already connects (a gateway is connected "
                                  "once: choose the port as a second gateway)"
                                : "which is not a gateway: choose it as a gateway"));
        return;
      }
      ref = name + "." + use->name;
    } else if (in && !inner(ref)) {
      if (site.field == std::string("host")) {
        outside_hosts.insert(ref);
        hosts_to_clear.push_back(&ref);
      } else {
        errors.push_back(siteText(parent, site, ref, &P) + " names '" + ref +
                         "', which stays outside the group: group it too, or leave " +
                         (site.kind == ElementKind::Joint ? "the joint" : "the element") + " outside");
      }
    }
  });
  if (outside_hosts.size() > 1)
    errors.push_back("grouped transmission elements name different hosts outside the group (" +
                     quoted({outside_hosts.begin(), outside_hosts.end()}) +
                     "); a module has one default host: group the hosts too");
  if (!errors.empty()) {
    std::string msg;
    for (const std::string& e : errors) msg += (msg.empty() ? "" : "\n") + e;
    refuse(msg);
  }
  // Grouped elements that name no host take one from around them; a default host of the new
  // module would take its place, so both cannot be.
  if (!outside_hosts.empty()) {
    std::vector<std::string> relying;
    for (const Link& l : P.links)
      if (links.count(l.name) && l.role == Role::Transmission && l.host.empty()) relying.push_back("link '" + l.name + "'");
    for (const Joint& j : P.joints)
      if (joints.count(j.name) && j.role == Role::Transmission && j.host.empty()) relying.push_back("joint '" + j.name + "'");
    for (const Module& m : P.modules)
      if (subs.count(m.name) && m.host.empty()) relying.push_back("module '" + m.name + "'");
    if (!relying.empty())
      refuse("grouped transmission elements name host '" + *outside_hosts.begin() + "' outside the group while " +
             relying.front() + " takes its host from around it; give it its host explicitly first");
  }
  EditNotes notes;
  Module g;
  g.name = name;
  g.source_path = P.source_path;
  g.mark = P.mark;
  if (!outside_hosts.empty()) {
    g.host = *outside_hosts.begin();
    for (std::string* h : hosts_to_clear) h->clear();
    notes.push_back("module '" + new_path + "' has default host '" + g.host +
                    "': the grouped transmission elements named it");
  }
  for (const GatewaySpec& spec : gateways) g.gateways.push_back({spec.name, spec.port, {}});

  auto take = [](auto& from, auto& to, const std::set<std::string>& names) {
    auto it = std::stable_partition(from.begin(), from.end(), [&](const auto& e) { return !names.count(e.name); });
    std::move(it, from.end(), std::back_inserter(to));
    from.erase(it, from.end());
  };
  take(P.links, g.links, links);
  take(P.joints, g.joints, joints);
  take(P.meshes, g.meshes, meshes);
  take(P.springs, g.springs, springs);
  take(P.modules, g.modules, subs);
  std::vector<AllowedContact> keep;
  for (std::size_t i = 0; i < P.allowed_contacts.size(); ++i)
    (contacts.count(i) ? g.allowed_contacts : keep).push_back(P.allowed_contacts[i]);
  P.allowed_contacts = std::move(keep);
  P.modules.push_back(std::move(g));

  // The grouped joints and the joints of the grouped modules now have full names under new_path.
  std::vector<JointNameChange> moved;
  for (const std::string& j : joints) moved.push_back({joinPath(parent, j), joinPath(new_path, j), false});
  for (const std::string& m : subs) moved.push_back({joinPath(parent, m), joinPath(new_path, m), true});
  renameJointsInMotions(s, moved, notes, "grouping into module '" + new_path + "'");

  checkNoNewProblem(scene, s, "grouping into module '" + new_path + "'");
  scene = std::move(s);
  return notes;
}

EditNotes ungroup(Scene& scene, const std::string& path) {
  if (path.empty()) refuse("the top module cannot be ungrouped");
  Scene s = scene;
  const std::string parent = parentOf(path), sub_name = leafOf(path);
  Module& P = requireModule(s, parent);
  Module* found = findNamed(P.modules, sub_name);
  if (!found) refuse("there is no module '" + path + "'");
  Module S = std::move(*found);
  P.modules.erase(P.modules.begin() + (found - P.modules.data()));
  EditNotes notes;
  const std::string where = "module '" + moduleName(parent) + "'";

  // Names taken in the parent: heads (links, sub-modules), joints, meshes, springs.
  std::set<std::string> heads, joint_names, mesh_names, spring_names;
  for (const Link& l : P.links) heads.insert(l.name);
  for (const Module& m : P.modules) heads.insert(m.name);
  for (const Joint& j : P.joints) joint_names.insert(j.name);
  for (const Mesh& m : P.meshes) mesh_names.insert(m.name);
  for (const Spring& sp : P.springs) spring_names.insert(sp.name);
  std::map<std::string, std::string> head_map, joint_map;
  auto place = [&](std::string& n, std::set<std::string>& taken, const char* kind,
                   std::map<std::string, std::string>* map) {
    if (taken.count(n)) {
      const std::string fresh = freeName(sub_name + "_" + n, taken);
      notes.push_back(std::string(kind) + " '" + path + "/" + n + "' is now '" + prefixOf(parent) + fresh + "' ('" + n +
                      "' is taken in " + where + ")");
      if (map) (*map)[n] = fresh;
      n = fresh;
    }
    taken.insert(n);
  };
  // Its joints and its sub-modules' joints move from under `path` to the parent.
  std::vector<JointNameChange> moved;
  for (Link& l : S.links) place(l.name, heads, "link", &head_map);
  for (Module& m : S.modules) {
    const std::string old_path = joinPath(path, m.name);
    place(m.name, heads, "module", &head_map);
    moved.push_back({old_path, joinPath(parent, m.name), true});
  }
  for (Joint& j : S.joints) {
    const std::string old_name = joinPath(path, j.name);
    place(j.name, joint_names, "joint", &joint_map);
    moved.push_back({old_name, joinPath(parent, j.name), false});
  }
  for (Mesh& m : S.meshes) place(m.name, mesh_names, "mesh", nullptr);
  for (Spring& sp : S.springs) place(sp.name, spring_names, "spring", nullptr);

  // Inside: renamed heads and joints.
  forEachRef(S, [&](std::string& ref, const RefSite&) {
    if (auto it = head_map.find(headOf(ref)); it != head_map.end())
      ref = it->second + (ref.find('.') == std::string::npos ? "" : "." + tailOf(ref));
  });
  for (Spring& sp : S.springs)
    if (auto it = joint_map.find(sp.joint); it != joint_map.end()) sp.joint = it->second;

  // Outside: "sub.gateway" becomes the gateway's port.
  std::vector<std::string> errors;
  forEachRef(P, [&](std::string& ref, const RefSite& site) {
    if (headOf(ref) != sub_name) return;
    const std::string tail = tailOf(ref);
    const Gateway* g = nullptr;
    for (const Gateway& gw : S.gateways)
      if (gw.name == tail) g = &gw;
    if (!g) {
      errors.push_back(siteText(parent, site, ref, &P) + " names no gateway of module '" + path + "'");
      return;
    }
    ref = g->port;
  });
  if (!errors.empty()) {
    std::string msg;
    for (const std::string& e : errors) msg += (msg.empty() ? "" : "\n") + e;
    refuse(msg);
  }

  // The default host and the level the module gave its elements.
  if (!S.host.empty()) {
    for (Link& l : S.links)
      if (l.role == Role::Transmission && l.host.empty()) l.host = S.host;
    for (Joint& j : S.joints)
      if (j.role == Role::Transmission && j.host.empty()) j.host = S.host;
    for (Module& m : S.modules)
      if (m.host.empty()) m.host = S.host;
    notes.push_back("the transmission elements of '" + path + "' name its default host '" + S.host + "' themselves");
  }
  if (S.level) {
    for (Module& m : S.modules)
      if (!m.level) m.level = S.level;
    notes.push_back("the elements of '" + path + "' were at its " + toString(*S.level) +
                    " level; they now take the level of " + where);
  }
  if (!S.file.empty())
    notes.push_back("module '" + path + "' came from '" + S.file + "'; its elements are now inline in " + where +
                    " (the file is left as it is)");
  auto append = [](auto& to, auto& from) { std::move(from.begin(), from.end(), std::back_inserter(to)); };
  append(P.links, S.links);
  append(P.joints, S.joints);
  append(P.meshes, S.meshes);
  append(P.springs, S.springs);
  append(P.allowed_contacts, S.allowed_contacts);
  append(P.modules, S.modules);
  renameJointsInMotions(s, moved, notes, "ungrouping module '" + path + "'");

  checkNoNewProblem(scene, s, "ungrouping module '" + path + "'");
  scene = std::move(s);
  return notes;
}

// ----------------------------------------------------------------------------------------
// [SECTION] module files
// ----------------------------------------------------------------------------------------

namespace {

/// Re-bases the `file` of the modules included from inside `m` (down to the first file
/// entries) from directory `from` to directory `to`; inline modules get `source`.
void rebaseIncludes(Module& m, const fs::path& from, const fs::path& to, const std::string& source) {
  for (Module& sub : m.modules) {
    if (sub.file.empty()) {
      sub.source_path = source;
      rebaseIncludes(sub, from, to, source);
      continue;
    }
    const fs::path abs = fs::absolute(sub.source_path.empty() ? from / sub.file : fs::path(sub.source_path));
    sub.file = abs.lexically_normal().lexically_proximate(fs::absolute(to).lexically_normal()).generic_string();
  }
}

/// A file name as written in an include entry: relative to `dir` when it can be.
std::string asWritten(const std::string& file, const fs::path& dir) {
  const fs::path f(file);
  if (f.is_absolute() && !dir.empty())
    return f.lexically_normal().lexically_proximate(fs::absolute(dir).lexically_normal()).generic_string();
  return f.generic_string();
}

}  // namespace

EditNotes saveModuleToFile(Scene& scene, const std::string& path, const std::string& file) {
  if (path.empty()) refuse("the top module is the scene file itself; use Save As");
  if (file.empty()) refuse("give the file to write module '" + path + "' to");
  Scene s = scene;
  Module& S = requireModule(s, path);
  const fs::path including = directoryOf(s, parentOf(path));
  const fs::path old_dir = directoryOf(s, path);
  const std::string written = asWritten(file, including);
  const fs::path target = (including / written).lexically_normal();
  const fs::path scene_file = fs::path(s.path).lexically_normal();
  if (!s.path.empty() && fs::absolute(target) == fs::absolute(scene_file))
    refuse("'" + written + "' is the scene file itself; choose another file for module '" + path + "'");
  S.file = written;
  S.source_path = target.string();
  if (S.declared_name.empty()) S.declared_name = S.name;
  rebaseIncludes(S, old_dir, target.parent_path(), S.source_path);
  checkNoNewProblem(scene, s, "moving module '" + path + "' to '" + written + "'");
  scene = std::move(s);
  return {"module '" + path + "' is written to '" + target.string() + "' when the scene is saved"};
}

EditNotes insertModuleFromFile(Scene& scene, const std::string& parent, const std::string& file,
                               const std::string& name) {
  if (file.empty()) refuse("give the module file to insert");
  Scene s = scene;
  Module& P = requireModule(s, parent);
  const fs::path including = directoryOf(s, parent);
  const std::string written = asWritten(file, including);
  const fs::path resolved = (including / written).lexically_normal();
  Module m;
  try {
    m = loadModuleFile(resolved.string(), name);
  } catch (const SceneError& e) {
    refuse("module file '" + resolved.string() + "' does not load: " + e.what());
  }
  if (!validName(m.name)) refuse("module name '" + m.name + "' must be non-empty without '.' or '/'");
  if (headTaken(P, m.name))
    refuse("'" + m.name + "' is already a link or a module of module '" + moduleName(parent) + "': give another name");
  m.file = written;
  m.source_path = resolved.string();
  const std::string inserted = joinPath(parent, m.name);
  P.modules.push_back(std::move(m));
  checkNoNewProblem(scene, s, "inserting module '" + inserted + "'");
  scene = std::move(s);
  return {"module '" + inserted + "' included from '" + written + "'; connect it to its gateways with a joint"};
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
