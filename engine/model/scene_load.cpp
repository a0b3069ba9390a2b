// Scene files, the loader (scene_io.hpp): the files and modules of a scene. Reading a file once
// (UTF-8 checked, YAML syntax errors at their mark), the root map of a scene or module file, the
// scene's motions, a module's body list by list, sub-modules inline or from their own files
// (include cycles, nesting depth), and the value readers the other parts share; the entry points
// loadScene and loadModuleFile, and the save planner's loads from stand-in texts. The elements
// are read in scene_load_links.cpp and scene_load_dynamics.cpp (the Loader: scene_load_detail.hpp).
//
// [SECTION] files and modules
// [SECTION] values
// [SECTION] entry points: the save planner's (scene_save_detail.hpp), then scene_io.hpp's
#include "engine/model/scene_load_detail.hpp"

#include "engine/design/sizing.hpp"
#include "engine/model/scene_save_detail.hpp"
#include "engine/model/text_check.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rs {

namespace fs = std::filesystem;
using yamlutil::formatNumber;
using yamlutil::MapView;
using yamlutil::Reader;

namespace {

const std::vector<std::string> kModuleKeys = {"module", "ground",   "level",  "links",  "joints",
                                             "gateways", "meshes", "springs", "allowed_contacts", "drives", "modules", "motions",
                                             "payloads"};
const std::vector<std::string> kMotionKeys = {"name", "file", "payload"};
// How deep modules may nest (inline or by file): far beyond any robot, and well within the stack.
constexpr int kMaxModuleDepth = 100;
// A sub-module entry: {name, file, level, host} or an inline module {name, level, host, links, ...}.
const std::vector<std::string> kIncludeKeys = {"name",   "file",     "level",  "host",    "links",
                                               "joints", "gateways", "meshes", "springs", "allowed_contacts", "drives", "modules"};

const std::vector<std::string> kLevelNames = {"kinematic", "high", "intermediate", "low"};

bool hasDrives(const Module& m) {
  if (!m.drives.empty()) return true;
  for (const Module& sub : m.modules)
    if (hasDrives(sub)) return true;
  return false;
}

}  // namespace

namespace detail {

// The "name" of a map entry, read before its keys are checked, for messages.
std::string peekName(const yamlutil::Node& node) {
  if (node.isMap()) {
    for (const yamlutil::Entry it : node.entries())
      if (it.first.isScalar() && it.first.scalar() == "name" && it.second.isScalar()) return it.second.scalar();
  }
  return {};
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// ----------------------------------------------------------------------------------------
// [SECTION] files and modules
// ----------------------------------------------------------------------------------------

Scene Loader::load(const std::string& path) {
  Scene scene;
  scene.path = path;
  if (!isFile(path)) {
    SourceMark m;
    m.file = path;
    throw SceneError({{m, "", "cannot open scene file '" + path + "': no such file"}});
  }
  const std::optional<yamlutil::Node> root = parse(path);
  if (root) {
    stack_.push_back({canonicalOf(path), path});
    Reader r(path, errors_);
    readModuleFile(r, *root, scene.top, "", &scene);
    stack_.pop_back();
    scene.top.source_path = path;
  }
  if (!errors_.empty()) throw SceneError(errors_);
  scene.warnings = warnings_;
  // A loaded scene is always flattenable: validate once (throws SceneError).
  if (check_) flatten(scene);
  // Its drives name catalogue components that exist (throws SceneError at the id's line).
  if (check_ && hasDrives(scene.top)) checkDrives(scene, options_.catalog ? *options_.catalog : defaultCatalog());
  return scene;
}

Module Loader::loadModule(const std::string& path, const std::string& name) {
  if (!isFile(path)) {
    SourceMark m;
    m.file = path;
    throw SceneError({{m, "", "cannot open module file '" + path + "': no such file"}});
  }
  Module module;
  const std::optional<yamlutil::Node> root = parse(path);
  if (root) {
    module.name = name.empty() ? peekModuleName(*root) : name;
    if (module.name.empty()) module.name = fs::path(path).stem().string();
    stack_.push_back({canonicalOf(path), path});
    Reader r(path, errors_);
    readModuleFile(r, *root, module, module.name, nullptr);
    stack_.pop_back();
    module.source_path = path;
  }
  if (!errors_.empty()) throw SceneError(errors_);
  // Checked as it would be included: inside a scene of one ground link.
  Scene wrapper;
  wrapper.top.name = "wrapper";
  wrapper.ground = "wrapper_ground";
  Link ground;
  ground.name = wrapper.ground;
  wrapper.top.links.push_back(ground);
  wrapper.top.modules.push_back(module);
  if (check_) flatten(wrapper);
  return module;
}

// Reads and parses one file, once: a file included many times is read the first time (its
// errors recorded once); a syntax error is recorded at the parser's mark. The documents stay
// with the loader, so the nodes read from them stay valid while it reads.
std::optional<yamlutil::Node> Loader::parse(const std::string& shown) {
  auto it = parsed_.find(shown);
  if (it == parsed_.end()) it = parsed_.emplace(shown, parseOnce(shown)).first;
  if (!it->second) return std::nullopt;
  return it->second->root();
}

std::optional<yamlutil::Document> Loader::parseOnce(const std::string& shown) {
  SourceMark m;
  m.file = shown;
  std::stringstream text;
  if (const std::string* given = textOf(shown)) {
    text << *given;
  } else {
    std::ifstream in(shown, std::ios::binary);
    if (!in) {
      errors_.push_back({m, "", "cannot open file '" + shown + "': " + std::strerror(errno)});
      return std::nullopt;
    }
    text << in.rdbuf();
  }
  // Every name read from the file reaches JSON output and messages: the file must be UTF-8.
  const std::string all = text.str();
  if (const size_t bad = firstInvalidUtf8(all); bad != std::string::npos) {
    const TextPosition at = positionOf(all, bad);
    m.line = at.line;
    m.column = at.column;
    errors_.push_back({m, "", "invalid UTF-8 (" + describeByte(static_cast<unsigned char>(all[bad])) +
                                  "): a scene or module file must be UTF-8 text"});
    return std::nullopt;
  }
  try {
    yamlutil::Document doc = yamlutil::Document::parse(all);
    if (doc.root().isNull()) {
      errors_.push_back(
          {m, "", "file '" + shown + "' is empty; a module file is a map starting with 'module: NAME'"});
      return std::nullopt;
    }
    return doc;
  } catch (const yamlutil::ParseError& e) {
    m.line = e.line;
    m.column = e.column;
    errors_.push_back({m, "", std::string("malformed YAML: ") + e.what()});
  }
  return std::nullopt;
}

// A module file's root map: name, ground (scenes), level and body.
void Loader::readModuleFile(Reader& r, const yamlutil::Node& root, Module& m, const std::string& path, Scene* scene) {
  const bool top = scene != nullptr;
  std::string declared;
  if (root.isMap()) {
    for (const yamlutil::Entry it : root.entries())
      if (it.first.isScalar() && it.first.scalar() == "module" && it.second.isScalar())
        declared = it.second.scalar();
  }
  const std::string shown_name = top ? (declared.empty() ? fs::path(r.file()).stem().string() : declared) : path;
  const std::string element = "module " + shown_name;
  MapView v(r, root, kModuleKeys, "module '" + shown_name + "'", element);
  if (!v.ok()) return;
  if (const yamlutil::Node* n = v.find("module")) {
    if (auto s = r.string(*n, "module name", element)) m.declared_name = *s;
  }
  if (top) {
    m.name = m.declared_name.empty() ? shown_name : m.declared_name;
    m.mark = r.mark(root);
    scene->ground_mark = r.mark(root);
    if (const yamlutil::Node* n = v.find("ground")) {
      scene->ground_mark = r.mark(*n);
      if (auto s = r.string(*n, "ground", element)) scene->ground = *s;
    }
    if (const yamlutil::Node* n = v.find("payloads")) readPayloads(r, *n, *scene, element);
    if (const yamlutil::Node* n = v.find("motions")) readMotions(r, *n, *scene, element);
    // A motion entry's payload is one of the scene's (or none).
    for (const Scene::NamedMotion& nm : scene->motions) {
      if (nm.payload.empty()) continue;
      std::vector<std::string> names;
      for (const Payload& p : scene->payloads) names.push_back(p.name);
      if (std::find(names.begin(), names.end(), nm.payload) == names.end())
        errors_.push_back({nm.payload_mark, "motion " + nm.name,
                           "motion '" + nm.name + "' carries payload '" + nm.payload + "', which the scene does not list" +
                               hint(nm.payload, names) + " (payloads: " + (names.empty() ? "none" : joinNames(names)) + ")"});
    }
  } else {
    if (const yamlutil::Node* n = v.find("ground"))
      warnings_.push_back(
          {r.mark(*n), element,
           "ground of included module '" + path + "' is ignored: only the scene's top module has a ground"});
    if (const yamlutil::Node* n = v.find("motions"))
      warnings_.push_back({r.mark(*n), element,
                           "motions of included module '" + path + "' are ignored: only the scene names motions"});
    if (const yamlutil::Node* n = v.find("payloads"))
      warnings_.push_back({r.mark(*n), element,
                           "payloads of included module '" + path + "' are ignored: only the scene lists payloads"});
  }
  if (const yamlutil::Node* n = v.find("level")) m.level = readLevel(r, *n, element, "module '" + shown_name + "'");
  readBody(r, v, m, path, fs::path(r.file()).parent_path());
}

// motions: [{name, file}, ...]; files relative to the scene file, checked to exist.
void Loader::readMotions(Reader& r, const yamlutil::Node& list, Scene& scene, const std::string& element) {
  if (!list.isSequence()) {
    r.error(list, element, "motions must be a list of {name, file}");
    return;
  }
  for (size_t i = 0; i < list.size(); ++i) {
    MapView mv(r, list[i], kMotionKeys, "motion entry", element);
    if (!mv.ok()) continue;
    Scene::NamedMotion nm;
    if (auto s = requiredString(r, mv, "name", "motion entry", element)) nm.name = *s;
    if (auto s = requiredString(r, mv, "file", "motion '" + nm.name + "'", element)) nm.file = *s;
    if (nm.file.empty()) continue;
    nm.resolved = (fs::path(r.file()).parent_path() / nm.file).lexically_normal().string();
    if (!isFile(nm.resolved))
      r.error(*mv.find("file"), "motion " + nm.name, "motion file '" + nm.file + "' not found (looked for '" + nm.resolved + "')");
    for (const auto& other : scene.motions)
      if (other.name == nm.name) r.error(list[i], "motion " + nm.name, "duplicate motion name '" + nm.name + "'");
    if (const yamlutil::Node* pn = mv.find("payload")) {
      if (auto s = r.string(*pn, "payload of motion '" + nm.name + "'", "motion " + nm.name)) {
        nm.payload = *s == "none" ? "" : *s;
        nm.payload_mark = r.mark(*pn);
      }
    }
    scene.motions.push_back(nm);
  }
}

// links, joints, gateways and modules of a module (file or inline).
void Loader::readBody(Reader& r, const MapView& v, Module& m, const std::string& path, const fs::path& dir) {
  const std::string prefix = path.empty() ? "" : path + "/";
  const std::string element = path.empty() ? "module " + m.name : "module " + path;
  auto each = [&](const char* key, auto&& fn) {
    const yamlutil::Node* n = v.find(key);
    if (!n || n->isNull()) return;
    if (!n->isSequence()) {
      r.error(*n, element, std::string(key) + " must be a list");
      return;
    }
    for (size_t i = 0; i < n->size(); ++i) fn((*n)[i]);
  };
  each("links", [&](const yamlutil::Node& n) { readLink(r, n, m, prefix, dir); });
  each("joints", [&](const yamlutil::Node& n) { readJoint(r, n, m, prefix); });
  each("gateways", [&](const yamlutil::Node& n) { readGateway(r, n, m, prefix); });
  each("meshes", [&](const yamlutil::Node& n) { readGearMesh(r, n, m, prefix); });
  each("springs", [&](const yamlutil::Node& n) { readSpring(r, n, m, prefix); });
  each("allowed_contacts", [&](const yamlutil::Node& n) { readContact(r, n, m, element); });
  each("drives", [&](const yamlutil::Node& n) { readDrive(r, n, m, prefix); });
  each("modules", [&](const yamlutil::Node& n) { readInclude(r, n, m, prefix, dir); });
}

// A sub-module: {name, file, level} read from its own file, or inline {name, level, links, ...}.
void Loader::readInclude(Reader& r, const yamlutil::Node& node, Module& parent, const std::string& prefix, const fs::path& dir) {
  const std::string path = prefix + peekName(node);
  const std::string of = "module '" + path + "'";
  const std::string el = "module " + path;
  // Modules nest at most kMaxModuleDepth deep (the readers and flatten recurse once a level).
  struct DepthCount {
    int& depth;
    explicit DepthCount(int& d) : depth(++d) {}
    ~DepthCount() { --depth; }
  } depth_count(module_depth_);
  if (module_depth_ > kMaxModuleDepth) {
    r.error(node, el,
            of + " is nested " + std::to_string(module_depth_) + " modules deep; modules nest at most " +
                std::to_string(kMaxModuleDepth) + " deep");
    return;
  }
  MapView v(r, node, kIncludeKeys, "module entry " + of, el);
  if (!v.ok()) return;
  Module sub;
  sub.mark = r.mark(node);
  std::optional<Level> entry_level;
  if (const yamlutil::Node* n = v.find("name")) {
    if (auto s = r.string(*n, "name of " + of, el)) sub.name = *s;
  }
  if (const yamlutil::Node* n = v.find("level")) entry_level = readLevel(r, *n, el, of);
  if (const yamlutil::Node* n = v.find("host")) {
    if (auto s = r.string(*n, "host of " + of, el)) {
      sub.host = *s;
      sub.host_mark = r.mark(*n);
    }
  }
  const yamlutil::Node* file = v.find("file");
  if (!file) {
    // Inline module: its body is in this entry.
    if (sub.name.empty()) r.error(node, el, "an inline module entry needs a name");
    sub.level = entry_level;
    sub.source_path = r.file();
    readBody(r, v, sub, path, dir);
    parent.modules.push_back(std::move(sub));
    return;
  }
  for (const char* key : {"links", "joints", "gateways", "meshes", "springs", "allowed_contacts", "drives", "modules"})
    if (const yamlutil::Node* n = v.find(key))
      r.error(*n, el, "module entry " + of + " names a file; its " + key + " belong in that file, not here");
  const auto written = r.string(*file, "file of " + of, el);
  if (!written) return;
  sub.file = *written;
  const std::string shown = (dir / *written).lexically_normal().string();
  sub.source_path = shown;
  if (!isFile(shown)) {
    r.error(*file, el,
            "included module file '" + *written + "' of " + of + " not found (looked for '" + shown + "')");
    return;
  }
  const std::string canonical = canonicalOf(shown);
  for (size_t i = 0; i < stack_.size(); ++i) {
    if (stack_[i].canonical != canonical) continue;
    std::string chain;
    for (size_t k = i; k < stack_.size(); ++k) chain += stack_[k].shown + " -> ";
    chain += shown;
    r.error(*file, el, "module file '" + shown + "' is included recursively: " + chain);
    return;
  }
  const std::optional<yamlutil::Node> root = parse(shown);
  if (!root) return;
  stack_.push_back({canonical, shown});
  Reader sr(shown, errors_);
  // The entry's name wins; without one the file's `module:` names it.
  const std::string instance = sub.name.empty() ? peekModuleName(*root) : sub.name;
  if (instance.empty()) r.error(node, el, "module entry with file '" + *written + "' needs a name");
  sub.name = instance;
  const std::string sub_path = prefix + instance;
  readModuleFile(sr, *root, sub, sub_path, nullptr);
  stack_.pop_back();
  if (entry_level) sub.level = entry_level;  // the including entry's level overrides the file's own
  parent.modules.push_back(std::move(sub));
}

std::string Loader::peekModuleName(const yamlutil::Node& root) {
  if (root.isMap())
    for (const yamlutil::Entry it : root.entries())
      if (it.first.isScalar() && it.first.scalar() == "module" && it.second.isScalar()) return it.second.scalar();
  return {};
}

// The text standing in for `path` (save plan checks), or null: read the disk.
const std::string* Loader::textOf(const std::string& path) const {
  if (!texts_) return nullptr;
  const auto it = texts_->find(detail::fileKey(path));
  return it == texts_->end() ? nullptr : &it->second;
}

bool Loader::isFile(const std::string& path) const {
  std::error_code ec;
  return textOf(path) || fs::is_regular_file(path, ec);
}

// For cycle detection; a file that is only a stand-in text has no canonical path yet.
std::string Loader::canonicalOf(const std::string& path) {
  std::error_code ec;
  return fs::weakly_canonical(path, ec).string();
}

// ----------------------------------------------------------------------------------------
// [SECTION] values
// ----------------------------------------------------------------------------------------

std::optional<Level> Loader::readLevel(Reader& r, const yamlutil::Node& n, const std::string& element, const std::string& of) {
  const auto s = r.string(n, "level", element);
  if (!s) return std::nullopt;
  if (auto l = parseLevel(*s)) return l;
  r.error(n, element,
          "unknown level '" + *s + "' of " + of + hint(*s, kLevelNames) + "; levels: " + joinNames(kLevelNames));
  return std::nullopt;
}

std::string Loader::hint(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string s = didYouMean(word, candidates);
  return s.empty() ? std::string() : " (did you mean '" + s + "'?)";
}

// true | false.
std::optional<bool> Loader::readBool(Reader& r, const yamlutil::Node& n, const std::string& what, const std::string& element) {
  const auto s = r.string(n, what, element);
  if (!s) return std::nullopt;
  if (*s == "true") return true;
  if (*s == "false") return false;
  r.error(n, element, what + " must be true or false, got '" + *s + "'");
  return std::nullopt;
}

// A number that must be positive.
std::optional<double> Loader::positive(Reader& r, const yamlutil::Node& n, const std::string& what, const std::string& element) {
  const auto x = r.number(n, what, element);
  if (!x) return std::nullopt;
  if (!(*x > 0.0)) {
    r.error(n, element, what + " must be positive, got " + formatNumber(*x));
    return std::nullopt;
  }
  return x;
}

std::optional<std::string> Loader::requiredString(Reader& r, const MapView& v, const char* key, const std::string& of,
                                                  const std::string& element) {
  const yamlutil::Node* n = v.find(key);
  if (!n) {
    r.error(v.node(), element, of + " has no " + key);
    return std::nullopt;
  }
  return r.string(*n, std::string(key) + " of " + of, element);
}

// ----------------------------------------------------------------------------------------
// [SECTION] entry points: the save planner's (scene_save_detail.hpp), then scene_io.hpp's
// ----------------------------------------------------------------------------------------

std::string fileKey(const std::string& path) { return fs::absolute(path).lexically_normal().string(); }

Scene loadSceneFrom(const std::string& path, const std::map<std::string, std::string>& texts) {
  LoadOptions options;
  options.missing_mesh_is_warning = true;
  Loader loader(options, &texts, false);
  return loader.load(path);
}

Module loadModuleFrom(const std::string& path, const std::string& name, const std::map<std::string, std::string>& texts) {
  LoadOptions options;
  options.missing_mesh_is_warning = true;
  Loader loader(options, &texts, false);
  return loader.loadModule(path, name);
}

}  // namespace detail

Scene loadScene(const std::string& path, const LoadOptions& options) {
  detail::Loader loader(options);
  return loader.load(path);
}

Module loadModuleFile(const std::string& path, const std::string& name, const LoadOptions& options) {
  detail::Loader loader(options);
  return loader.loadModule(path, name);
}

}  // namespace rs
