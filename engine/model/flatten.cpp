// flatten() (graph.hpp): a Scene resolved module by module into one FlatGraph, or every problem
// found. Scopes with their names checked, levels, references ("link", "link.port",
// "sub.gateway") under encapsulation, hosts of transmission elements, links (inertia checks),
// joints (library joints expanded), the ground, allowed contacts and payloads. The gear bodies,
// gear meshes and springs are in flatten_transmission.cpp (the Flattener: flatten_detail.hpp).
//
// [SECTION] the passes in order; scopes and levels
// [SECTION] references and hosts
// [SECTION] links, joints, names, ground
// [SECTION] allowed contacts and payloads
#include "engine/model/flatten_detail.hpp"

#include "engine/model/library_modules.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rs {

namespace detail {

// " (did you mean 'x'?)" or "".
std::string Flattener::hint(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string s = didYouMean(word, candidates);
  return s.empty() ? std::string() : " (did you mean '" + s + "'?)";
}

std::string Flattener::quotedList(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out;
}

bool Flattener::validName(const std::string& name) {
  return !name.empty() && name.find('.') == std::string::npos && name.find('/') == std::string::npos;
}

// ----------------------------------------------------------------------------------------
// [SECTION] the passes in order; scopes and levels
// ----------------------------------------------------------------------------------------

FlatGraph Flattener::run() {
  buildScope(scene_.top, -1, "");
  assignLevels();
  for (size_t s = 0; s < scopes_.size(); ++s)
    for (const std::string& gw : scopes_[s].gateway_names) {
      const std::optional<Resolved> r = resolveGateway(static_cast<int>(s), gw);
      if (r) graph_.modules[s].gateways.push_back(r->port);
    }
  for (size_t s = 0; s < scopes_.size(); ++s) defaultHost(static_cast<int>(s));
  for (size_t s = 0; s < scopes_.size(); ++s) linkHostsAndInertia(static_cast<int>(s));
  for (size_t s = 0; s < scopes_.size(); ++s)
    for (const Joint& j : scopes_[s].module->joints) flattenJoint(static_cast<int>(s), j);
  checkGlobalNames();
  gearBodies();
  for (size_t s = 0; s < scopes_.size(); ++s) flattenMeshes(static_cast<int>(s));
  for (size_t s = 0; s < scopes_.size(); ++s) flattenSprings(static_cast<int>(s));
  for (size_t s = 0; s < scopes_.size(); ++s) flattenContacts(static_cast<int>(s));
  flattenPayloads();
  resolveGround();
  if (!errors_.empty()) throw SceneError(errors_);
  std::vector<Diagnostic> warnings = scene_.warnings;
  warnings.insert(warnings.end(), warnings_.begin(), warnings_.end());
  graph_.warnings = std::move(warnings);
  return std::move(graph_);
}

// ---- scopes: modules, links and ports, with their names checked
void Flattener::buildScope(const Module& m, int parent, const std::string& path) {
  const int idx = static_cast<int>(scopes_.size());
  Scope sc;
  sc.module = &m;
  sc.parent = parent;
  sc.path = path;
  sc.prefix = path.empty() ? "" : path + "/";
  sc.display = path.empty() ? (m.name.empty() ? std::string("top") : m.name) : path;
  scopes_.push_back(sc);
  FlatModule fm;
  fm.path = path;
  fm.parent = parent;
  fm.mark = m.mark;
  graph_.modules.push_back(fm);
  const std::string prefix = scopes_[idx].prefix;
  const std::string where = "module '" + scopes_[idx].display + "'";

  for (const Link& l : m.links) {
    const std::string full = prefix + l.name;
    const std::string el = "link " + full;
    if (!validName(l.name)) {
      error(l.mark, el, "link name '" + l.name + "' in " + where + " must be non-empty without '.' or '/'");
      continue;
    }
    if (scopes_[idx].links.count(l.name)) {
      error(l.mark, el, "duplicate link name '" + l.name + "' in " + where);
      reported_dup_links_.insert(full);
      continue;
    }
    FlatLink fl;
    fl.name = full;
    fl.module = idx;
    fl.role = l.role;
    fl.has_inertia = l.has_inertia;
    fl.inertia = l.inertia;
    fl.ports = l.ports;
    fl.visuals = l.visuals;
    fl.collisions = l.collisions;
    fl.gear = l.gear;
    fl.motor = l.motor;
    fl.mark = l.mark;
    std::map<std::string, size_t> port_index;  // name -> its first port, for resolveRef
    for (size_t i = 0; i < l.ports.size(); ++i) {
      const Port& p = l.ports[i];
      if (!validName(p.name))
        error(p.mark, "port " + full + "." + p.name,
              "port name '" + p.name + "' of link '" + full + "' must be non-empty without '.' or '/'");
      else if (!port_index.emplace(p.name, i).second)
        error(p.mark, "port " + full + "." + p.name, "duplicate port name '" + p.name + "' on link '" + full + "'");
    }
    port_index_[static_cast<int>(graph_.links.size())] = std::move(port_index);
    scopes_[idx].links[l.name] = static_cast<int>(graph_.links.size());
    graph_.links.push_back(std::move(fl));
  }

  std::set<std::string> joint_names;
  for (const Joint& j : m.joints) {
    const std::string full = prefix + j.name;
    if (!validName(j.name))
      error(j.mark, "joint " + full,
            "joint name '" + j.name + "' in " + where + " must be non-empty without '.' or '/'");
    else if (!joint_names.insert(j.name).second) {
      error(j.mark, "joint " + full, "duplicate joint name '" + j.name + "' in " + where);
      reported_dup_joints_.insert(full);
    }
  }

  for (const Gateway& g : m.gateways) {
    const std::string full = prefix + g.name;
    if (!validName(g.name)) {
      error(g.mark, "gateway " + full,
            "gateway name '" + g.name + "' in " + where + " must be non-empty without '.' or '/'");
      continue;
    }
    if (scopes_[idx].gateways.count(g.name)) {
      error(g.mark, "gateway " + full, "duplicate gateway name '" + g.name + "' in " + where);
      continue;
    }
    scopes_[idx].gateways[g.name] = &g;
    scopes_[idx].gateway_names.push_back(g.name);
  }

  for (const Module& sub : m.modules) {
    const std::string sub_path = prefix + sub.name;
    if (!validName(sub.name)) {
      error(sub.mark, "module " + sub_path,
            "module name '" + sub.name + "' in " + where + " must be non-empty without '.' or '/'");
      continue;
    }
    if (scopes_[idx].subs.count(sub.name)) {
      error(sub.mark, "module " + sub_path, "duplicate module name '" + sub.name + "' in " + where);
      continue;
    }
    if (scopes_[idx].links.count(sub.name)) {
      // "X.y" would be ambiguous between a port of link X and a gateway of module X.
      error(sub.mark, "module " + sub_path,
            "module name '" + sub.name + "' in " + where + " is also the name of a link of that module");
      continue;
    }
    scopes_[idx].subs[sub.name] = static_cast<int>(scopes_.size());
    buildScope(sub, idx, sub_path);
  }
}

// ---- levels: override, else own, else the parent's (the top defaults to high)
void Flattener::assignLevels() {
  std::map<int, Level> forced;
  std::vector<std::string> candidates;
  for (const Scope& s : scopes_)
    if (!s.path.empty()) candidates.push_back(s.path);
  if (!scene_.top.name.empty()) candidates.push_back(scene_.top.name);
  for (const auto& [key, level] : overrides_) {
    int found = -1;
    for (size_t i = 0; i < scopes_.size() && found < 0; ++i)
      if (!key.empty() && scopes_[i].path == key) found = static_cast<int>(i);
    if (found < 0 && (key.empty() || key == scene_.top.name)) found = 0;
    if (found < 0) {
      error({}, "level override " + key,
            "level override names unknown module '" + key + "'" + hint(key, candidates) +
                "; modules: " + quotedList(candidates));
      continue;
    }
    forced[found] = level;
  }
  for (size_t i = 0; i < scopes_.size(); ++i) {
    const Scope& s = scopes_[i];
    Level level = s.parent < 0 ? Level::High : graph_.modules[s.parent].level;
    if (s.module->level) level = *s.module->level;
    if (auto it = forced.find(static_cast<int>(i)); it != forced.end()) level = it->second;
    graph_.modules[i].level = level;
  }
}

// ----------------------------------------------------------------------------------------
// [SECTION] references and hosts
// ----------------------------------------------------------------------------------------

// ---- references: "link", "link.port" or "sub.gateway", in the scope of one module
//      `who` names the referring element ("joint 'j3'"), `what` the field ("parent").
std::optional<Flattener::Resolved> Flattener::resolveRef(int s, const std::string& ref, const std::string& who, const std::string& what,
                                                         const SourceMark& mark, const std::string& element) {
  const std::string head = who + " " + what + " '" + ref + "'";
  std::vector<std::string> parts;
  {
    std::string cur;
    for (char c : ref) {
      if (c == '.') {
        parts.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    parts.push_back(cur);
  }
  if (std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); })) {
    error(mark, element, head + " is malformed: write \"link\", \"link.port\" or \"module.gateway\"");
    return std::nullopt;
  }
  const Scope& sc = scopes_[s];
  if (auto it = sc.links.find(parts[0]); it != sc.links.end()) {
    const FlatLink& link = graph_.links[it->second];
    Resolved r;
    r.link = it->second;
    if (parts.size() == 1) {
      r.port = link.name;
      return r;
    }
    if (parts.size() > 2) {
      error(mark, element, head + " has too many parts: a port is named \"link.port\"");
      return std::nullopt;
    }
    // By name through the link's index (a scan of its ports per reference is quadratic in
    // a link with many ports); the names are listed only for the error.
    const auto& index = port_index_.at(it->second);
    if (auto p = index.find(parts[1]); p != index.end()) {
      r.pose = link.ports[p->second].pose;
      r.port = link.name + "." + parts[1];
      return r;
    }
    std::vector<std::string> names;
    for (const Port& p : link.ports) names.push_back(p.name);
    error(mark, element,
          head + ": link '" + link.name + "' has no port '" + parts[1] + "'" + hint(parts[1], names) +
              "; its ports: " + quotedList(names));
    return std::nullopt;
  }
  if (auto it = sc.subs.find(parts[0]); it != sc.subs.end()) {
    const int sub = it->second;
    const Scope& ss = scopes_[sub];
    const std::string gws = "gateways of module '" + ss.display + "': " + quotedList(ss.gateway_names);
    if (parts.size() == 1) {
      error(mark, element,
            head + " names module '" + ss.display + "', not a port; connect to one of its gateways (" + gws + ")");
      return std::nullopt;
    }
    const bool is_gateway = ss.gateways.count(parts[1]) > 0;
    if (is_gateway && parts.size() == 2) return resolveGateway(sub, parts[1]);
    // Anything else names an inner element: the outside sees only the gateways.
    std::string inner;
    if (is_gateway)
      inner = "'" + ref.substr(parts[0].size() + 1) + "' behind gateway '" + parts[1] + "'";
    else if (ss.links.count(parts[1]))
      inner = parts.size() == 2 ? "link '" + parts[1] + "'"
                                : "port '" + ref.substr(parts[0].size() + 1) + "' of link '" + parts[1] + "'";
    else if (ss.subs.count(parts[1]))
      inner = "module '" + scopes_[ss.subs.at(parts[1])].display + "'";
    else if (std::any_of(ss.module->joints.begin(), ss.module->joints.end(),
                         [&](const Joint& j) { return j.name == parts[1]; }))
      inner = "joint '" + parts[1] + "'";
    if (!inner.empty()) {
      error(mark, element,
            head + " reaches inside module '" + ss.display + "' to its inner " + inner +
                "; from outside only its gateways may be named (" + gws + ")");
    } else {
      error(mark, element,
            head + ": module '" + ss.display + "' has no gateway '" + parts[1] + "'" +
                hint(parts[1], ss.gateway_names) + " (" + gws + ")");
    }
    return std::nullopt;
  }
  std::vector<std::string> names;
  for (const auto& [n, i] : sc.links) names.push_back(n);
  for (const auto& [n, i] : sc.subs) names.push_back(n);
  error(mark, element,
        head + ": '" + parts[0] + "' is neither a link nor a sub-module of module '" + sc.display + "'" +
            hint(parts[0], names));
  return std::nullopt;
}

// A gateway, resolved once (its errors are reported once, at the gateway).
std::optional<Flattener::Resolved> Flattener::resolveGateway(int s, const std::string& name) {
  if (auto it = scopes_[s].memo.find(name); it != scopes_[s].memo.end()) return it->second;
  const Gateway* g = scopes_[s].gateways.at(name);
  const std::string full = scopes_[s].prefix + g->name;
  std::optional<Resolved> r = resolveRef(s, g->port, "gateway '" + full + "'", "port", g->mark, "gateway " + full);
  if (r) r->gateways.insert(r->gateways.begin(), {s, name});
  scopes_[s].memo[name] = r;
  return r;
}

// Host of a transmission element: any reference in scope; its link must be a main link.
int Flattener::resolveHost(int s, Role role, const std::string& host, const std::string& who, const SourceMark& mark,
                           const std::string& element, int self) {
  if (role == Role::Main) {
    if (!host.empty()) error(mark, element, who + " is a main element; only transmission elements name a host");
    return -1;
  }
  if (host.empty()) {
    // The include entry's `host` of this module or of a module around it.
    for (int t = s; t >= 0; t = scopes_[t].parent)
      if (auto it = default_host_.find(t); it != default_host_.end()) return it->second;
    error(mark, element,
          who + " is a transmission element but names no host (the main link that carries it); give it `host:`, "
                "or give the module's include entry a `host:`");
    return -1;
  }
  const std::optional<Resolved> r = resolveRef(s, host, who, "host", mark, element);
  if (!r) return -1;
  const FlatLink& h = graph_.links[r->link];
  if (r->link == self) {
    error(mark, element, who + " names itself as its host");
    return -1;
  }
  if (h.role != Role::Main) {
    error(mark, element,
          who + " host '" + host + "' is the transmission link '" + h.name + "'; a host must be a main link");
    return -1;
  }
  return r->link;
}

// ---- default hosts: an include entry's `host`, resolved in the including module's scope
void Flattener::defaultHost(int s) {
  const Scope& sc = scopes_[s];
  if (sc.module->host.empty()) return;
  const std::string who = "module '" + sc.display + "'";
  const std::string element = "module " + sc.display;
  if (sc.parent < 0) {
    error(sc.module->host_mark, element, who + " is the top module; only an include entry may give a default host");
    return;
  }
  const std::optional<Resolved> r =
      resolveRef(sc.parent, sc.module->host, who, "default host", sc.module->host_mark, element);
  if (!r) {
    default_host_[s] = -1;  // reported once here, not again at every element
    return;
  }
  const FlatLink& h = graph_.links[r->link];
  if (h.role != Role::Main) {
    error(sc.module->host_mark, element,
          who + " default host '" + sc.module->host + "' is the transmission link '" + h.name +
              "'; a host must be a main link");
    default_host_[s] = -1;
    return;
  }
  default_host_[s] = r->link;
}

// ----------------------------------------------------------------------------------------
// [SECTION] links, joints, names, ground
// ----------------------------------------------------------------------------------------

// ---- links: hosts and inertia checks
void Flattener::linkHostsAndInertia(int s) {
  std::set<std::string> done;  // a duplicate name was reported already; check the first link only
  for (const Link& l : scopes_[s].module->links) {
    auto it = scopes_[s].links.find(l.name);
    if (it == scopes_[s].links.end() || !done.insert(l.name).second) continue;
    const int idx = it->second;
    const std::string full = graph_.links[idx].name;
    const std::string who = "link '" + full + "'";
    graph_.links[idx].host = resolveHost(s, l.role, l.host, who, l.mark, "link " + full, idx);
    if (l.has_inertia) {
      const std::string problem = inertiaProblem(l.inertia);
      if (!problem.empty()) {
        if (l.inertia_check_warn)
          warnings_.push_back({l.mark, "link " + full, who + ": " + problem + " (accepted: inertia_check is warn)"});
        else
          error(l.mark, "link " + full, who + ": " + problem);
      }
    }
  }
}

// ---- joints
void Flattener::flattenJoint(int s, const Joint& j) {
  const Scope& sc = scopes_[s];
  const std::string full = sc.prefix + j.name;
  const std::string el = "joint " + full;
  const std::string who = "joint '" + full + "'";
  const size_t errors_before = errors_.size();

  const std::optional<Resolved> parent = resolveRef(s, j.parent, who, "parent", j.mark, el);
  const std::optional<Resolved> child = resolveRef(s, j.child, who, "child", j.mark, el);

  FlatJoint fj;
  fj.name = full;
  fj.module = s;
  fj.type = j.type;
  fj.role = j.role;
  fj.host = resolveHost(s, j.role, j.host, who, j.mark, el, -1);
  fj.pitch = j.pitch;
  fj.limits = j.limits;
  fj.initial = j.initial;
  fj.mark = j.mark;
  if (j.friction) {
    fj.friction = *j.friction;
    if (!(fj.friction.viscous >= 0.0 && fj.friction.coulomb >= 0.0 && fj.friction.smoothing > 0.0 &&
          std::isfinite(fj.friction.viscous) && std::isfinite(fj.friction.coulomb) && std::isfinite(fj.friction.smoothing)))
      error(j.mark, el, who + " friction: viscous and coulomb must not be negative, smoothing must be positive");
  }
  fj.actuation = j.actuation.value_or(j.role == Role::Main ? Actuation::Direct : Actuation::Passive);
  if (j.actuation == Actuation::Motor && j.role != Role::Transmission)
    error(j.mark, el, who + " has actuation 'motor', which is for transmission joints (a motor's rotor joint)");
  if (j.actuation == Actuation::Transmission && j.role != Role::Main)
    error(j.mark, el, who + " has actuation 'transmission', which is for main joints driven through a transmission");

  const bool uses_axis =
      j.type == JointType::Revolute || j.type == JointType::Prismatic || j.type == JointType::Screw;
  fj.axis = j.axis;
  if (uses_axis) {
    const double n = j.axis.norm();
    if (!j.axis.allFinite() || !(n > 1e-12)) {
      std::ostringstream msg;
      msg << who << " axis [" << j.axis.x() << ", " << j.axis.y() << ", " << j.axis.z()
          << "] must be a finite, non-zero vector";
      error(j.mark, el, msg.str());
    } else if (std::abs(n - 1.0) > 1e-15) {
      fj.axis = j.axis / n;  // normalised; a unit axis is kept bit for bit
    }
  }
  if (j.type != JointType::Screw && j.pitch != 0.0)
    error(j.mark, el, who + " has a pitch, which only screw joints have");
  if (!std::isfinite(j.pitch)) error(j.mark, el, who + " pitch must be finite");
  if (!std::isfinite(j.initial)) error(j.mark, el, who + " initial value must be finite");
  const JointLimits& lim = j.limits;
  if (std::isnan(lim.lower) || std::isnan(lim.upper) || std::isnan(lim.velocity) || std::isnan(lim.effort))
    error(j.mark, el, who + " has a limit that is not a number");
  else if (lim.lower > lim.upper)
    error(j.mark, el,
          who + " lower limit " + std::to_string(lim.lower) + " exceeds upper limit " + std::to_string(lim.upper));
  if (lim.velocity < 0 || lim.effort < 0) error(j.mark, el, who + " velocity and effort limits must not be negative");

  if (parent && child) {
    if (parent->link == child->link)
      error(j.mark, el, who + " connects link '" + graph_.links[parent->link].name + "' to itself");
    // A port is the child of at most one joint.
    if (auto it = child_of_.find(child->port); it != child_of_.end()) {
      error(j.mark, el,
            "port '" + child->port + "' connected twice: it is the child of joints '" + it->second + "' and '" +
                full + "'");
      reported_pairs_.insert({it->second, full});
    } else {
      child_of_[child->port] = full;
    }
    // A gateway is connected at most once from outside its module.
    std::set<std::pair<int, std::string>> seen;
    for (const Resolved* r : {&*parent, &*child})
      for (const auto& gw : r->gateways) {
        if (!seen.insert(gw).second) continue;
        const std::string gw_name = scopes_[gw.first].display + "." + gw.second;
        auto [it, fresh] = gateway_user_.emplace(gw, full);
        if (!fresh && it->second != full && !reported_pairs_.count({it->second, full})) {
          error(j.mark, el,
                "gateway '" + gw_name + "' connected twice from outside module '" + scopes_[gw.first].display +
                    "': by joints '" + it->second + "' and '" + full + "'");
          reported_pairs_.insert({it->second, full});
        }
      }
    fj.parent_link = parent->link;
    fj.parent_port = parent->pose;
    fj.child_link = child->link;
    fj.child_port = child->pose;
    fj.parent_port_name = parent->port;
    fj.child_port_name = child->port;
  }
  if (errors_.size() != errors_before || !parent || !child) return;
  if (isLibraryJoint(j.type))
    expandLibraryJoint(fj, graph_);
  else
    graph_.joints.push_back(std::move(fj));
}

// Names made by library expansion ("J~1", "J~x") must not collide with written ones.
void Flattener::checkGlobalNames() {
  std::map<std::string, const FlatLink*> links;
  for (const FlatLink& l : graph_.links) {
    auto [it, fresh] = links.emplace(l.name, &l);
    if (!fresh && !reported_dup_links_.count(l.name))
      error(l.mark, "link " + l.name,
            "link name '" + l.name + "' is used twice (a library joint's intermediate link has this name)");
  }
  std::map<std::string, const FlatJoint*> joints;
  for (const FlatJoint& j : graph_.joints) {
    auto [it, fresh] = joints.emplace(j.name, &j);
    if (!fresh && !reported_dup_joints_.count(j.name))
      error(j.mark, "joint " + j.name,
            "joint name '" + j.name + "' is used twice (a library joint's revolute has this name)");
  }
}

void Flattener::resolveGround() {
  const SourceMark mark =
      scene_.ground_mark.file.empty() && scene_.ground_mark.line == 0 ? scene_.top.mark : scene_.ground_mark;
  std::vector<std::string> names;
  for (const auto& [n, i] : scopes_[0].links) names.push_back(n);
  if (scene_.ground.empty()) {
    error(mark, "ground",
          "the scene names no ground link (add 'ground: LINK' naming one of " + quotedList(names) + ")");
    return;
  }
  auto it = scopes_[0].links.find(scene_.ground);
  if (it == scopes_[0].links.end()) {
    error(mark, "ground",
          "ground link '" + scene_.ground + "' is not a link of the top module '" + scopes_[0].display + "'" +
              hint(scene_.ground, names));
    return;
  }
  graph_.ground = it->second;
}

// ----------------------------------------------------------------------------------------
// [SECTION] allowed contacts and payloads
// ----------------------------------------------------------------------------------------

// ---- allowed contacts: both ends resolved like joint ports
void Flattener::flattenContacts(int s) {
  const Scope& sc = scopes_[s];
  for (const AllowedContact& c : sc.module->allowed_contacts) {
    const std::string who = "allowed contact '" + c.a + "' – '" + c.b + "'";
    const std::string el = "allowed contact in module " + sc.display;
    const std::optional<Resolved> a = resolveRef(s, c.a, who, "a", c.mark, el);
    const std::optional<Resolved> b = resolveRef(s, c.b, who, "b", c.mark, el);
    if (!a || !b) continue;
    if (a->link == b->link) {
      error(c.mark, el, who + " names link '" + graph_.links[a->link].name + "' twice");
      continue;
    }
    graph_.allowed_contacts.push_back({a->link, b->link, c.reason, c.mark});
  }
}

// ---- payloads: each at its port in the top module's scope, by default the flange (the top
//      module's gateway `flange`, else `tool`, else its only gateway)
void Flattener::flattenPayloads() {
  std::set<std::string> names;
  for (const Payload& p : scene_.payloads) {
    const std::string el = "payload " + p.name;
    const std::string who = "payload '" + p.name + "'";
    if (!validName(p.name) || p.name == "none") {
      error(p.mark, el, "payload name '" + p.name + "' must be non-empty without '.' or '/', and not 'none'");
      continue;
    }
    if (!names.insert(p.name).second) {
      error(p.mark, el, "duplicate payload name '" + p.name + "'");
      continue;
    }
    const Scope& top = scopes_[0];
    std::string port = p.port;
    if (port.empty()) {
      for (const char* g : {"flange", "tool"})
        if (port.empty() && top.gateways.count(g)) port = g;
      if (port.empty() && top.gateway_names.size() == 1) port = top.gateway_names[0];
      if (port.empty()) {
        error(p.mark, el,
              who + " names no port and the scene's top module has no gateway `flange` or `tool` (nor a single "
                    "gateway) to mount it on; give `port: LINK.PORT`");
        continue;
      }
    }
    // A gateway of the top module stands for the port it names; else a reference in its scope.
    const std::optional<Resolved> r =
        top.gateways.count(port) ? resolveGateway(0, port) : resolveRef(0, port, who, "port", p.mark, el);
    if (r) addPayload(p, *r);
  }
}

void Flattener::addPayload(const Payload& p, const Resolved& r) {
  FlatPayload fp;
  fp.name = p.name;
  fp.link = r.link;
  fp.port = r.pose;
  fp.port_name = r.port;
  fp.inertia = p.inertia;
  fp.mark = p.mark;
  const std::string problem = p.inertia.I_com.isZero(0.0) && p.inertia.mass > 0.0 ? "" : inertiaProblem(p.inertia);
  if (!problem.empty()) {
    error(p.mark, "payload " + p.name, "payload '" + p.name + "': " + problem);
    return;
  }
  graph_.payloads.push_back(fp);
}

}  // namespace detail

FlatGraph flatten(const Scene& scene, const LevelOverrides& overrides) {
  detail::Flattener f(scene, overrides);
  return f.run();
}

}  // namespace rs
