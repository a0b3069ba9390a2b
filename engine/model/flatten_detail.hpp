// Internal to the engine: flatten() (graph.hpp) as one class whose passes are defined by topic in
// flatten.cpp (scopes, levels, references, hosts, links, joints, ground, allowed contacts,
// payloads) and flatten_transmission.cpp (gear bodies, gear meshes, springs). Public headers
// must not include this file.
#pragma once

#include "engine/model/graph.hpp"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace rs::detail {

/// Resolves a Scene into a FlatGraph in one run, collecting every problem; throws them all as one SceneError.
class Flattener {
 public:
  /// A flattener of `scene` with `overrides` (module path -> level); both must outlive it.
  Flattener(const Scene& scene, const LevelOverrides& overrides) : scene_(scene), overrides_(overrides) {}

  /// Runs every pass in order and returns the whole graph; throws SceneError listing every problem.
  FlatGraph run();

 private:
  /// A port reference resolved to a link and a frame on it.
  struct Resolved {
    int link = -1;                                      ///< index into FlatGraph::links
    SE3 pose;                                           ///< T_link_port
    std::string port;                                   ///< full port name ("wrist/L6.tool"; "wrist/L6" = origin)
    std::vector<std::pair<int, std::string>> gateways;  ///< (scope, gateway) passed through, outermost first
  };

  /// One module while flattening: its names and how to reach them.
  struct Scope {
    const Module* module = nullptr;                       ///< the module
    int parent = -1;                                      ///< the including scope (-1 for the top)
    std::string path;                                     ///< "" for the top
    std::string prefix;                                   ///< "" or "path/"
    std::string display;                                  ///< for messages: path, or the top module's name
    std::map<std::string, int> links;                     ///< local link name -> flat link index
    std::map<std::string, int> subs;                      ///< sub-module name -> scope index
    std::map<std::string, const Gateway*> gateways;       ///< gateway name -> its declaration
    std::vector<std::string> gateway_names;               ///< in declaration order
    std::map<std::string, std::optional<Resolved>> memo;  ///< resolved gateways
  };

  /// Records an error.
  void error(const SourceMark& mark, std::string element, std::string message) {
    errors_.push_back({mark, std::move(element), std::move(message)});
  }
  /// " (did you mean 'x'?)" or "".
  static std::string hint(const std::string& word, const std::vector<std::string>& candidates);
  /// The names quoted and joined ("'a', 'b'"), or "none".
  static std::string quotedList(const std::vector<std::string>& names);
  /// A name that is not empty and has no '.' or '/'.
  static bool validName(const std::string& name);

  // Scopes, levels, references and hosts (flatten.cpp).
  /// The scope of `m` and, depth first, of its sub-modules: links, ports, joints, gateways with their names checked.
  void buildScope(const Module& m, int parent, const std::string& path);
  /// Every module's level: its override, else its own, else its parent's (the top defaults to high).
  void assignLevels();
  /// `ref` ("link", "link.port" or "sub.gateway") in scope `s`, named by `who` as its `what`; nullopt after an error.
  std::optional<Resolved> resolveRef(int s, const std::string& ref, const std::string& who, const std::string& what,
                                     const SourceMark& mark, const std::string& element);
  /// Gateway `name` of scope `s`, resolved once (its errors are reported once, at the gateway).
  std::optional<Resolved> resolveGateway(int s, const std::string& name);
  /// The host link of a transmission element (`self`: its own link, or -1); -1 after an error or for a main element.
  int resolveHost(int s, Role role, const std::string& host, const std::string& who, const SourceMark& mark,
                  const std::string& element, int self);
  /// The default host of scope `s`: its include entry's `host`, resolved in the including module's scope.
  void defaultHost(int s);

  // Links, joints, names, ground, allowed contacts, payloads (flatten.cpp).
  /// The hosts and inertia checks of the links of scope `s`.
  void linkHostsAndInertia(int s);
  /// Joint `j` of scope `s`, checked and added (a library joint expanded into revolutes).
  void flattenJoint(int s, const Joint& j);
  /// Names made by library expansion ("J~1", "J~x") must not collide with written ones.
  void checkGlobalNames();
  /// The ground: a link of the top module.
  void resolveGround();
  /// The allowed contacts of scope `s`, both ends resolved like joint ports.
  void flattenContacts(int s);
  /// The scene's payloads, each at its port in the top module's scope (by default the flange).
  void flattenPayloads();
  /// Payload `p` at `r`, its inertia checked.
  void addPayload(const Payload& p, const Resolved& r);

  // Transmission elements (flatten_transmission.cpp).
  /// Each gear's axis and centre in its link frame (from the joint that carries it when not written); rotors checked to turn.
  void gearBodies();
  /// The gear meshes of scope `s`: both gear bodies resolved, of the kind the mesh needs.
  void flattenMeshes(int s);
  /// The springs of scope `s`: ends resolved like joint ports, torsional ones on a joint of the same module.
  void flattenSprings(int s);

  const Scene& scene_;                                               ///< what is flattened
  const LevelOverrides& overrides_;                                  ///< module path -> level
  std::map<int, int> default_host_;                                  ///< scope -> its include entry's resolved host (-1: reported bad)
  FlatGraph graph_;                                                  ///< the result, built pass by pass
  std::vector<Scope> scopes_;                                        ///< every module, depth first, the top first
  std::vector<Diagnostic> errors_, warnings_;                        ///< every problem found
  std::map<int, std::map<std::string, size_t>> port_index_;          ///< flat link -> port name -> index in its ports
  std::map<std::string, std::string> child_of_;                      ///< full port name -> joint whose child it is
  std::map<std::pair<int, std::string>, std::string> gateway_user_;  ///< gateway -> joint connecting it from outside
  std::set<std::pair<std::string, std::string>> reported_pairs_;     ///< joint pairs already reported as double connections
  std::set<std::string> reported_dup_links_, reported_dup_joints_;   ///< names already reported as duplicates
};

}  // namespace rs::detail
