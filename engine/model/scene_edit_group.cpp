// Structural edits of a Scene that move elements between modules and files (see
// scene_edit.hpp): group into a module and ungroup, save a module to its own file and insert
// a module from a file. The shared helpers are in scene_edit_detail.hpp (defined in scene_edit.cpp).
//
// [SECTION] group and ungroup
// [SECTION] module files
#include "engine/model/scene_edit.hpp"

#include "engine/model/scene_edit_detail.hpp"
#include "engine/model/scene_io.hpp"

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>

namespace rs {

namespace fs = std::filesystem;

using namespace scene_edit_detail;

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
    if (auto it = head_map.find(headOf(ref)); it != head_map.end()) {
      const auto dot = ref.find('.');
      ref = it->second + (dot == std::string::npos ? "" : ref.substr(dot));  // the ".tail" kept
    }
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

}  // namespace rs
