// Scene files, the loader (scene_io.hpp): transmission elements and what loads the joints. Gears
// and motors of links, gear meshes (spur, internal, bevel, rack, belt, chain, with efficiencies),
// springs (linear, gas with its table, torsional), friction, drives (catalogue ids) and the
// scene's payloads. Members of the Loader (scene_load_detail.hpp).
#include "engine/model/scene_load_detail.hpp"

#include <cmath>
#include <utility>

namespace rs {

using yamlutil::formatNumber;
using yamlutil::MapView;
using yamlutil::Reader;

namespace {

const std::vector<std::string> kPayloadKeys = {"name", "port", "mass", "com", "inertia"};
const std::vector<std::string> kFrictionKeys = {"viscous", "coulomb", "smoothing"};
const std::vector<std::string> kGearKeys = {"teeth", "module", "pitch_radius", "rack", "axis", "center", "face_width"};
const std::vector<std::string> kMotorKeys = {"rotor_inertia", "friction"};
const std::vector<std::string> kGearMeshKeys = {"name", "type", "a", "b", "crossed", "center_distance", "efficiency",
                                                "reverse_efficiency"};
const std::vector<std::string> kSpringKeys = {"name",    "type",      "a",    "b",        "joint",   "stiffness", "damping",
                                              "rest_length", "rest", "rest_deg", "preload", "table", "host"};
const std::vector<std::string> kSpringTableKeys = {"length", "force"};
const std::vector<std::string> kSpringTypeNames = {"linear", "gas", "torsional"};
// A drive: the catalogue components of one joint (engine/design/catalog.hpp), ids as the catalogue spells them.
const std::vector<std::string> kDriveKeys = {"joint", "motor", "reducer", "bearing", "ratio"};

const std::vector<std::string> kMeshTypeNames = {"spur", "internal", "bevel", "rack", "belt", "chain"};

}  // namespace

namespace detail {

// payloads: [{name, port, mass, com, inertia}, ...]: rigid bodies a motion may carry, their
// inertia in the port frame (omit `inertia` for a point mass).
void Loader::readPayloads(Reader& r, const yamlutil::Node& list, Scene& scene, const std::string& element) {
  if (!list.isSequence()) {
    r.error(list, element, "payloads must be a list of {name, port, mass, com, inertia}");
    return;
  }
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string of = "payload '" + peekName(list[i]) + "'";
    const std::string el = "payload " + peekName(list[i]);
    MapView v(r, list[i], kPayloadKeys, of, el);
    if (!v.ok()) continue;
    Payload p;
    p.mark = r.mark(list[i]);
    if (auto s = requiredString(r, v, "name", of, el)) p.name = *s;
    if (p.name == "none") r.error(*v.find("name"), el, "'none' means no payload; give the payload another name");
    for (const Payload& other : scene.payloads)
      if (other.name == p.name && !p.name.empty()) r.error(list[i], el, "duplicate payload name '" + p.name + "'");
    if (const yamlutil::Node* n = v.find("port"))
      if (auto s = r.string(*n, "port of " + of, el)) p.port = *s;
    const size_t before = r.errorCount();
    if (const yamlutil::Node* n = v.find("mass")) {
      if (auto m = positive(r, *n, "mass of " + of, el)) p.inertia.mass = *m;
    } else {
      r.error(list[i], el, of + " has no mass");
    }
    if (const yamlutil::Node* n = v.find("com"))
      if (auto c = r.position(*n, "com of " + of, el)) p.inertia.com = *c;
    const yamlutil::Node* inertia = v.find("inertia");
    if (inertia) {
      // [ixx iyy izz ixy ixz iyz] about the centre of mass, port axes.
      if (auto I = r.numbers(*inertia, 6, "inertia of " + of + " [ixx iyy izz ixy ixz iyz]", el)) {
        const auto& x = *I;
        p.inertia.I_com << x[0], x[3], x[4], x[3], x[1], x[5], x[4], x[5], x[2];
      }
    }
    if (inertia && r.errorCount() == before) {
      const std::string problem = inertiaProblem(p.inertia);
      if (!problem.empty()) r.error(*inertia, el, of + ": " + problem);
    }
    scene.payloads.push_back(std::move(p));
  }
}

// friction: {viscous, coulomb, smoothing}: τ_f = c q̇ + F_c tanh(q̇ / ω_s).
std::optional<Friction> Loader::readFriction(Reader& r, const yamlutil::Node& n, const std::string& of, const std::string& el) {
  const std::string fof = "friction of " + of;
  MapView v(r, n, kFrictionKeys, fof, el);
  if (!v.ok()) return std::nullopt;
  Friction f;
  const size_t before = r.errorCount();
  for (const auto& [key, out] : {std::pair<const char*, double*>{"viscous", &f.viscous}, {"coulomb", &f.coulomb}}) {
    if (const yamlutil::Node* x = v.find(key)) {
      if (auto val = r.number(*x, std::string(key) + " of " + fof, el)) {
        if (*val < 0.0) r.error(*x, el, std::string(key) + " of " + fof + " must not be negative, got " + formatNumber(*val));
        else *out = *val;
      }
    }
  }
  if (const yamlutil::Node* x = v.find("smoothing"))
    if (auto w = positive(r, *x, "smoothing of " + fof, el)) f.smoothing = *w;
  if (r.errorCount() != before) return std::nullopt;
  return f;
}

// gear: {teeth, module} | {pitch_radius[, teeth]} | {rack: true[, module]}, with optional axis and center.
std::optional<GearSpec> Loader::readGear(Reader& r, const yamlutil::Node& n, const std::string& of, const std::string& el) {
  const std::string gof = "gear of " + of;
  MapView v(r, n, kGearKeys, gof, el);
  if (!v.ok()) return std::nullopt;
  GearSpec g;
  const size_t before = r.errorCount();
  if (const yamlutil::Node* x = v.find("rack"))
    if (auto b = readBool(r, *x, "rack of " + gof, el)) g.rack = *b;
  if (const yamlutil::Node* x = v.find("teeth")) {
    if (auto z = r.number(*x, "teeth of " + gof, el)) {
      if (!(*z >= 1.0) || *z != std::floor(*z) || *z > 1e6)
        r.error(*x, el, "teeth of " + gof + " must be a positive whole number, got " + formatNumber(*z));
      else
        g.teeth = static_cast<int>(*z);
    }
  }
  if (const yamlutil::Node* x = v.find("module"))
    if (auto m = positive(r, *x, "module of " + gof, el)) g.module = *m;
  if (const yamlutil::Node* x = v.find("pitch_radius"))
    if (auto p = positive(r, *x, "pitch_radius of " + gof, el)) g.pitch_radius = *p;
  if (const yamlutil::Node* x = v.find("axis")) {
    if (auto a = r.vec3(*x, "axis of " + gof, el)) {
      const double len = a->norm();
      if (!(len > 1e-12))
        r.error(*x, el, "axis of " + gof + " is zero; give a direction such as [0, 0, 1]");
      else
        g.axis = std::abs(len - 1.0) > 1e-15 ? Vec3(*a / len) : *a;  // unit axes kept bit for bit
    }
  }
  if (const yamlutil::Node* x = v.find("center"))
    if (auto c = r.position(*x, "center of " + gof, el)) g.center = *c;
  if (const yamlutil::Node* x = v.find("face_width"))
    if (auto b = positive(r, *x, "face_width of " + gof, el)) g.face_width = *b;
  if (r.errorCount() != before) return std::nullopt;
  if (g.rack) {
    if (v.has("teeth") || v.has("pitch_radius"))
      r.error(n, el, gof + ": a rack has a pitch line, not a pitch circle; give no teeth or pitch_radius");
  } else if (v.has("module") && v.has("pitch_radius")) {
    r.error(n, el, gof + " gives both module and pitch_radius; give teeth and module, or pitch_radius");
  } else if (!v.has("pitch_radius") && !(v.has("teeth") && v.has("module"))) {
    r.error(n, el, gof + " needs teeth and module (pitch radius = module · teeth / 2), or pitch_radius");
  }
  if (r.errorCount() != before) return std::nullopt;
  return g;
}

// motor: {rotor_inertia}.
std::optional<MotorSpec> Loader::readMotor(Reader& r, const yamlutil::Node& n, const std::string& of, const std::string& el) {
  const std::string mof = "motor of " + of;
  MapView v(r, n, kMotorKeys, mof, el);
  if (!v.ok()) return std::nullopt;
  MotorSpec m;
  if (const yamlutil::Node* x = v.find("rotor_inertia")) {
    const auto i = r.number(*x, "rotor_inertia of " + mof, el);
    if (!i) return std::nullopt;
    if (!(*i >= 0.0)) {
      r.error(*x, el, "rotor_inertia of " + mof + " must not be negative, got " + formatNumber(*i));
      return std::nullopt;
    }
    m.rotor_inertia = *i;
  }
  if (const yamlutil::Node* x = v.find("friction")) m.friction = readFriction(r, *x, mof, el);
  return m;
}

// A gear mesh: {name, type, a, b} (+ crossed, center_distance for belts and chains).
void Loader::readGearMesh(Reader& r, const yamlutil::Node& node, Module& m, const std::string& prefix) {
  const std::string full = prefix + peekName(node);
  const std::string of = "mesh '" + full + "'";
  const std::string el = "mesh " + full;
  MapView v(r, node, kGearMeshKeys, of, el);
  if (!v.ok()) return;
  Mesh mesh;
  mesh.mark = r.mark(node);
  if (auto s = requiredString(r, v, "name", of, el)) mesh.name = *s;
  if (const yamlutil::Node* n = v.find("type")) {
    if (auto e = readEnum<MeshType>(r, *n, "mesh type", of, el, kMeshTypeNames, parseMeshType)) mesh.type = *e;
  } else {
    r.error(node, el, of + " has no type (" + joinNames(kMeshTypeNames) + ")");
  }
  if (auto s = requiredString(r, v, "a", of, el)) mesh.a = *s;
  if (auto s = requiredString(r, v, "b", of, el)) mesh.b = *s;
  const bool belt = mesh.type == MeshType::Belt || mesh.type == MeshType::Chain;
  if (const yamlutil::Node* n = v.find("crossed")) {
    if (!belt)
      r.error(*n, el, of + " has `crossed`, which only belts and chains have");
    else if (auto b = readBool(r, *n, "crossed of " + of, el))
      mesh.crossed = *b;
  }
  if (const yamlutil::Node* n = v.find("center_distance")) {
    if (!belt)
      r.error(*n, el, of + " has `center_distance`, which only belts and chains have (gears mesh at their pitch radii)");
    else if (auto d = positive(r, *n, "center_distance of " + of, el))
      mesh.center_distance = *d;
  }
  // efficiency η (a driving b) and reverse_efficiency η' (b driving a), each in (0, 1].
  for (const auto& [key, out] : {std::pair<const char*, std::optional<double>*>{"efficiency", &mesh.efficiency},
                                 {"reverse_efficiency", &mesh.reverse_efficiency}}) {
    if (const yamlutil::Node* n = v.find(key)) {
      if (auto x = r.number(*n, std::string(key) + " of " + of, el)) {
        if (!(*x > 0.0 && *x <= 1.0))
          r.error(*n, el, std::string(key) + " of " + of + " must lie in (0, 1], got " + formatNumber(*x));
        else
          *out = *x;
      }
    }
  }
  m.meshes.push_back(std::move(mesh));
}

// springs: {name, type: linear|gas|torsional, a, b | joint, stiffness, damping, rest_length | rest[_deg],
//           preload, table: {length: [...], force: [...]}, host}
void Loader::readSpring(Reader& r, const yamlutil::Node& node, Module& m, const std::string& prefix) {
  const std::string full = prefix + peekName(node);
  const std::string of = "spring '" + full + "'";
  const std::string el = "spring " + full;
  MapView v(r, node, kSpringKeys, of, el);
  if (!v.ok()) return;
  Spring sp;
  sp.mark = r.mark(node);
  if (auto n = requiredString(r, v, "name", of, el)) sp.name = *n;
  if (const yamlutil::Node* n = v.find("type")) {
    const auto t = r.string(*n, "spring type of " + of, el);
    if (t && *t == "linear") sp.type = SpringType::Linear;
    else if (t && *t == "gas") sp.type = SpringType::Gas;
    else if (t && *t == "torsional") sp.type = SpringType::Torsional;
    else if (t) r.error(*n, el, "unknown spring type '" + *t + "' of " + of + hint(*t, kSpringTypeNames) + "; spring types: " + joinNames(kSpringTypeNames));
  } else {
    r.error(node, el, of + " has no type (" + joinNames(kSpringTypeNames) + ")");
  }
  const bool torsional = sp.type == SpringType::Torsional;
  if (torsional) {
    if (auto j = requiredString(r, v, "joint", of, el)) sp.joint = *j;
    for (const char* key : {"a", "b", "rest_length", "table"})
      if (const yamlutil::Node* n = v.find(key)) r.error(*n, el, of + " is torsional: `" + key + "` belongs to linear and gas springs");
  } else {
    if (auto a = requiredString(r, v, "a", of, el)) sp.a = *a;
    if (auto b = requiredString(r, v, "b", of, el)) sp.b = *b;
    for (const char* key : {"joint", "rest", "rest_deg"})
      if (const yamlutil::Node* n = v.find(key)) r.error(*n, el, of + " acts between two ports: `" + key + "` belongs to torsional springs");
  }
  auto nonNegative = [&](const char* key, double& out) {
    if (const yamlutil::Node* n = v.find(key)) {
      if (auto x = r.number(*n, std::string(key) + " of " + of, el)) {
        if (*x < 0.0) r.error(*n, el, std::string(key) + " of " + of + " must not be negative, got " + formatNumber(*x));
        else out = *x;
      }
    }
  };
  nonNegative("stiffness", sp.stiffness);
  nonNegative("damping", sp.damping);
  if (const yamlutil::Node* n = v.find("preload")) {
    if (auto x = r.number(*n, "preload of " + of, el)) sp.preload = *x;
  }
  if (const yamlutil::Node* n = v.find("rest_length")) {
    if (auto x = r.number(*n, "rest_length of " + of, el)) sp.rest = *x;
  } else if (const yamlutil::Node* n = v.find("rest")) {
    if (auto x = r.angle(*n, "rest of " + of, el)) sp.rest = *x;
  } else if (const yamlutil::Node* n = v.find("rest_deg")) {
    if (auto x = r.angle(*n, "rest_deg of " + of, el, true)) sp.rest = *x;
  }
  if (sp.type == SpringType::Gas) {
    const yamlutil::Node* t = v.find("table");
    if (!t) {
      r.error(node, el, of + " is a gas spring: give `table: {length: [m...], force: [N...]}`");
    } else {
      MapView tv(r, *t, kSpringTableKeys, "table of " + of, el);
      if (tv.ok()) {
        auto list = [&](const char* key, std::vector<double>& out) {
          const yamlutil::Node* n = tv.find(key);
          if (!n || !n->isSequence()) {
            r.error(*t, el, "table of " + of + " needs a list `" + key + "`");
            return;
          }
          for (size_t i = 0; i < n->size(); ++i)
            if (auto x = r.number((*n)[i], std::string(key) + " of " + of, el)) out.push_back(*x);
        };
        list("length", sp.table_length);
        list("force", sp.table_force);
        if (sp.table_length.size() != sp.table_force.size() || sp.table_length.size() < 2)
          r.error(*t, el, "table of " + of + " needs at least two lengths and as many forces");
        for (size_t i = 1; i < sp.table_length.size(); ++i)
          if (!(sp.table_length[i] > sp.table_length[i - 1])) {
            r.error(*t, el, "table of " + of + ": lengths must increase strictly");
            break;
          }
      }
    }
  } else if (const yamlutil::Node* t = v.find("table")) {
    if (!torsional) r.error(*t, el, of + " is linear: a `table` belongs to gas springs (type: gas)");
  }
  if (const yamlutil::Node* n = v.find("host")) {
    if (auto h = r.string(*n, "host of " + of, el)) sp.host = *h;
  }
  m.springs.push_back(std::move(sp));
}

// A drive: {joint, motor, reducer, bearing, ratio}; the ids are checked against the catalogue by
// checkDrives (engine/design/sizing.hpp), the joint by sizingAxes.
void Loader::readDrive(Reader& r, const yamlutil::Node& node, Module& m, const std::string& prefix) {
  std::string joint;
  if (node.isMap() && node["joint"] && node["joint"].isScalar()) joint = node["joint"].scalar();
  const std::string of = "drive of joint '" + prefix + joint + "'";
  const std::string el = "drive " + prefix + joint;
  MapView v(r, node, kDriveKeys, of, el);
  if (!v.ok()) return;
  Drive d;
  d.mark = r.mark(node);
  if (auto s = requiredString(r, v, "joint", of, el)) d.joint = *s;
  auto id = [&](const char* key, std::string& out, SourceMark& mark) {
    if (const yamlutil::Node* n = v.find(key)) {
      if (auto s = r.string(*n, std::string(key) + " of " + of, el)) out = *s;
      mark = r.mark(*n);
    }
  };
  id("motor", d.motor, d.motor_mark);
  id("reducer", d.reducer, d.reducer_mark);
  id("bearing", d.bearing, d.bearing_mark);
  if (const yamlutil::Node* n = v.find("ratio"))
    if (auto x = positive(r, *n, "ratio of " + of, el)) d.ratio = *x;
  for (const Drive& other : m.drives)
    if (other.joint == d.joint && !d.joint.empty())
      r.error(node, el, "a second drive for joint '" + d.joint + "' (the first at line " + std::to_string(other.mark.line) + ")");
  m.drives.push_back(std::move(d));
}

}  // namespace detail

}  // namespace rs
