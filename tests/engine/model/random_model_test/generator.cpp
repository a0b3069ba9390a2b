// Random valid scenes (generator.hpp): exact numbers, bodies, random trees, sub-modules and the
// scene text. The closed loops are in loops.cpp, the gear trains in gear_trains.cpp.
//
// [SECTION] exact numbers: integers, rational rotations, text
// [SECTION] bodies, poses and axes
// [SECTION] modules, links and ports
// [SECTION] random trees and sub-modules
// [SECTION] the scene
#include "tests/engine/model/random_model_test/generator_detail.hpp"

#include <charconv>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

namespace rs::testing {

namespace gen {

// ----------------------------------------------------------------------------------------
// [SECTION] exact numbers: integers, rational rotations, text
// ----------------------------------------------------------------------------------------

/// Every integer written through a division stays below 2⁵³, so that it is an exact double.
constexpr i64 kExact = i64(1) << 53;

std::string num(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);  // the shortest round-trip text
  std::string s(buf, r.ptr);
  return s == "-0" ? "0" : s;
}

std::string frac(i64 n, i64 d) {
  if (std::llabs(n) >= kExact || d <= 0 || d >= kExact) throw std::logic_error("generator: inexact ratio");
  return num(static_cast<double>(n) / static_cast<double>(d));
}

std::string len(i64 u) { return frac(u, kU); }

std::string ints(i64 a, i64 b, i64 c) {
  return "[" + std::to_string(a) + ", " + std::to_string(b) + ", " + std::to_string(c) + "]";
}

RatRot randomRotation(Draws& d) {
  i64 w, x, y, z;
  do {
    w = d.range(-3, 3), x = d.range(-3, 3), y = d.range(-3, 3), z = d.range(-3, 3);
  } while (w * w + x * x + y * y + z * z == 0);
  // From the quaternion (w, x, y, z): n R = [[w²+x²−y²−z², 2(xy−wz), 2(xz+wy)],
  //                                           [2(xy+wz), w²−x²+y²−z², 2(yz−wx)],
  //                                           [2(xz−wy), 2(yz+wx), w²−x²−y²+z²]].
  RatRot r;
  r.n = w * w + x * x + y * y + z * z;
  const i64 M[3][3] = {{w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)},
                       {2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)},
                       {2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.M[i][j] = M[i][j];
  return r;
}

std::string RVec::text() const {
  return "[" + frac(v[0], den * kU) + ", " + frac(v[1], den * kU) + ", " + frac(v[2], den * kU) + "]";
}

RVec RVec::minus(const RVec& o) const {
  if (o.den != den) throw std::logic_error("generator: denominators differ");
  RVec r = *this;
  for (int i = 0; i < 3; ++i) r.v[i] -= o.v[i];
  return r;
}

void Quarter::back(const i64 v[3], i64 out[3]) const {
  for (int i = 0; i < 3; ++i) out[i] = Q[0][i] * v[0] + Q[1][i] * v[1] + Q[2][i] * v[2];
}

Quarter randomQuarter(Draws& d) {
  Quarter q;
  if (d.chance(70)) return q;
  static const i64 kCos[4] = {1, 0, -1, 0}, kSin[4] = {0, 1, 0, -1};
  static const char* kDeg[4] = {"0", "90", "180", "-90"};
  const int r = static_cast<int>(d.range(0, 3));
  const int p = static_cast<int>(d.range(0, 3));
  const int y = static_cast<int>(d.range(0, 3));
  const i64 Rx[3][3] = {{1, 0, 0}, {0, kCos[r], -kSin[r]}, {0, kSin[r], kCos[r]}};
  const i64 Ry[3][3] = {{kCos[p], 0, kSin[p]}, {0, 1, 0}, {-kSin[p], 0, kCos[p]}};
  const i64 Rz[3][3] = {{kCos[y], -kSin[y], 0}, {kSin[y], kCos[y], 0}, {0, 0, 1}};
  i64 T[3][3];  // Ry Rx, then Q = Rz Ry Rx
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) T[i][j] = Ry[i][0] * Rx[0][j] + Ry[i][1] * Rx[1][j] + Ry[i][2] * Rx[2][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) q.Q[i][j] = Rz[i][0] * T[0][j] + Rz[i][1] * T[1][j] + Rz[i][2] * T[2][j];
  q.rpy = std::string(", rpy_deg: [") + kDeg[r] + ", " + kDeg[p] + ", " + kDeg[y] + "]";
  return q;
}

RVec turned(const RVec& v, const Quarter& q) {
  RVec r = v;
  q.back(v.v, r.v);
  return r;
}

RVec Plane::at(i64 w0, i64 w1, i64 w2, bool origin) const {
  RVec p;
  p.den = R.n * dw;
  const i64 w[3] = {w0, w1, w2};
  for (int i = 0; i < 3; ++i) {
    p.v[i] = origin ? o[i] * R.n * dw : 0;
    for (int j = 0; j < 3; ++j) p.v[i] += R.M[i][j] * w[j];
  }
  return p;
}

std::string Plane::dir(i64 h0, i64 h1, i64 h2, int sign, const Quarter* q) const {
  const i64 h[3] = {h0, h1, h2};
  i64 v[3], w[3];
  for (int i = 0; i < 3; ++i) {
    v[i] = 0;
    for (int j = 0; j < 3; ++j) v[i] += R.M[i][j] * h[j];
  }
  if (q) {
    q->back(v, w);
    for (int i = 0; i < 3; ++i) v[i] = w[i];
  }
  const i64 g = std::gcd(std::gcd(v[0], v[1]), v[2]);
  return ints(sign * v[0] / g, sign * v[1] / g, sign * v[2] / g);
}

Plane randomPlane(Draws& d, i64 dw) {
  Plane p;
  for (i64& x : p.o) x = d.range(-20000, 20000);
  p.R = randomRotation(d);
  p.dw = dw;
  return p;
}

void planeDirection(Draws& d, i64& x, i64& y) {
  // 325² = x² + y²: (325, 0), 65·(3, 4), 25·(5, 12), 13·(7, 24), 5·(16, 63), 5·(33, 56).
  static const i64 kBase[][2] = {{325, 0}, {195, 260}, {125, 300}, {91, 312}, {80, 315}, {165, 280}};
  const auto& b = kBase[d.range(0, 5)];
  x = b[0], y = b[1];
  if (d.chance(50)) std::swap(x, y);
  if (d.chance(50)) x = -x;
  if (d.chance(50)) y = -y;
}

int randomSign(Draws& d) { return d.chance(50) ? 1 : -1; }

// ----------------------------------------------------------------------------------------
// [SECTION] bodies, poses and axes
// ----------------------------------------------------------------------------------------

/// Mass in grams [mass_lo, mass_hi]; principal moments from second moments s_i = m k_i² (k_i in
/// mm, [k_lo, k_hi]) of a mass distribution: I_1 = s_2 + s_3, I_2 = s_1 + s_3, I_3 = s_1 + s_2,
/// positive and each no larger than the sum of the others (the triangle inequality); the
/// principal axes turned by a random rational rotation (25 %: none), I = M diag(I) Mᵀ / n² in
/// exact integers of 10⁻⁹ kg·m² over n²; the centre of mass within ±com_u [U].
std::string bodyText(Draws& d, i64 mass_lo, i64 mass_hi, i64 k_lo, i64 k_hi, i64 com_u) {
  const i64 mg = d.range(mass_lo, mass_hi);
  i64 s[3];
  for (i64& x : s) {
    const i64 k = d.range(k_lo, k_hi);
    x = mg * k * k;
  }
  const i64 D[3] = {s[1] + s[2], s[0] + s[2], s[0] + s[1]};
  const RatRot R = d.chance(25) ? RatRot{} : randomRotation(d);
  i64 I[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      I[i][j] = 0;
      for (int k = 0; k < 3; ++k) I[i][j] += R.M[i][k] * R.M[j][k] * D[k];
    }
  const i64 den = R.n * R.n * 1000000000;
  i64 c[3];
  for (i64& x : c) x = d.range(-com_u, com_u);
  return "mass: " + frac(mg, 1000) + ", com: [" + len(c[0]) + ", " + len(c[1]) + ", " + len(c[2]) + "], inertia: [" +
         frac(I[0][0], den) + ", " + frac(I[1][1], den) + ", " + frac(I[2][2], den) + ", " + frac(I[0][1], den) + ", " +
         frac(I[0][2], den) + ", " + frac(I[1][2], den) + "]";
}

std::string mainBody(Draws& d) { return bodyText(d, 100, 20000, 5, 300, 20000); }
std::string gearBody(Draws& d) { return bodyText(d, 10, 2000, 3, 60, 2000); }

/// A random pose of a port: xyz within ±0.4 m; rpy_deg in hundredths of a degree (70 %).
std::string randomPose(Draws& d) {
  i64 p[3], a[3];
  for (i64& x : p) x = d.range(-40000, 40000);
  std::string t = "xyz: [" + len(p[0]) + ", " + len(p[1]) + ", " + len(p[2]) + "]";
  if (d.chance(70)) {
    for (i64& x : a) x = d.range(-18000, 18000);
    t += ", rpy_deg: [" + frac(a[0], 100) + ", " + frac(a[1], 100) + ", " + frac(a[2], 100) + "]";
  }
  return t;
}

/// A joint axis: omitted (the default z, 20 %), a signed unit axis (15 %) or a random integer direction.
std::string randomAxis(Draws& d) {
  const int r = static_cast<int>(d.range(0, 99));
  if (r < 20) return "";
  if (r < 35) {
    i64 a[3] = {0, 0, 0};
    const i64 k = d.range(0, 2);
    a[k] = d.chance(50) ? 1 : -1;
    return ", axis: " + ints(a[0], a[1], a[2]);
  }
  i64 a[3];
  do {
    for (i64& x : a) x = d.range(-99, 99);
  } while (a[0] * a[0] + a[1] * a[1] + a[2] * a[2] < 100);
  return ", axis: " + ints(a[0], a[1], a[2]);
}

// ----------------------------------------------------------------------------------------
// [SECTION] modules, links and ports
// ----------------------------------------------------------------------------------------

int ModuleSpec::addMain(LinkSpec l) {
  links.push_back(std::move(l));
  pool.push_back({static_cast<int>(links.size()) - 1, ""});
  return static_cast<int>(links.size()) - 1;
}

std::string addPort(LinkSpec& l, const std::string& pose) {
  const std::string name = "p" + std::to_string(++l.port_count);
  l.ports.push_back("{name: " + name + ", " + pose + "}");
  return l.name + "." + name;
}

namespace {

/// The parent-side reference for a new joint from `a`: the gateway, the link's origin (once,
/// 15 %) or a fresh port at a random pose.
std::string parentRef(Draws& d, ModuleSpec& m, const Attach& a) {
  if (!a.gateway.empty()) return a.gateway;
  LinkSpec& l = m.links[a.link];
  if (!l.origin_used && d.chance(15)) {
    l.origin_used = true;
    return l.name;
  }
  return addPort(l, randomPose(d));
}

/// The child-side reference on a new link: its origin (60 %) or a port at a random pose.
std::string childRef(Draws& d, LinkSpec& l) {
  if (d.chance(60)) {
    l.origin_used = true;
    return l.name;
  }
  return addPort(l, randomPose(d));
}

/// A pool entry to hang a tree link from: the last one (a chain, 55 %) or any.
Attach pickAttach(Draws& d, ModuleSpec& m) {
  if (m.last >= 0 && d.chance(55)) return m.pool[m.last];
  return m.pool[d.range(0, static_cast<i64>(m.pool.size()) - 1)];
}

/// Removes a used gateway from the pool (a port takes one joint).
void consume(ModuleSpec& m, const Attach& a) {
  if (a.gateway.empty()) return;
  for (size_t i = 0; i < m.pool.size(); ++i)
    if (m.pool[i].gateway == a.gateway) {
      m.pool.erase(m.pool.begin() + static_cast<long>(i));
      if (m.last == static_cast<int>(i))
        m.last = -1;
      else if (m.last > static_cast<int>(i))
        --m.last;
      return;
    }
}

/// A new main link of `m` (8 %: massless), in its pool: its index.
int newLink(Draws& d, ModuleSpec& m) {
  LinkSpec l;
  l.name = m.prefix + std::to_string(++m.links_made);
  if (!d.chance(8)) l.body = mainBody(d);
  return m.addMain(std::move(l));
}

/// The name of a new joint of `m`.
std::string newJointName(ModuleSpec& m) { return "j" + std::to_string(++m.joints_made); }

// ----------------------------------------------------------------------------------------
// [SECTION] random trees and sub-modules
// ----------------------------------------------------------------------------------------

/// Limits, friction and an initial value for a tree joint of `type`, sometimes.
std::string jointExtras(Draws& d, const std::string& type) {
  std::string t;
  if (type == "fixed") return t;
  const bool angular = type != "prismatic";
  if (d.chance(25)) {
    t += ", limits: {";
    const bool deg = angular && d.chance(50);
    const i64 lo = deg ? d.range(10, 180) : d.range(100, 3000);
    const i64 hi = deg ? d.range(10, 180) : d.range(100, 3000);
    if (deg)
      t += "lower_deg: " + std::to_string(-lo) + ", upper_deg: " + std::to_string(hi);
    else
      t += "lower: " + frac(-lo, 1000) + ", upper: " + frac(hi, 1000);
    if (d.chance(50)) {
      const i64 velocity = d.range(100, 5000);
      const i64 effort = d.range(1, 5000);
      t += ", velocity: " + frac(velocity, 1000) + ", effort: " + frac(effort, 10);
    }
    t += "}";
  }
  if (d.chance(10)) {
    const i64 viscous = d.range(0, 500);
    const i64 coulomb = d.range(0, 500);
    t += ", friction: {viscous: " + frac(viscous, 100) + ", coulomb: " + frac(coulomb, 100) + "}";
  }
  if (d.chance(15)) t += ", initial: " + frac(d.range(-1000, 1000), 1000);
  return t;
}

/// A main tree link hung from a random pool entry of `m` by a random joint: revolute 48 %,
/// prismatic 24 %, fixed 12 %, screw 3 % (pitch within ±0.05 m/rad), spherical 6 %, universal 7 %.
void addTreeLink(Gen& g, ModuleSpec& m) {
  Draws& d = g.d;
  const Attach a = pickAttach(d, m);
  const std::string parent = parentRef(d, m, a);
  consume(m, a);
  const int r = static_cast<int>(d.range(0, 99));
  const std::string type = r < 48   ? "revolute"
                           : r < 72 ? "prismatic"
                           : r < 84 ? "fixed"
                           : r < 87 ? "screw"
                           : r < 93 ? "spherical"
                                    : "universal";
  const int li = newLink(d, m);
  const std::string child = childRef(d, m.links[li]);
  std::string j = "{name: " + newJointName(m) + ", type: " + type + ", parent: " + parent + ", child: " + child;
  if (type == "revolute" || type == "prismatic" || type == "screw") j += randomAxis(d);
  if (type == "screw") j += ", pitch: " + frac(d.range(-500, 500), 10000);
  j += jointExtras(d, type) + "}";
  m.joints.push_back(j);
  m.last = static_cast<int>(m.pool.size()) - 1;
  if (type == "screw" || type == "spherical" || type == "universal") g.out.kinds.push_back(type + " joint");
  ++g.out.main_links;
}

/// An inline sub-module of `parent` with a random tree (1–4 links; 15 % a sub-module of its
/// own, down to depth 2), gateways `mount` (its root) and `flange`, attached to `parent` by a
/// main joint to `mount`; `flange` joins parent's pool.
void addSubModule(Gen& g, ModuleSpec& parent, int depth) {
  Draws& d = g.d;
  ModuleSpec& s = g.store.emplace_back();
  g.modules.push_back(&s);
  s.name = "sub" + std::to_string(++g.subs_made);
  s.path = parent.full(s.name);
  s.prefix = "S";
  s.parent = &parent;
  const int root = newLink(d, s);
  ++g.out.main_links;
  std::string mount;
  if (d.chance(50)) {
    s.links[root].origin_used = true;
    mount = s.links[root].name;
  } else {
    mount = addPort(s.links[root], randomPose(d));
  }
  const int extra = static_cast<int>(d.range(0, 3));
  for (int i = 0; i < extra; ++i) addTreeLink(g, s);
  if (depth < 2 && d.chance(15)) addSubModule(g, s, depth + 1);
  LinkSpec& fl = s.links[d.range(0, static_cast<i64>(s.links.size()) - 1)];
  const std::string flange = addPort(fl, randomPose(d));
  s.gateways.push_back("{name: mount, port: " + mount + "}");
  s.gateways.push_back("{name: flange, port: " + flange + "}");
  // The joint into the sub-module, in the parent.
  const Attach a = pickAttach(d, parent);
  const std::string from = parentRef(d, parent, a);
  consume(parent, a);
  const int r = static_cast<int>(d.range(0, 99));
  const std::string type = r < 50 ? "revolute" : r < 80 ? "prismatic" : "fixed";
  std::string j =
      "{name: " + newJointName(parent) + ", type: " + type + ", parent: " + from + ", child: " + s.name + ".mount";
  if (type != "fixed") j += randomAxis(d);
  parent.joints.push_back(j + jointExtras(d, type) + "}");
  parent.pool.push_back({-1, s.name + ".flange"});
  parent.subs.push_back(&s);
  ++g.out.submodules;
  g.out.kinds.push_back(depth > 1 ? "nested sub-module" : "sub-module");
  g.out.features.push_back("sub-module " + s.path + " (" + std::to_string(s.links.size()) + " links) on " + from);
}

// ----------------------------------------------------------------------------------------
// [SECTION] the scene
// ----------------------------------------------------------------------------------------

/// A random main link of `m` (the ground included) to put a feature on.
int featureLink(Draws& d, const ModuleSpec& m) {
  std::vector<int> mains;
  for (size_t i = 0; i < m.links.size(); ++i)
    if (m.links[i].main) mains.push_back(static_cast<int>(i));
  return mains[d.range(0, static_cast<i64>(mains.size()) - 1)];
}

/// `m`'s body (links, joints, meshes, gateways, modules) as YAML at indentation `ind`.
void emitBody(std::string& s, const ModuleSpec& m, const std::string& ind) {
  s += ind + "links:\n";
  for (const LinkSpec& l : m.links) {
    s += ind + "  - {name: " + l.name + (l.body.empty() ? "" : ", " + l.body) + l.extra;
    if (!l.ports.empty()) {
      s += ", ports: [";
      for (size_t i = 0; i < l.ports.size(); ++i) s += (i ? ", " : "") + l.ports[i];
      s += "]";
    }
    s += "}\n";
  }
  auto list = [&](const char* key, const std::vector<std::string>& items) {
    if (items.empty()) return;
    s += ind + key + ":\n";
    for (const std::string& x : items) s += ind + "  - " + x + "\n";
  };
  list("joints", m.joints);
  list("meshes", m.meshes);
  list("gateways", m.gateways);
  if (!m.subs.empty()) {
    s += ind + "modules:\n";
    for (const ModuleSpec* sub : m.subs) {
      s += ind + "  - name: " + sub->name + "\n";
      if (!sub->level.empty()) s += ind + "    level: " + sub->level + "\n";
      emitBody(s, *sub, ind + "    ");
    }
  }
}

/// The level in force of `m`: its own, else its parent's, the top's default high.
std::string levelOf(const ModuleSpec& m) {
  if (!m.level.empty()) return m.level;
  return m.parent ? levelOf(*m.parent) : "high";
}

}  // namespace

}  // namespace gen

std::string GeneratedScene::summary() const {
  std::string s = "seed " + std::to_string(seed) + ": " + std::to_string(main_links) + " main tree links";
  for (const std::string& f : features) s += "; " + f;
  return s;
}

GeneratedScene generateScene(std::uint64_t seed) {
  using namespace gen;
  Gen g(seed);
  Draws& d = g.d;
  g.out.seed = seed;
  ModuleSpec& top = g.store.emplace_back();
  g.modules.push_back(&top);
  top.name = "random_" + std::to_string(seed);
  top.prefix = "L";
  LinkSpec base;
  base.name = "base";
  top.addMain(std::move(base));
  // The trees: the top's first links, sub-modules, features on any module's main links, then
  // a few more links anywhere (they may hang from the features' main links and the flanges).
  const int first = static_cast<int>(d.range(1, 7));
  for (int i = 0; i < first; ++i) addTreeLink(g, top);
  const int subs = d.chance(30) ? static_cast<int>(d.range(1, 2)) : 0;
  for (int i = 0; i < subs; ++i) addSubModule(g, top, 1);
  const int loops = d.chance(35) ? (d.chance(20) ? 2 : 1) : 0;
  const int trains = d.chance(40) ? (d.chance(15) ? 2 : 1) : 0;
  for (int i = 0; i < loops + trains; ++i) {
    ModuleSpec& m = *g.modules[d.range(0, static_cast<i64>(g.modules.size()) - 1)];
    const int link = featureLink(d, m);
    if (i < loops)
      addLoop(g, m, link);
    else
      addGearTrain(g, m, link);
  }
  for (ModuleSpec* m : g.modules) {
    const int more = static_cast<int>(d.range(0, m == &top ? 3 : 1));
    for (int i = 0; i < more && !m->pool.empty(); ++i) addTreeLink(g, *m);
  }
  // Levels: a module with a transmission mostly at the low level, where its meshes and
  // transmission loops are present; others inherit or take one of their own.
  for (ModuleSpec* m : g.modules) {  // parents before their sub-modules
    const int r = static_cast<int>(d.range(0, 99));
    if (m->transmission)
      m->level = r < 70 ? "low" : r < 85 ? "intermediate" : "high";
    else
      m->level = r < 50 ? "" : r < 80 ? "high" : r < 90 ? "low" : "intermediate";
    if (m->driven_by_parent && m->level == "low" && levelOf(*m->parent) != "low") m->level = "";
    if (m != &top && !m->level.empty()) g.out.features.push_back("level of " + m->path + ": " + m->level);
  }
  std::string& s = g.out.text;
  s = "# Random scene of tests/engine/model/random_model_test (seed " + std::to_string(seed) + ")\n";
  s += "module: " + top.name + "\nground: base\n";
  if (!top.level.empty()) {
    s += "level: " + top.level + "\n";
    g.out.features.push_back("level of the top: " + top.level);
  }
  emitBody(s, top, "");
  return g.out;
}

}  // namespace rs::testing
