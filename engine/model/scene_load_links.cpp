// Scene files, the loader (scene_io.hpp): the graph's vertices and edges. Links (role, host,
// inertia checked, visual and collision shapes, gear and motor, ports at their poses), joints
// (type, axis, pitch, actuation, initial position, friction, limits in radians, degrees or
// metres), gateways and allowed contacts. Members of the Loader (scene_load_detail.hpp).
#include "engine/model/scene_load_detail.hpp"

#include "engine/exchange/cad_files.hpp"

#include <cmath>
#include <filesystem>

namespace rs {

namespace fs = std::filesystem;
using yamlutil::formatNumber;
using yamlutil::MapView;
using yamlutil::Reader;

namespace {

const std::vector<std::string> kContactKeys = {"a", "b", "reason"};
const std::vector<std::string> kLinkKeys = {"name",          "role", "host",  "mass", "com", "inertia",
                                            "inertia_check", "mesh", "collision", "ports", "gear", "motor"};
const std::vector<std::string> kPortKeys = {"name", "xyz", "rpy", "rpy_deg"};
// A shape of `mesh:` or `collision:`: a file (with its scale) or one primitive, at xyz/rpy.
const std::vector<std::string> kMeshKeys = {"file", "scale", "deflection", "box", "cylinder", "sphere", "xyz", "rpy", "rpy_deg"};
const std::vector<std::string> kJointKeys = {"name", "type", "parent",    "child",   "axis",        "pitch",
                                             "role", "host", "actuation", "initial", "initial_deg", "limits", "friction"};
const std::vector<std::string> kLimitKeys = {"lower", "upper", "lower_deg", "upper_deg", "velocity", "effort"};
const std::vector<std::string> kGatewayKeys = {"name", "port"};

const std::vector<std::string> kRoleNames = {"main", "transmission"};
const std::vector<std::string> kTypeNames = {"revolute", "prismatic", "screw", "fixed", "spherical", "universal"};
const std::vector<std::string> kActuationNames = {"direct", "transmission", "motor", "passive"};
const std::vector<std::string> kInertiaCheckNames = {"error", "warn"};

}  // namespace

namespace detail {

void Loader::readLink(Reader& r, const yamlutil::Node& node, Module& m, const std::string& prefix, const fs::path& dir) {
  const std::string full = prefix + peekName(node);
  const std::string of = "link '" + full + "'";
  const std::string el = "link " + full;
  MapView v(r, node, kLinkKeys, of, el);
  if (!v.ok()) return;
  Link l;
  l.mark = r.mark(node);
  if (auto s = requiredString(r, v, "name", of, el)) l.name = *s;
  if (const yamlutil::Node* n = v.find("role"))
    if (auto e = readEnum<Role>(r, *n, "role", of, el, kRoleNames, parseRole)) l.role = *e;
  if (const yamlutil::Node* n = v.find("host"))
    if (auto s = r.string(*n, "host of " + of, el)) l.host = *s;
  if (const yamlutil::Node* n = v.find("inertia_check")) {
    const auto s = r.string(*n, "inertia_check of " + of, el);
    if (s && *s == "warn")
      l.inertia_check_warn = true;
    else if (s && *s != "error")
      r.error(*n, el,
              "unknown inertia_check '" + *s + "' of " + of + hint(*s, kInertiaCheckNames) + "; write warn or error");
  }

  // Inertia: mass (required when com or inertia are given), com, tensor about the com.
  const yamlutil::Node* mass = v.find("mass");
  const yamlutil::Node* com = v.find("com");
  const yamlutil::Node* inertia = v.find("inertia");
  if (!mass && (com || inertia)) {
    r.error(com ? *com : *inertia, el, of + " gives com or inertia but no mass (omit all three for a massless link)");
  }
  bool inertia_ok = true;
  if (mass) {
    l.has_inertia = true;
    if (auto x = r.number(*mass, "mass of " + of, el)) {
      l.inertia.mass = *x;
      if (!(*x > 0.0) && !l.inertia_check_warn) {
        r.error(*mass, el,
                of + " mass must be positive, got " + formatNumber(*x) +
                    " (omit mass, com and inertia for a massless link)");
        inertia_ok = false;
      }
    } else {
      inertia_ok = false;
    }
    if (com) {
      if (auto c = r.position(*com, "com of " + of, el)) l.inertia.com = *c;
    }
    if (inertia) {
      // [ixx iyy izz ixy ixz iyz] is the symmetric tensor [[ixx ixy ixz] [ixy iyy iyz] [ixz iyz izz]].
      if (auto I = r.numbers(*inertia, 6, "inertia of " + of + " [ixx iyy izz ixy ixz iyz]", el)) {
        const auto& x = *I;
        l.inertia.I_com << x[0], x[3], x[4],  //
            x[3], x[1], x[5],                 //
            x[4], x[5], x[2];
      } else {
        inertia_ok = false;
      }
    }
    if (inertia_ok && !l.inertia_check_warn) {
      const std::string problem = inertiaProblem(l.inertia);
      if (!problem.empty())
        r.error(inertia ? *inertia : *mass, el,
                of + ": " + problem + " (inertia_check: warn accepts published data)");
    }
  }

  if (const yamlutil::Node* n = v.find("mesh")) l.visuals = readShapes(r, *n, "mesh", of, el, dir);
  if (const yamlutil::Node* n = v.find("collision")) l.collisions = readShapes(r, *n, "collision", of, el, dir);
  if (const yamlutil::Node* n = v.find("gear")) l.gear = readGear(r, *n, of, el);
  if (const yamlutil::Node* n = v.find("motor")) l.motor = readMotor(r, *n, of, el);
  if (const yamlutil::Node* n = v.find("ports")) {
    if (!n->isSequence()) {
      r.error(*n, el, "ports of " + of + " must be a list");
    } else {
      for (size_t i = 0; i < n->size(); ++i) {
        const yamlutil::Node pn = (*n)[i];
        const std::string pof = "port '" + peekName(pn) + "' of " + of;
        MapView pv(r, pn, kPortKeys, pof, el);
        if (!pv.ok()) continue;
        Port p;
        p.mark = r.mark(pn);
        if (auto s = requiredString(r, pv, "name", pof, el)) p.name = *s;
        p.pose = readPose(r, pv, el, pof);
        l.ports.push_back(std::move(p));
      }
    }
  }
  m.links.push_back(std::move(l));
}

// xyz and rpy | rpy_deg of a port or mesh.
SE3 Loader::readPose(Reader& r, const MapView& v, const std::string& element, const std::string& of) {
  SE3 T;
  if (const yamlutil::Node* n = v.find("xyz"))
    if (auto p = r.position(*n, "xyz of " + of, element)) T.p = *p;
  const yamlutil::Node* rad = v.find("rpy");
  const yamlutil::Node* deg = v.find("rpy_deg");
  if (rad && deg) {
    r.error(*deg, element, of + " gives both rpy and rpy_deg; give one");
  } else if (rad) {
    if (auto a = r.angles3(*rad, "rpy of " + of, element)) T.R = rotationFromRpy(*a);
  } else if (deg) {
    if (auto a = r.angles3(*deg, "rpy_deg of " + of, element, true)) T.R = rotationFromRpy(*a);
  }
  return T;
}

// `mesh:` or `collision:` (`key`): one shape (a map, or a path as shorthand) or a list of them.
std::vector<MeshRef> Loader::readShapes(Reader& r, const yamlutil::Node& n, const std::string& key, const std::string& of,
                                        const std::string& el, const fs::path& dir) {
  std::vector<MeshRef> out;
  if (!n.isSequence()) {
    if (auto m = readMesh(r, n, key + " of " + of, of, el, dir)) out.push_back(std::move(*m));
    return out;
  }
  if (n.size() == 0) r.error(n, el, key + " of " + of + " is an empty list (leave the key out for none)");
  for (size_t i = 0; i < n.size(); ++i)
    if (auto m = readMesh(r, n[i], key + " " + std::to_string(i + 1) + " of " + of, of, el, dir))
      out.push_back(std::move(*m));
  return out;
}

// One shape `mof` ("mesh 2 of link 'L1'"): {file, scale} or {box | cylinder | sphere}, at xyz/rpy.
std::optional<MeshRef> Loader::readMesh(Reader& r, const yamlutil::Node& n, const std::string& mof, const std::string& of,
                                        const std::string& el, const fs::path& dir) {
  MeshRef mesh;
  yamlutil::Node file_node = n;
  if (n.isScalar()) {
    mesh.file = n.scalar();  // shorthand: mesh: path
  } else {
    MapView mv(r, n, kMeshKeys, mof, el);
    if (!mv.ok()) return std::nullopt;
    const yamlutil::Node* f = mv.find("file");
    const yamlutil::Node* box = mv.find("box");
    const yamlutil::Node* cyl = mv.find("cylinder");
    const yamlutil::Node* sph = mv.find("sphere");
    const int given = (f != nullptr) + (box != nullptr) + (cyl != nullptr) + (sph != nullptr);
    if (given != 1) {
      r.error(n, el, mof + (given == 0 ? " has no file (or box, cylinder, sphere)" : " gives more than one of file, box, cylinder, sphere; give one"));
      return std::nullopt;
    }
    mesh.offset = readPose(r, mv, el, mof);
    if (!f) {
      const yamlutil::Node* scale = mv.find("scale");
      if (scale) r.error(*scale, el, mof + ": scale applies to a mesh file (give a primitive its size)");
      if (const yamlutil::Node* d = mv.find("deflection"))
        r.error(*d, el, mof + ": deflection applies to a CAD file (.step, .stp, .iges, .igs), which is tessellated");
      // box: [x, y, z] full edges; cylinder: [radius, length] along z; sphere: radius [m], all > 0.
      bool ok = true;
      if (box) {
        mesh.kind = ShapeKind::Box;
        if (auto x = r.vec3(*box, "box of " + mof + " [x y z]", el)) mesh.size = *x;
        else ok = false;
      } else if (cyl) {
        mesh.kind = ShapeKind::Cylinder;
        if (auto x = r.numbers(*cyl, 2, "cylinder of " + mof + " [radius length]", el)) mesh.size = Vec3((*x)[0], (*x)[1], 0.0);
        else ok = false;
      } else {
        mesh.kind = ShapeKind::Sphere;
        if (auto x = r.number(*sph, "sphere radius of " + mof, el)) mesh.size = Vec3(*x, 0.0, 0.0);
        else ok = false;
      }
      const int dims = mesh.kind == ShapeKind::Box ? 3 : mesh.kind == ShapeKind::Cylinder ? 2 : 1;
      if (ok && !(mesh.size.head(dims).minCoeff() > 0.0)) {
        r.error(box ? *box : cyl ? *cyl : *sph, el, mof + ": a " + toString(mesh.kind) + "'s sizes must be positive");
        ok = false;
      }
      if (!ok) return std::nullopt;
      return mesh;
    }
    file_node = *f;
    if (auto s = r.string(*f, "file of " + mof, el))
      mesh.file = *s;
    else
      return std::nullopt;
    if (const yamlutil::Node* s = mv.find("scale")) {
      if (s->isScalar()) {
        if (auto x = r.number(*s, "scale of " + mof, el)) mesh.scale = Vec3::Constant(*x);
      } else if (auto x = r.vec3(*s, "scale of " + mof, el)) {
        mesh.scale = *x;
      }
    }
    // A CAD file's tessellation: the largest distance of its triangles from the surface [m] (> 0).
    if (const yamlutil::Node* d = mv.find("deflection")) {
      if (!isCadFile(mesh.file))
        r.error(*d, el, mof + ": deflection applies to a CAD file (.step, .stp, .iges, .igs), not to the triangles of '" + mesh.file + "'");
      else if (auto x = r.number(*d, "deflection of " + mof + " [m]", el); x && !(*x > 0.0))
        r.error(*d, el, mof + ": deflection must be positive [m] (leave it out for one from the part's size)");
      else if (x)
        mesh.deflection = *x;
    }
  }
  // Paths are relative to the file that names them.
  const fs::path resolved = (dir / mesh.file).lexically_normal();
  mesh.resolved = resolved.string();
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec)) {
    const std::string message =
        "mesh file '" + mesh.file + "' of " + of + " does not exist (looked for '" + mesh.resolved + "')";
    if (options_.missing_mesh_is_warning)
      warnings_.push_back({r.mark(file_node), el, message + "; the link is drawn as a procedural stand-in"});
    else
      r.error(file_node, el, message);
  }
  return mesh;
}

void Loader::readJoint(Reader& r, const yamlutil::Node& node, Module& m, const std::string& prefix) {
  const std::string full = prefix + peekName(node);
  const std::string of = "joint '" + full + "'";
  const std::string el = "joint " + full;
  MapView v(r, node, kJointKeys, of, el);
  if (!v.ok()) return;
  Joint j;
  j.mark = r.mark(node);
  if (auto s = requiredString(r, v, "name", of, el)) j.name = *s;
  if (const yamlutil::Node* n = v.find("type")) {
    if (auto e = readEnum<JointType>(r, *n, "joint type", of, el, kTypeNames, parseJointType)) j.type = *e;
  } else {
    r.error(node, el, of + " has no type (" + joinNames(kTypeNames) + ")");
  }
  if (auto s = requiredString(r, v, "parent", of, el)) j.parent = *s;
  if (auto s = requiredString(r, v, "child", of, el)) j.child = *s;
  if (const yamlutil::Node* n = v.find("axis")) {
    if (auto a = r.vec3(*n, "axis of " + of, el)) {
      const double len = a->norm();
      if (!(len > 1e-12)) r.error(*n, el, "axis of " + of + " is zero; give a direction such as [0, 0, 1]");
      // Normalised on load; an axis already unit to 1e-15 is kept bit for bit so that it round-trips.
      else
        j.axis = std::abs(len - 1.0) > 1e-15 ? Vec3(*a / len) : *a;
    }
  }
  if (const yamlutil::Node* n = v.find("pitch")) {
    if (j.type != JointType::Screw)
      r.error(*n, el, of + " has a pitch, which only screw joints have");
    else if (auto x = r.number(*n, "pitch of " + of, el))
      j.pitch = *x;
  }
  if (const yamlutil::Node* n = v.find("role"))
    if (auto e = readEnum<Role>(r, *n, "role", of, el, kRoleNames, parseRole)) j.role = *e;
  if (const yamlutil::Node* n = v.find("host"))
    if (auto s = r.string(*n, "host of " + of, el)) j.host = *s;
  if (const yamlutil::Node* n = v.find("actuation"))
    if (auto e = readEnum<Actuation>(r, *n, "actuation", of, el, kActuationNames, parseActuation)) j.actuation = *e;

  // Angular joints take radians or degrees; a prismatic joint's positions are metres.
  const bool angular = j.type != JointType::Prismatic;
  auto position = [&](const MapView& mv, const std::string& key, const std::string& what, bool allow_inf,
                      double& out) {
    const yamlutil::Node* rad = mv.find(key);
    const yamlutil::Node* deg = mv.find(key + "_deg");
    if (rad && deg) {
      r.error(*deg, el, what + " of " + of + " gives both " + key + " and " + key + "_deg; give one");
    } else if (deg && !angular) {
      r.error(*deg, el, key + "_deg of " + of + ": a prismatic joint's " + key + " is a length in metres");
    } else if (rad && !angular) {
      if (auto x = r.number(*rad, what + " of " + of, el, allow_inf)) out = *x;
    } else if (rad || deg) {
      if (auto x = r.angle(rad ? *rad : *deg, what + " of " + of, el, deg != nullptr, allow_inf)) out = *x;
    }
  };
  position(v, "initial", "initial", false, j.initial);
  if (const yamlutil::Node* n = v.find("friction")) {
    if (j.type == JointType::Fixed) r.error(*n, el, of + " is fixed: it has no motion to resist (friction)");
    else j.friction = readFriction(r, *n, of, el);
  }
  if (const yamlutil::Node* n = v.find("limits")) {
    MapView lv(r, *n, kLimitKeys, "limits of " + of, el);
    if (lv.ok()) {
      position(lv, "lower", "lower limit", true, j.limits.lower);
      position(lv, "upper", "upper limit", true, j.limits.upper);
      for (const char* key : {"velocity", "effort"}) {
        if (const yamlutil::Node* x = lv.find(key)) {
          if (auto val = r.number(*x, std::string(key) + " limit of " + of, el, true)) {
            if (*val < 0) r.error(*x, el, std::string(key) + " limit of " + of + " must not be negative");
            (std::string(key) == "velocity" ? j.limits.velocity : j.limits.effort) = *val;
          }
        }
      }
      if (j.limits.lower > j.limits.upper)
        r.error(*n, el,
                "limits of " + of + ": lower " + formatNumber(j.limits.lower) + " exceeds upper " +
                    formatNumber(j.limits.upper));
    }
  }
  m.joints.push_back(std::move(j));
}

void Loader::readGateway(Reader& r, const yamlutil::Node& node, Module& m, const std::string& prefix) {
  const std::string full = prefix + peekName(node);
  const std::string of = "gateway '" + full + "'";
  const std::string el = "gateway " + full;
  MapView v(r, node, kGatewayKeys, of, el);
  if (!v.ok()) return;
  Gateway g;
  g.mark = r.mark(node);
  if (auto s = requiredString(r, v, "name", of, el)) g.name = *s;
  if (auto s = requiredString(r, v, "port", of, el)) g.port = *s;
  m.gateways.push_back(std::move(g));
}

// An allowed contact: {a, b, reason}.
void Loader::readContact(Reader& r, const yamlutil::Node& node, Module& m, const std::string& element) {
  const std::string of = "allowed contact in " + element;
  MapView v(r, node, kContactKeys, of, element);
  if (!v.ok()) return;
  AllowedContact c;
  c.mark = r.mark(node);
  if (auto s = requiredString(r, v, "a", of, element)) c.a = *s;
  if (auto s = requiredString(r, v, "b", of, element)) c.b = *s;
  if (const yamlutil::Node* n = v.find("reason"))
    if (auto s = r.string(*n, "reason of " + of, element)) c.reason = *s;
  m.allowed_contacts.push_back(std::move(c));
}

}  // namespace detail

}  // namespace rs
