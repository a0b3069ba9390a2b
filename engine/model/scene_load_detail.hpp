// Internal to the engine: the scene loader (loadScene, loadModuleFile in scene_io.hpp), one class
// whose members are defined by topic in scene_load.cpp (files, modules, includes, motions and the
// value readers), scene_load_links.cpp (links, ports, shapes, joints, gateways, allowed contacts)
// and scene_load_dynamics.cpp (payloads, friction, gears, motors, gear meshes, springs, drives).
// Public headers must not include this file.
#pragma once

#include "engine/model/scene_io.hpp"
#include "engine/model/yaml_util.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rs::detail {

/// The "name" of a map entry, read before its keys are checked, for messages ("" when it has none).
std::string peekName(const yamlutil::Node& node);

/// The names joined by ", ", for messages.
std::string joinNames(const std::vector<std::string>& names);

/// Reads one scene or module file and the module files it includes, recording every problem
/// with file:line:col and element, and throws them all as one SceneError: never half a scene.
class Loader {
 public:
  /// A loader of the files on disk whose result is checked to flatten (and its drives against the catalogue).
  explicit Loader(const LoadOptions& options) : options_(options) {}
  /// A loader for checking a save plan: `texts` (by fileKey) stand in for files on disk, and
  /// with `check` false the result is not flattened.
  Loader(const LoadOptions& options, const std::map<std::string, std::string>* texts, bool check)
      : options_(options), texts_(texts), check_(check) {}

  /// The scene file at `path` and every module file it includes (loadScene).
  Scene load(const std::string& path);
  /// The module file at `path` on its own, named `name` ("" : its declared name, else its stem) (loadModuleFile).
  Module loadModule(const std::string& path, const std::string& name);

 private:
  /// A file being read, for include-cycle detection.
  struct OpenFile {
    std::string canonical;  ///< canonical path, for cycle detection
    std::string shown;      ///< path as opened, for messages
  };

  // Files and modules (scene_load.cpp).
  /// The root of file `shown`, parsed the first time it is asked for; nullopt (the error recorded) when unreadable.
  std::optional<yamlutil::Node> parse(const std::string& shown);
  /// Reads (or takes the stand-in text of) `shown`, checks it is UTF-8 and parses it, recording any problem.
  std::optional<yamlutil::Document> parseOnce(const std::string& shown);
  /// A module file's root map into `m`: name, level and body; ground, motions and payloads when it is a scene's (`scene`).
  void readModuleFile(yamlutil::Reader& r, const yamlutil::Node& root, Module& m, const std::string& path, Scene* scene);
  /// The scene's motions: [{name, file, payload}, ...], files relative to the scene file and checked to exist.
  void readMotions(yamlutil::Reader& r, const yamlutil::Node& list, Scene& scene, const std::string& element);
  /// A module's body (links, joints, gateways, meshes, springs, allowed contacts, drives, modules) into `m`.
  void readBody(yamlutil::Reader& r, const yamlutil::MapView& v, Module& m, const std::string& path,
                const std::filesystem::path& dir);
  /// A sub-module entry into `parent`: inline, or read from its own file (cycles and nesting depth checked).
  void readInclude(yamlutil::Reader& r, const yamlutil::Node& node, Module& parent, const std::string& prefix,
                   const std::filesystem::path& dir);
  /// The `module:` name a module file's root declares, or "".
  static std::string peekModuleName(const yamlutil::Node& root);
  /// The text standing in for `path` (save plan checks), or null: read the disk.
  const std::string* textOf(const std::string& path) const;
  /// True when `path` has a stand-in text or is a regular file.
  bool isFile(const std::string& path) const;
  /// `path` made canonical for cycle detection (a stand-in text's file need not exist yet).
  static std::string canonicalOf(const std::string& path);

  // Values (scene_load.cpp).
  /// A level by name (kinematic, high, intermediate, low) of `of`; an unknown one is an error with a hint.
  std::optional<Level> readLevel(yamlutil::Reader& r, const yamlutil::Node& n, const std::string& element, const std::string& of);
  /// " (did you mean 'X'?)" for the candidate closest to `word`, or "" when none is close.
  static std::string hint(const std::string& word, const std::vector<std::string>& candidates);
  /// true | false.
  std::optional<bool> readBool(yamlutil::Reader& r, const yamlutil::Node& n, const std::string& what, const std::string& element);
  /// A number that must be positive.
  std::optional<double> positive(yamlutil::Reader& r, const yamlutil::Node& n, const std::string& what, const std::string& element);
  /// The string under `key` of `of`; an error "OF has no KEY" when the key is missing.
  std::optional<std::string> requiredString(yamlutil::Reader& r, const yamlutil::MapView& v, const char* key,
                                            const std::string& of, const std::string& element);
  /// An enumerator named by a string (`parse`); an unknown name is an error listing `names`, with a hint.
  template <typename E>
  std::optional<E> readEnum(yamlutil::Reader& r, const yamlutil::Node& n, const std::string& what, const std::string& of,
                            const std::string& element, const std::vector<std::string>& names,
                            std::optional<E> (*parse)(const std::string&)) {
    const auto s = r.string(n, what + " of " + of, element);
    if (!s) return std::nullopt;
    if (auto e = parse(*s)) return e;
    r.error(n, element,
            "unknown " + what + " '" + *s + "' of " + of + hint(*s, names) + "; " + what + "s: " + joinNames(names));
    return std::nullopt;
  }

  // Links, joints, gateways, allowed contacts (scene_load_links.cpp).
  /// A link into `m`: role, host, inertia (checked unless inertia_check: warn), shapes, gear, motor, ports.
  void readLink(yamlutil::Reader& r, const yamlutil::Node& node, Module& m, const std::string& prefix,
                const std::filesystem::path& dir);
  /// The pose of a port or shape: xyz and rpy | rpy_deg.
  SE3 readPose(yamlutil::Reader& r, const yamlutil::MapView& v, const std::string& element, const std::string& of);
  /// `mesh:` or `collision:` (`key`) of `of`: one shape or a list of them.
  std::vector<MeshRef> readShapes(yamlutil::Reader& r, const yamlutil::Node& n, const std::string& key, const std::string& of,
                                  const std::string& el, const std::filesystem::path& dir);
  /// One shape `mof`: a mesh file (relative to `dir`, checked to exist) or a box, cylinder or sphere, at its pose.
  std::optional<MeshRef> readMesh(yamlutil::Reader& r, const yamlutil::Node& n, const std::string& mof, const std::string& of,
                                  const std::string& el, const std::filesystem::path& dir);
  /// A joint into `m`: type, parent, child, axis, pitch, role, host, actuation, initial, friction, limits.
  void readJoint(yamlutil::Reader& r, const yamlutil::Node& node, Module& m, const std::string& prefix);
  /// A gateway into `m`: {name, port}.
  void readGateway(yamlutil::Reader& r, const yamlutil::Node& node, Module& m, const std::string& prefix);
  /// An allowed contact into `m`: {a, b, reason}.
  void readContact(yamlutil::Reader& r, const yamlutil::Node& node, Module& m, const std::string& element);

  // Transmission elements and loads (scene_load_dynamics.cpp).
  /// The scene's payloads: [{name, port, mass, com, inertia}, ...], their inertia checked.
  void readPayloads(yamlutil::Reader& r, const yamlutil::Node& list, Scene& scene, const std::string& element);
  /// friction of `of`: {viscous, coulomb, smoothing}, none of them negative.
  std::optional<Friction> readFriction(yamlutil::Reader& r, const yamlutil::Node& n, const std::string& of, const std::string& el);
  /// gear of link `of`: teeth and module, pitch_radius, or a rack; axis, center, face_width.
  std::optional<GearSpec> readGear(yamlutil::Reader& r, const yamlutil::Node& n, const std::string& of, const std::string& el);
  /// motor of link `of`: rotor_inertia and friction.
  std::optional<MotorSpec> readMotor(yamlutil::Reader& r, const yamlutil::Node& n, const std::string& of, const std::string& el);
  /// A gear mesh into `m`: {name, type, a, b}, crossed and center_distance for belts and chains, efficiencies.
  void readGearMesh(yamlutil::Reader& r, const yamlutil::Node& node, Module& m, const std::string& prefix);
  /// A spring into `m`: linear or gas between two ports, torsional about a joint.
  void readSpring(yamlutil::Reader& r, const yamlutil::Node& node, Module& m, const std::string& prefix);
  /// A drive into `m`: {joint, motor, reducer, bearing, ratio}, one per joint.
  void readDrive(yamlutil::Reader& r, const yamlutil::Node& node, Module& m, const std::string& prefix);

  LoadOptions options_;                                       ///< how lenient loading is
  const std::map<std::string, std::string>* texts_ = nullptr;  ///< stand-in texts by fileKey, or null: the disk
  bool check_ = true;                                         ///< the result is checked to flatten
  std::vector<Diagnostic> errors_, warnings_;                 ///< every problem found so far
  std::vector<OpenFile> stack_;                               ///< the files being read, outermost first
  std::map<std::string, std::optional<yamlutil::Document>> parsed_;  ///< file as opened -> its document, parsed once
  int module_depth_ = 0;                                      ///< sub-modules being read, one inside the other
};

}  // namespace rs::detail
