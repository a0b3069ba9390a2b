// BuildGM: gear loops, their carriers and coefficient vectors (see gears.hpp).
//
// [SECTION] the graph of present joints
// [SECTION] walking out from a gear along its axis
// [SECTION] diagnosing a mesh without a carrier
// [SECTION] mesh geometry on the carrier
// [SECTION] extraction
#include "engine/format/gears.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <sstream>

namespace rs {

namespace {

constexpr double kAngleTol = 1e-9;    // |u × a| below which two unit directions are parallel
constexpr double kLengthTol = 1e-9;   // [m] distance below which two lines meet
constexpr double kMeshTol = 1e-6;     // relative mismatch allowed in centre distances and cone apexes

std::string vecText(const Vec3& v) {
  std::ostringstream s;
  s.precision(6);
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

std::string num(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

// ----------------------------------------------------------------------------------------
// [SECTION] the graph of present joints
// ----------------------------------------------------------------------------------------

/// A present joint seen from one of its links.
struct Edge {
  int joint = -1;       ///< flat joint index
  int other = -1;       ///< compiled link on the far side
  bool from_parent = false;  ///< this link is the joint's parent (the walk passes it parent → child)
};

/// Present links and joints of a compiled model, as an adjacency list over compiled links.
struct PresentGraph {
  std::vector<std::vector<Edge>> edges;   ///< per compiled link
  std::vector<int> compiled;              ///< flat link → compiled link (-1 absent)
  std::vector<int> joint_q;               ///< flat joint → coordinate (-1 fixed or absent)
};

PresentGraph presentGraph(const FlatGraph& g, const Model& m) {
  PresentGraph pg;
  pg.edges.resize(m.nlinks);
  pg.compiled.assign(g.links.size(), -1);
  for (int k = 0; k < m.nlinks; ++k) pg.compiled[m.link_flat[k]] = k;
  pg.joint_q.assign(g.joints.size(), -1);
  for (int i = 0; i < m.nq; ++i) pg.joint_q[m.q_joint[i]] = i;
  std::vector<int> present;
  for (int k = 1; k < m.nlinks; ++k) present.push_back(m.link_joint[k]);
  for (const CutJoint& c : m.cuts) present.push_back(c.joint);
  std::sort(present.begin(), present.end());  // file order: deterministic walks
  for (int j : present) {
    const FlatJoint& fj = g.joints[j];
    const int p = pg.compiled[fj.parent_link], c = pg.compiled[fj.child_link];
    pg.edges[p].push_back({j, c, true});
    pg.edges[c].push_back({j, p, false});
  }
  return pg;
}

/// T_XY at q = 0 across a joint, from the link on one side (X) to the other (Y):
/// X parent: P_p P_c⁻¹; X child: P_c P_p⁻¹.
SE3 across(const FlatJoint& j, bool from_parent) {
  return from_parent ? j.parent_port * j.child_port.inverse() : j.child_port * j.parent_port.inverse();
}

// ----------------------------------------------------------------------------------------
// [SECTION] walking out from a gear along its axis
// ----------------------------------------------------------------------------------------

/// A gear's axis as a line in some link's frame: through `point` (the pitch centre; a rack:
/// a point of its pitch line), along unit `dir`.
struct Line {
  Vec3 point = Vec3::Zero();
  Vec3 dir = Vec3::UnitZ();
  /// The same line in the frame Y, given T_XY.
  Line in(const SE3& T_XY) const { return {T_XY.inverseTimes(SE3::Translation(point)).p, T_XY.R.transpose() * dir}; }
};

/// How a joint relates to a gear's line, seen from one of its links.
struct Compat {
  bool ok = false;   ///< fixed, or turning (a rack: sliding) about the gear's axis
  double sigma = 0;  ///< checkpoint 2: +1 when the joint axis points along the gear axis, −1 against (0 fixed)
  Vec3 axis, point;  ///< the joint's axis line in that link's frame, for messages
};

/// Is joint j, seen from link X (its parent when from_parent), collinear with the gear line L
/// given in X's frame? A gear's side allows revolute joints on its axis, a rack's side
/// prismatic joints along its pitch line; fixed joints carry either.
Compat compatible(const FlatJoint& j, bool from_parent, const Line& L, bool rack) {
  Compat c;
  const SE3& port = from_parent ? j.parent_port : j.child_port;
  // The axis is given in the parent port frame and is invariant under the joint's own motion,
  // so on the child side it is the same vector in the child port frame.
  c.axis = port.R * j.axis;
  c.point = port.p;
  if (j.type == JointType::Fixed) {
    c.ok = true;
    return c;
  }
  const bool parallel = c.axis.cross(L.dir).norm() <= kAngleTol;
  if (rack) {
    c.ok = j.type == JointType::Prismatic && parallel;
  } else {
    const bool on_line = (c.point - L.point).cross(L.dir).norm() <= kLengthTol;
    c.ok = j.type == JointType::Revolute && parallel && on_line;
  }
  c.sigma = c.axis.dot(L.dir) > 0 ? 1.0 : -1.0;
  return c;
}

/// Breadth-first walk from a gear's link over the joints collinear with its axis: every link
/// reached holds the gear's axis fixed, and the walk back to the gear gives its coefficients.
struct AxisWalk {
  std::vector<int> dist;        ///< joints from the gear (-1: not reached)
  std::vector<int> pred_joint;  ///< joint by which the link was reached
  std::vector<int> pred_link;   ///< link it was reached from (towards the gear)
  std::vector<double> s;        ///< checkpoint 1 of pred_joint for the walk carrier → gear
  std::vector<double> sigma;    ///< checkpoint 2 of pred_joint
  std::vector<Line> line;       ///< the gear's axis in each reached link's frame
};

AxisWalk walkAxis(const FlatGraph& g, const PresentGraph& pg, int start, const Line& L0, bool rack) {
  const int n = static_cast<int>(pg.edges.size());
  AxisWalk w;
  w.dist.assign(n, -1);
  w.pred_joint.assign(n, -1);
  w.pred_link.assign(n, -1);
  w.s.assign(n, 0.0);
  w.sigma.assign(n, 0.0);
  w.line.resize(n);
  w.dist[start] = 0;
  w.line[start] = L0;
  std::deque<int> queue{start};
  while (!queue.empty()) {
    const int x = queue.front();
    queue.pop_front();
    for (const Edge& e : pg.edges[x]) {
      if (w.dist[e.other] >= 0) continue;
      const FlatJoint& fj = g.joints[e.joint];
      const Compat c = compatible(fj, e.from_parent, w.line[x], rack);
      if (!c.ok) continue;
      w.dist[e.other] = w.dist[x] + 1;
      w.pred_joint[e.other] = e.joint;
      w.pred_link[e.other] = x;
      // Walking carrier → gear passes the joint from e.other to x: along the joint's own
      // direction when e.other is its parent, i.e. when x is the child.
      w.s[e.other] = e.from_parent ? -1.0 : 1.0;
      w.sigma[e.other] = c.sigma;
      w.line[e.other] = w.line[x].in(across(fj, e.from_parent));
      queue.push_back(e.other);
    }
  }
  return w;
}

// ----------------------------------------------------------------------------------------
// [SECTION] diagnosing a mesh without a carrier
// ----------------------------------------------------------------------------------------

/// Shortest path of present joints between two links: (joint, link reached) pairs from `from`.
std::vector<std::pair<int, int>> shortestPath(const PresentGraph& pg, int from, int to) {
  const int n = static_cast<int>(pg.edges.size());
  std::vector<int> pred(n, -2), via(n, -1);
  pred[from] = -1;
  std::deque<int> queue{from};
  while (!queue.empty() && pred[to] == -2) {
    const int x = queue.front();
    queue.pop_front();
    for (const Edge& e : pg.edges[x])
      if (pred[e.other] == -2) {
        pred[e.other] = x;
        via[e.other] = e.joint;
        queue.push_back(e.other);
      }
  }
  std::vector<std::pair<int, int>> path;
  if (pred[to] == -2) return path;
  for (int k = to; k != from; k = pred[k]) path.push_back({via[k], k});
  std::reverse(path.begin(), path.end());
  return path;
}

/// How far along `path` (from the gear's link) the joints stay collinear with its axis, and
/// the gear's line in the last link reached.
size_t compatiblePrefix(const FlatGraph& g, const PresentGraph& pg, int start,
                        const std::vector<std::pair<int, int>>& path, Line L, bool rack, Line* last) {
  int x = start;
  size_t n = 0;
  for (; n < path.size(); ++n) {
    const FlatJoint& fj = g.joints[path[n].first];
    const bool from_parent = pg.compiled[fj.parent_link] == x;
    if (!compatible(fj, from_parent, L, rack).ok) break;
    L = L.in(across(fj, from_parent));
    x = path[n].second;
  }
  if (last) *last = L;
  return n;
}

// ----------------------------------------------------------------------------------------
// [SECTION] mesh geometry on the carrier
// ----------------------------------------------------------------------------------------

/// Direction in which a positive turn about the axis (c, u) moves the point P:
/// t = u × (P − c)⊥ / |(P − c)⊥|, and the distance |(P − c)⊥| of P from the axis.
Vec3 turnSense(const Vec3& c, const Vec3& u, const Vec3& P, double* radius = nullptr) {
  Vec3 d = P - c;
  d -= u * u.dot(d);
  if (radius) *radius = d.norm();
  return u.cross(d).normalized();
}

/// Closest points of two lines (p1 + s u1, p2 + t u2), for non-parallel directions.
void closestPoints(const Line& a, const Line& b, Vec3& on_a, Vec3& on_b) {
  const Vec3 w = a.point - b.point;
  const double uv = a.dir.dot(b.dir), d = a.dir.dot(w), e = b.dir.dot(w);
  const double den = 1.0 - uv * uv;
  const double s = (uv * e - d) / den, t = (e - uv * d) / den;
  on_a = a.point + s * a.dir;
  on_b = b.point + t * b.dir;
}

bool close(double x, double expected, double scale) { return std::abs(x - expected) <= kMeshTol * scale; }

/// The contact of a mesh on its carrier, or an error message.
struct Contact {
  Vec3 pa, pb, ta, tb;  ///< pitch points on a and b and the sense of each axis there
  std::string error;
};

Contact meshContact(const FlatMesh& mesh, const GearBody& A, const GearBody& B, const Line& La, const Line& Lb,
                    const std::string& carrier) {
  Contact k;
  const std::string on = " on carrier '" + carrier + "'";
  const double cross = La.dir.cross(Lb.dir).norm();
  const bool parallel = cross <= kAngleTol;
  Vec3 ca = Vec3::Zero(), cb = Vec3::Zero();
  double gap = 0.0;
  if (parallel) {
    Vec3 d = Lb.point - La.point;
    d -= La.dir * La.dir.dot(d);
    gap = d.norm();
  } else {
    closestPoints(La, Lb, ca, cb);
    gap = (ca - cb).norm();
  }
  const double angle_deg = std::asin(std::min(1.0, cross)) * 180.0 / M_PI;
  if (mesh.type == MeshType::Rack) {
    // a is the rack: its pitch line must cross the pinion's axis at right angles, r_b away.
    if (std::abs(La.dir.dot(Lb.dir)) > kAngleTol) {
      k.error = "the rack '" + A.name + "' travels along " + vecText(La.dir) + ", not at right angles to the axis " +
                vecText(Lb.dir) + " of its pinion '" + B.name + "'" + on;
      return k;
    }
    if (!close(gap, B.radius, B.radius)) {
      k.error = "the pitch line of rack '" + A.name + "' passes " + num(gap) + " m from the axis of pinion '" + B.name +
                "'" + on + ", but the pinion's pitch radius is " + num(B.radius) + " m";
      return k;
    }
    k.pa = k.pb = ca;  // the foot of the common perpendicular on the pitch line
    k.ta = La.dir;     // the rack's pitch point moves along its travel
    k.tb = turnSense(Lb.point, Lb.dir, ca);
    return k;
  }
  if (!parallel && gap > kLengthTol) {
    std::ostringstream msg;
    msg << "the axes of '" << A.name << "' and '" << B.name << "' are neither parallel nor intersecting" << on
        << " (they pass " << num(gap) << " m apart at " << num(angle_deg)
        << "°); spur and internal gears, belts and chains need parallel axes, bevel gears intersecting axes";
    k.error = msg.str();
    return k;
  }
  if (mesh.type == MeshType::Bevel) {
    if (parallel) {
      k.error = "bevel gears '" + A.name + "' and '" + B.name + "' have parallel axes" + on +
                "; bevel gears need intersecting axes (write spur or internal for parallel ones)";
      return k;
    }
    // Pitch cones with a common apex O: δ_a + δ_b = Σ, sin δ_a / sin δ_b = r_a / r_b, so
    //   tan δ_a = sin Σ / (r_b/r_a + cos Σ); the pitch point lies on the common element at the
    //   cone distance L = r_a / sin δ_a, and each pitch circle's centre L cos δ from O.
    const Vec3 O = 0.5 * (ca + cb);
    const Vec3 oa = La.point - O, ob = Lb.point - O;
    for (const auto& [g, v] : {std::pair{&A, oa}, std::pair{&B, ob}})
      if (v.norm() <= kLengthTol) {
        k.error = "the pitch circle centre of bevel gear '" + g->name + "' lies at the apex of the cones" + on +
                  "; give gear.center, the centre of its pitch circle, on its side of the apex";
        return k;
      }
    const Vec3 ha = oa.normalized(), hb = ob.normalized();
    const double sigma = std::acos(std::clamp(ha.dot(hb), -1.0, 1.0));
    const double delta_a = std::atan2(std::sin(sigma), B.radius / A.radius + std::cos(sigma));
    const double delta_b = sigma - delta_a;
    const double L = A.radius / std::sin(delta_a);
    if (!(delta_a > 0 && delta_b > 0 && delta_a < M_PI_2 + 1e-12 && delta_b < M_PI_2 + 1e-12) ||
        !close(oa.norm(), L * std::cos(delta_a), L) || !close(ob.norm(), L * std::cos(delta_b), L)) {
      std::ostringstream msg;
      msg << "bevel gears '" << A.name << "' and '" << B.name << "' do not meet on their pitch cones" << on
          << ": with pitch radii " << num(A.radius) << " and " << num(B.radius) << " m and a shaft angle of "
          << num(sigma * 180.0 / M_PI) << "°, their pitch circle centres belong " << num(L * std::cos(delta_a))
          << " and " << num(L * std::cos(delta_b)) << " m from the apex, not " << num(oa.norm()) << " and "
          << num(ob.norm()) << " m";
      k.error = msg.str();
      return k;
    }
    const Vec3 w = (hb - ha * ha.dot(hb)).normalized();
    const Vec3 P = O + L * (std::cos(delta_a) * ha + std::sin(delta_a) * w);
    k.pa = k.pb = P;
    k.ta = turnSense(La.point, La.dir, P);
    k.tb = turnSense(Lb.point, Lb.dir, P);
    return k;
  }
  // Parallel axes from here on.
  if (!parallel) {
    k.error = std::string(toString(mesh.type)) + " mesh '" + A.name + "'–'" + B.name + "': the axes intersect" + on +
              " at " + num(angle_deg) + "°; " + toString(mesh.type) +
              (mesh.type == MeshType::Spur || mesh.type == MeshType::Internal ? " gears" : " drives") +
              " need parallel axes (write bevel for intersecting ones)";
    return k;
  }
  if (gap <= kLengthTol) {
    k.error = "the axes of '" + A.name + "' and '" + B.name + "' coincide" + on + "; gears on one axis do not mesh";
    return k;
  }
  Vec3 d = Lb.point - La.point;
  d -= La.dir * La.dir.dot(d);
  const Vec3 dh = d / gap;  // from a's axis to b's, across the axes
  const double ra = A.radius, rb = B.radius;
  switch (mesh.type) {
    case MeshType::Spur:
      if (!close(gap, ra + rb, ra + rb)) {
        k.error = "external spur gears '" + A.name + "' and '" + B.name + "' of pitch radii " + num(ra) + " and " +
                  num(rb) + " m need their axes " + num(ra + rb) + " m apart, but they are " + num(gap) + " m apart" + on;
        return k;
      }
      k.pa = k.pb = La.point + ra * dh;
      break;
    case MeshType::Internal:
      if (!close(gap, std::abs(ra - rb), std::max(ra, rb))) {
        k.error = "the internal gear pair '" + A.name + "' and '" + B.name + "' of pitch radii " + num(ra) + " and " +
                  num(rb) + " m needs its axes " + num(std::abs(ra - rb)) + " m apart, but they are " + num(gap) +
                  " m apart" + on;
        return k;
      }
      // The pitch point lies on the ring's pitch circle, on the side of the pinion.
      k.pa = k.pb = ra > rb ? Vec3(La.point + ra * dh) : Vec3(Lb.point - rb * dh);
      break;
    case MeshType::Belt:
    case MeshType::Chain: {
      if (mesh.center_distance > 0.0 && !close(gap, mesh.center_distance, mesh.center_distance)) {
        k.error = std::string(toString(mesh.type)) + " '" + mesh.name + "' states a centre distance of " +
                  num(mesh.center_distance) + " m, but the axes of '" + A.name + "' and '" + B.name + "' are " +
                  num(gap) + " m apart" + on;
        return k;
      }
      // Tangent points T = c + r n of the span: n·d̂ = (r_a − r_b)/D open, (r_a + r_b)/D crossed,
      // with T_b = c_b + r_b n (open) or c_b − r_b n (crossed).
      const double along = mesh.crossed ? (ra + rb) / gap : (ra - rb) / gap;
      if (std::abs(along) >= 1.0) {
        k.error = std::string(toString(mesh.type)) + " '" + mesh.name + "': pulleys '" + A.name + "' and '" + B.name +
                  "' of pitch radii " + num(ra) + " and " + num(rb) + " m overlap " +
                  (mesh.crossed ? "for a crossed drive" : "") + " at a centre distance of " + num(gap) + " m";
        return k;
      }
      const Vec3 n = along * dh + std::sqrt(1.0 - along * along) * La.dir.cross(dh);
      k.pa = La.point + ra * n;
      k.pb = Lb.point + (mesh.crossed ? -rb : rb) * n;
      break;
    }
    default: break;
  }
  k.ta = turnSense(La.point, La.dir, k.pa);
  k.tb = turnSense(Lb.point, Lb.dir, k.pb);
  return k;
}

// ----------------------------------------------------------------------------------------
// [SECTION] extraction
// ----------------------------------------------------------------------------------------

Diagnostic meshError(const FlatMesh& mesh, const std::string& message) {
  return Diagnostic{mesh.mark, "mesh " + mesh.name, "mesh '" + mesh.name + "': " + message};
}

}  // namespace

TransmissionExtraction extractTransmission(const FlatGraph& g, const Model& m) {
  TransmissionExtraction out;
  std::vector<Diagnostic> errors;
  const PresentGraph pg = presentGraph(g, m);

  // Gear bodies on present links.
  std::vector<int> gear_of(g.links.size(), -1);
  for (int k = 0; k < m.nlinks; ++k) {
    const FlatLink& fl = g.links[m.link_flat[k]];
    if (!fl.gear) continue;
    GearBody b;
    b.name = fl.name;
    b.link = k;
    b.flat_link = m.link_flat[k];
    b.rack = fl.gear->rack;
    b.teeth = fl.gear->teeth;
    b.module = fl.gear->module > 0.0 ? fl.gear->module
                                     : (fl.gear->teeth > 0 && fl.gear->pitch_radius > 0.0
                                            ? 2.0 * fl.gear->pitch_radius / fl.gear->teeth
                                            : 0.0);
    b.radius = fl.gear->radius();
    b.face_width = fl.gear->face_width;
    b.axis = fl.gear_axis;
    b.center = fl.gear_center;
    gear_of[b.flat_link] = static_cast<int>(out.gears.size());
    out.gears.push_back(b);
  }

  // Motor rotors present, with the coordinate of the motor joint that turns each.
  for (int k = 0; k < m.nlinks; ++k) {
    const FlatLink& fl = g.links[m.link_flat[k]];
    if (!fl.motor) continue;
    MotorRotor r;
    r.link = k;
    r.rotor_inertia = fl.motor->rotor_inertia;
    for (const Edge& e : pg.edges[k])
      if (g.joints[e.joint].actuation == Actuation::Motor && pg.joint_q[e.joint] >= 0) r.q = pg.joint_q[e.joint];
    out.motors.push_back(r);
  }

  for (size_t mi = 0; mi < g.meshes.size(); ++mi) {
    const FlatMesh& mesh = g.meshes[mi];
    if (g.modules[mesh.module].level != Level::Low) continue;  // a transmission element: low level only
    int fa = mesh.a, fb = mesh.b;
    if (mesh.type == MeshType::Rack && !g.links[fa].gear->rack) std::swap(fa, fb);  // the rack takes side a
    bool absent = false;
    for (int f : {fa, fb})
      if (pg.compiled[f] < 0) {
        const std::string& path = g.modules[mesh.module].path;
        errors.push_back(meshError(mesh, "it is present at the low level of " +
                                             (path.empty() ? std::string("the top module") : "module '" + path + "'") +
                                             ", but its gear '" + g.links[f].name +
                                             "' is a transmission element of a module above the low level"));
        absent = true;
      }
    if (absent) continue;
    const GearBody& A = out.gears[gear_of[fa]];
    const GearBody& B = out.gears[gear_of[fb]];
    const bool rack_a = A.rack;
    const Line La0{A.center, A.axis}, Lb0{B.center, B.axis};
    const AxisWalk wa = walkAxis(g, pg, A.link, La0, rack_a);
    const AxisWalk wb = walkAxis(g, pg, B.link, Lb0, false);
    // The carrier: a link holding both axes, with the shortest loop (ties: the lower index).
    int carrier = -1;
    for (int k = 0; k < m.nlinks; ++k)
      if (wa.dist[k] >= 0 && wb.dist[k] >= 0 &&
          (carrier < 0 || wa.dist[k] + wb.dist[k] < wa.dist[carrier] + wb.dist[carrier]))
        carrier = k;
    if (carrier < 0) {
      // No link holds both axes. Walk the shortest path a → b: how far does it keep to a's
      // axis from a's end and to b's from b's? One joint left over breaks Assumption 1;
      // more mean the gears share no carrier at all.
      const auto path = shortestPath(pg, A.link, B.link);
      if (path.empty()) {
        errors.push_back(meshError(mesh, "gears '" + A.name + "' and '" + B.name +
                                             "' share no carrier: no joints connect them at the levels in force"));
        continue;
      }
      std::vector<std::pair<int, int>> back;  // the same path from b's end
      for (size_t n = path.size(); n-- > 0;) back.push_back({path[n].first, n == 0 ? A.link : path[n - 1].second});
      Line la_end, lb_end;
      const size_t pa = compatiblePrefix(g, pg, A.link, path, La0, rack_a, &la_end);
      const size_t pb = compatiblePrefix(g, pg, B.link, back, Lb0, false, &lb_end);
      std::vector<size_t> middle;  // movable joints kept to neither axis
      for (size_t n = pa; n + pb < path.size(); ++n)
        if (g.joints[path[n].first].type != JointType::Fixed) middle.push_back(n);
      if (middle.size() == 1) {
        const size_t n = middle[0];
        const FlatJoint& bad = g.joints[path[n].first];
        const int near_a = n == 0 ? A.link : path[n - 1].second;  // the joint's link on a's side
        const int near_b = path[n].second;
        // The joint was meant to turn about the axis it misses least: it lies between the
        // carrier (its link on the other gear's side) and that gear.
        auto miss = [&](int link, const Line& L, bool rack) {
          const Compat c = compatible(bad, pg.compiled[bad.parent_link] == link, L, rack);
          return c.axis.cross(L.dir).norm() + (rack ? 0.0 : (c.point - L.point).cross(L.dir).norm());
        };
        const bool on_b_side = miss(near_b, lb_end, false) <= miss(near_a, la_end, rack_a);
        const int carrier_link = on_b_side ? near_a : near_b;
        const GearBody& G = on_b_side ? B : A;
        const int gear_side_link = on_b_side ? near_b : near_a;
        const Line& L = on_b_side ? lb_end : la_end;  // G's axis in the link next to the joint on G's side
        const Compat c = compatible(bad, pg.compiled[bad.parent_link] == gear_side_link, L, G.rack);
        std::ostringstream msg;
        msg << "joint '" << bad.name << "' between the carrier '" << m.link_name[carrier_link] << "' and gear '"
            << G.name << "' does not " << (G.rack ? "slide along the pitch line" : "turn about the axis") << " of '"
            << G.name << "' (Assumption 1: every joint between the carrier and a gear is collinear with that gear's "
            << "axis): in the frame of '" << m.link_name[gear_side_link] << "' the " << toString(bad.type)
            << " joint's axis is " << vecText(c.axis) << " through " << vecText(c.point) << ", the gear's "
            << vecText(L.dir) << " through " << vecText(L.point);
        errors.push_back(meshError(mesh, msg.str()));
      } else {
        std::string names;
        for (size_t n : middle) names += (names.empty() ? "'" : ", '") + g.joints[path[n].first].name + "'";
        errors.push_back(meshError(
            mesh, "gears '" + A.name + "' and '" + B.name +
                      "' share no carrier: no link holds both of their axes, since between them the joints " + names +
                      " turn about neither axis; mount both gears, through joints about their own axes, on one link "
                      "(the carrier)"));
      }
      continue;
    }

    // Geometry on the carrier: the contact, and checkpoint 3.
    const Line& La = wa.line[carrier];
    const Line& Lb = wb.line[carrier];
    if (mesh.type != MeshType::Belt && mesh.type != MeshType::Chain && A.module > 0 && B.module > 0 &&
        std::abs(A.module - B.module) > 1e-12 * std::max(A.module, B.module)) {
      errors.push_back(meshError(mesh, "gears '" + A.name + "' and '" + B.name + "' have modules " + num(A.module) +
                                           " and " + num(B.module) + " m; meshing gears share one module"));
      continue;
    }
    const Contact contact = meshContact(mesh, A, B, La, Lb, m.link_name[carrier]);
    if (!contact.error.empty()) {
      errors.push_back(meshError(mesh, contact.error));
      continue;
    }
    GearLoop loop;
    loop.name = mesh.name;
    loop.type = mesh.type;
    loop.mesh = static_cast<int>(mi);
    loop.gear_a = gear_of[fa];
    loop.gear_b = gear_of[fb];
    loop.carrier = carrier;
    // Checkpoint 3: ε = t_a·t_b; r_a θ̇_a t_a = r_b θ̇_b t_b  ⇒  θ_a − ε r θ_b = const, r = r_b / r_a
    // (a rack: ẋ t_a = r_b θ̇_b t_b with t_a its travel, so r = r_b).
    loop.sense = contact.ta.dot(contact.tb) > 0 ? 1.0 : -1.0;
    loop.ratio = rack_a ? B.radius : B.radius / A.radius;
    loop.contact_a = contact.pa;
    loop.contact_b = contact.pb;
    loop.tangent = contact.ta;
    // Coefficients: walk back from the carrier to each gear; θ = Σ s σ q (checkpoints 1 and 2).
    std::map<int, std::pair<double, int>> coef;  // coordinate → (coefficient, side)
    std::vector<int> order;
    for (int side = 0; side < 2; ++side) {
      const AxisWalk& w = side == 0 ? wa : wb;
      const double scale = side == 0 ? 1.0 : -loop.sense * loop.ratio;
      for (int k = carrier; w.pred_joint[k] >= 0; k = w.pred_link[k]) {
        const int q = pg.joint_q[w.pred_joint[k]];
        if (q < 0) continue;  // fixed
        auto [it, fresh] = coef.try_emplace(q, 0.0, side);
        it->second.first += scale * w.s[k] * w.sigma[k];
        if (fresh) order.push_back(q);
      }
    }
    for (int q : order) {
      if (coef[q].first == 0.0) continue;
      loop.q.push_back(q);
      loop.k.push_back(coef[q].first);
      loop.side.push_back(coef[q].second);
    }
    if (loop.q.empty()) {
      errors.push_back(meshError(mesh, "gears '" + A.name + "' and '" + B.name + "' are both fixed to the carrier '" +
                                           m.link_name[carrier] + "'; a mesh needs at least one of them to turn"));
      continue;
    }
    // The assembly configuration defines where the teeth engage: offset = k·q_init.
    for (size_t n = 0; n < loop.q.size(); ++n) loop.offset += loop.k[n] * m.q_init[loop.q[n]];
    out.loops.push_back(std::move(loop));
  }
  if (!errors.empty()) throw SceneError(errors);
  return out;
}

void eliminateGearRows(const Model& model, Data& data) {
  const int nu = static_cast<int>(model.independent.size());
  const int nv = static_cast<int>(model.dependent.size());
  data.dependent_index.assign(model.nq, -1);
  data.independent_index.assign(model.nq, -1);
  for (int r = 0; r < nv; ++r) data.dependent_index[model.dependent[r]] = r;
  for (int c = 0; c < nu; ++c) data.independent_index[model.independent[c]] = c;
  // G (ngear × nq): row g holds k_n at the coordinates of gear loop g; these are also the
  // constant gear rows of the constraint Jacobian Φ_q.
  MatX Gv = MatX::Zero(model.ngear, nv), Gu = MatX::Zero(model.ngear, nu);
  for (int g = 0; g < model.ngear; ++g) {
    const GearLoop& gl = model.gear_loops[g];
    for (size_t n = 0; n < gl.q.size(); ++n) {
      const int i = gl.q[n];
      if (data.constraint_jacobian.size() > 0) data.constraint_jacobian(6 * model.ncut + g, i) += gl.k[n];
      if (data.dependent_index[i] >= 0) Gv(g, data.dependent_index[i]) += gl.k[n];
      else if (data.independent_index[i] >= 0) Gu(g, data.independent_index[i]) += gl.k[n];
    }
  }
  if (model.ngear == 0 || nv == 0) {
    // No gear rows: N = 1, and every dependent coordinate is solved by the joint loops.
    data.gear_null = MatX::Identity(nv, nv);
    data.gear_particular = MatX::Zero(nv, model.ngear);
  } else {
    // Rank-revealing QR of the transpose, G_vᵀ P = Q R with R = [R_r; 0] (r × ngear): the first
    // r columns of Q span G_v's row space and the rest its null space, N = Q_{r…}. From the
    // full-rank factorization G_v = (P R_rᵀ) Q_rᵀ,
    //   G_v⁺ = Q_r (R_r R_rᵀ)⁻¹ R_r Pᵀ.
    // (An SVD gives the same N up to a rotation within the null space, and the same G_v⁺, at
    // several times the cost: this runs for every Data, e.g. twice a dynamics run.)
    Eigen::ColPivHouseholderQR<MatX> qr(Gv.transpose());
    qr.setThreshold(1e-10);
    const int r = static_cast<int>(qr.rank());
    const MatX Q = qr.householderQ();
    data.gear_null = Q.rightCols(nv - r);
    const MatX Rr = qr.matrixR().topRows(r).template triangularView<Eigen::Upper>();
    const MatX RRt = Rr * Rr.transpose();
    data.gear_particular = Q.leftCols(r) * RRt.llt().solve(Rr * qr.colsPermutation().transpose());
  }
  data.gear_gamma = -data.gear_particular * Gu;
  const int nz = static_cast<int>(data.gear_null.cols());
  const int nj = 6 * model.ncut;
  data.reduced_jacobian = MatX::Zero(nj, nz);
  data.reduced_independent = MatX::Zero(nj, nu);
  data.reduced_solver.resize(nj, nz);
  data.gear_step = VecX::Zero(nv);
  data.joint_error = VecX::Zero(nj);
  data.reduced_step = VecX::Zero(nz);
  data.dependent_step = VecX::Zero(nv);
}

}  // namespace rs
