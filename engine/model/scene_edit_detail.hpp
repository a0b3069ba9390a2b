// Internal to the engine: the helpers the structural scene edits share (scene_edit.hpp),
// defined in scene_edit.cpp and used there (rename, dependents and removal, adding links,
// ports, joints) and in scene_edit_group.cpp (group, ungroup, module files): modules by path,
// names, the walk over the references in a module's scope, the check that an edit adds no new
// problem, fresh names and joint renames in motion files. Public headers must not include this file.
#pragma once

#include "engine/model/scene_edit.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace rs::scene_edit_detail {

/// "path/" ("" for the top): the prefix of the full names in the module at `path`.
inline std::string prefixOf(const std::string& path) { return path.empty() ? "" : path + "/"; }
/// The path of element or module `name` inside the module at `parent`.
inline std::string joinPath(const std::string& parent, const std::string& name) { return prefixOf(parent) + name; }
/// The path of the module holding `path` ("" for the top).
inline std::string parentOf(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}
/// The last component of `path`.
inline std::string leafOf(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}
/// The module as messages name it: its path, or "top".
inline std::string moduleName(const std::string& path) { return path.empty() ? std::string("top") : path; }
/// Whether `name` is non-empty and has no '.' or '/'.
inline bool validName(const std::string& name) {
  return !name.empty() && name.find('.') == std::string::npos && name.find('/') == std::string::npos;
}
/// Refuses an edit: throws std::invalid_argument with `message`.
[[noreturn]] void refuse(const std::string& message);

/// "link", "link.port" or "sub.gateway": the part before the first '.'.
inline std::string headOf(const std::string& ref) { return ref.substr(0, ref.find('.')); }
/// The part after the first '.' ("" when none).
inline std::string tailOf(const std::string& ref) {
  const auto dot = ref.find('.');
  return dot == std::string::npos ? "" : ref.substr(dot + 1);
}

/// Who wrote a reference, in its module: the element and the field.
struct RefSite {
  ElementKind kind;   ///< the kind of the element holding the reference
  std::string name;   ///< the element's name (a contact: its index)
  const char* field;  ///< the field holding the reference ("host", "parent", ...)
};

/// Calls `fn` on every reference written in module m's scope (see scene_edit.hpp).
void forEachRef(Module& m, const std::function<void(std::string& ref, const RefSite& site)>& fn);
/// "joint 'j4' parent 'L3'": a reference as messages name it (`m`: its module, for contacts).
std::string siteText(const std::string& module, const RefSite& site, const std::string& ref, const Module* m);
/// Whether a module has a link or a sub-module of this name (they share the namespace of heads).
bool headTaken(const Module& m, const std::string& name);

/// Whether an element of `v` is named `name`.
template <typename T>
bool hasNamed(const std::vector<T>& v, const std::string& name) {
  return std::any_of(v.begin(), v.end(), [&](const T& e) { return e.name == name; });
}

/// The element of `v` named `name`, or nullptr.
template <typename T>
T* findNamed(std::vector<T>& v, const std::string& name) {
  for (T& e : v)
    if (e.name == name) return &e;
  return nullptr;
}

/// The names quoted and joined ("'a', 'b'").
std::string quoted(const std::vector<std::string>& names);
/// Throws when `after` has a problem `before` did not have (the edit `what` would break the scene).
void checkNoNewProblem(const Scene& before, const Scene& after, const std::string& what);
/// The module at `path`; refuses when there is none.
Module& requireModule(Scene& scene, const std::string& path);
/// The directory of the file a module is written in ("" when unknown): an included module's
/// own file, an inline module's including file, the scene's for the top.
std::filesystem::path directoryOf(const Scene& scene, const std::string& path);
/// A name not in `taken`: `base`, else `base_2`, `base_3`, ...
std::string freeName(const std::string& base, const std::set<std::string>& taken);

/// How an edit changes full joint names: one joint renamed (its library expansions "name~x"
/// with it), or a module moved or renamed (every name under "from/").
struct JointNameChange {
  std::string from, to;  ///< the full name (or module path) before and after
  bool module = false;   ///< whether `from` is a module path rather than a joint
};

/// Renames the changed joints in every motion file of the scene that names one: sets its
/// edited_text (from the edited text when an earlier edit set it), saved with the scene, or
/// unsets it when the text is back to the file's. The notes say which files change; a file
/// that cannot be read is said and left alone; a name the file cannot hold refuses the edit
/// (`what`).
void renameJointsInMotions(Scene& s, const std::vector<JointNameChange>& changes, EditNotes& notes,
                           const std::string& what);

}  // namespace rs::scene_edit_detail
