// Gear trains of the random-scene generator (generator_detail.hpp) on a valid carrier: the link
// in which both axes of every mesh are fixed, every joint between it and a gear turning about
// that gear's axis (Assumption 1 of the RSTATION paper). A motor (actuation motor) drives a main
// output joint (actuation transmission) through the train at the module's low level.
//
// The train lies in a feature frame P on the carrier, every shaft axis along its normal n
// (± at random), the gears' centres at exact rational points (Pythagorean directions over 325).
// A gear joint's parent port may be turned by quarter turns (Quarter): its axis and the points
// on the link it carries are then written in the turned axes (Qᵀ). With ω = σ q̇ a joint's turn
// about n (σ its axis' sign against n), each mesh adds one no-slip relation (RateRelation),
// derived below from where the gears are, never from the engine's gear extraction.
#include "tests/engine/model/random_model_test/generator_detail.hpp"

namespace rs::testing::gen {

namespace {

/// Gear modules [U]: 0.5, 1, 1.5, 2, 2.5 and 3 mm.
i64 randomModule(Draws& d) { return 50 * d.range(1, 6); }

/// The gear spec text of a spur gear: {teeth, module}.
std::string toothed(i64 teeth, i64 module_u) {
  return "gear: {teeth: " + std::to_string(teeth) + ", module: " + len(module_u) + "}";
}

/// The gear in mesh on one shaft: the joint that turns the shaft (full name), that joint's
/// sign against n, the gear's pitch radius [U] and module (0: a pulley), and its link.
struct Shaft {
  std::string joint;
  int sign = 1;
  i64 radius = 0;
  i64 module_u = 0;
  std::string link;
};

/// What every train shares: the module, the carrier, names, ports and the relations.
struct Train {
  Gen& g;
  ModuleSpec& m;
  int carrier;
  std::string f;  ///< name prefix
  Plane P;
  int meshes = 0;
  /// A transmission link with a gear spec (and a motor rotor), hosted by `host`.
  void gearLink(const std::string& name, const std::string& host, const std::string& gear, bool motor) {
    LinkSpec l;
    l.name = name;
    l.main = false;
    l.body = gearBody(g.d);
    l.extra = ", role: transmission, host: " + host + ", " + gear;
    if (motor) l.extra += ", motor: {rotor_inertia: " + frac(g.d.range(1, 1000), 10000000) + "}";
    m.links.push_back(std::move(l));
  }
  /// A transmission joint hosted by `host` (actuation motor when `motor`), sometimes at an
  /// initial turn where the gears engage (the gear rows hold for q − q_init).
  void transmissionJoint(const std::string& name, const std::string& type, const std::string& parent,
                         const std::string& child, const std::string& axis, const std::string& host, bool motor) {
    m.joints.push_back("{name: " + name + ", type: " + type + ", role: transmission, host: " + host +
                       ", parent: " + parent + ", child: " + child + (axis.empty() ? "" : ", axis: " + axis) +
                       (motor ? ", actuation: motor" : "") + (type == "fixed" ? "" : initial()) + "}");
  }
  /// ", initial: x", |x| ≤ 3 (30 %), or "".
  std::string initial() { return g.d.chance(30) ? ", initial: " + frac(g.d.range(-3000, 3000), 1000) : ""; }
  /// A port on the carrier at the plane point w / dw, turned by q.
  std::string carrierPort(i64 w0, i64 w1, i64 w2, const Quarter& q) {
    return addPort(m.links[carrier], "xyz: " + P.at(w0, w1, w2).text() + q.rpy);
  }
  /// A mesh between local links a and b (in random order) and its no-slip relation.
  void mesh(const std::string& type, const std::string& a, const std::string& b, const std::string& more,
            std::vector<std::pair<std::string, double>> terms) {
    const std::string name = f + "m" + std::to_string(++meshes);
    const bool swap = g.d.chance(50);
    m.meshes.push_back("{name: " + name + ", type: " + type + ", a: " + (swap ? b : a) + ", b: " + (swap ? a : b) +
                       more + "}");
    g.out.relations.push_back({m.path, true, m.full(name), std::move(terms)});
    ++g.out.meshes;
  }
  /// The main output link (in the pool), turned by a main joint from the carrier port `from`:
  /// actuation transmission (driven through the train at the low level) unless told otherwise.
  int output(const std::string& name, const std::string& type, const std::string& from, const std::string& axis,
             const std::string& gear, const std::string& actuation = "transmission") {
    LinkSpec l;
    l.name = f + name;
    l.body = mainBody(g.d);
    if (!gear.empty()) l.extra = ", " + gear;
    l.origin_used = true;
    const int i = m.addMain(std::move(l));
    m.joints.push_back("{name: " + f + name + ", type: " + type + ", parent: " + from + ", child: " + f + name +
                       ", axis: " + axis + ", actuation: " + actuation + initial() + "}");
    return i;
  }
  /// The carrier's local name (the host of the transmission elements on it).
  std::string host() const { return m.links[carrier].name; }
  /// Metres of u units U.
  static double metres(i64 u) { return static_cast<double>(u) / static_cast<double>(kU); }
  /// Records the train among the features: its kind, and what to say of it.
  void done(const std::string& kind, const std::string& note = "") {
    ++g.out.gear_trains;
    m.transmission = true;
    g.out.kinds.push_back(kind);
    g.out.features.push_back(kind + note + " " + m.full(f + "*") + " on " + m.full(host()));
  }
};

/// A train of 1–4 stages: the main output gear at the plane's origin (30 %: a transmission gear
/// fixed onto the output link), then idlers (some compound: a second gear fixed on the shaft)
/// out to the motor. Stages: spur (external, centres r_a + r_b apart), internal (a ring around
/// the gear, r_b − r_a), belt or chain (any distance, open or crossed). No slip relative to the
/// carrier: spur r_a ω_a + r_b ω_b = 0, internal and open belts r_a ω_a − r_b ω_b = 0, crossed
/// belts r_a ω_a + r_b ω_b = 0.
void spurTrain(Train& t) {
  Draws& d = t.g.d;
  const int stages = static_cast<int>(d.range(1, 4));
  Shaft cur;
  cur.module_u = randomModule(d);
  const i64 z_out = d.range(16, 80);
  cur.radius = cur.module_u * z_out / 2;
  cur.sign = randomSign(d);
  const Quarter q_out = randomQuarter(d);
  const bool fixed_gear = d.chance(30);
  const std::string out_port = t.carrierPort(0, 0, 0, q_out);
  const int out = t.output("out", "revolute", out_port, t.P.dir(0, 0, 1, cur.sign, &q_out),
                           fixed_gear ? "" : toothed(z_out, cur.module_u));
  cur.joint = t.m.full(t.f + "out");
  cur.link = t.f + "out";
  std::string kinds;
  if (fixed_gear) {
    // On the output link, whose axes are the port's: the gear's axis Qᵀ n (any sense), given.
    const std::string gname = t.f + "outgear";
    const std::string seat = addPort(t.m.links[out], "xyz: [0, 0, 0]");
    const int sense = randomSign(d);
    t.gearLink(gname, t.f + "out",
               "gear: {teeth: " + std::to_string(z_out) + ", module: " + len(cur.module_u) +
                   ", axis: " + t.P.dir(0, 0, 1, sense, &q_out) + ", center: [0, 0, 0]}",
               false);
    t.transmissionJoint(gname, "fixed", seat, gname, "", t.f + "out", false);
    cur.link = gname;
    kinds = "fixed-on-output";
  }
  i64 wx = 0, wy = 0, wz = 0;  // the current gear's centre, plane coordinates (U / 325)
  for (int s = 1; s <= stages; ++s) {
    const bool last = s == stages;
    const int r = static_cast<int>(d.range(0, 99));
    std::string type = r < 55 ? "spur" : r < 70 ? "internal" : r < 85 ? "belt" : "chain";
    if (cur.module_u == 0 && (type == "spur" || type == "internal")) type = "belt";
    i64 x, y;
    planeDirection(d, x, y);
    Shaft next;
    next.sign = randomSign(d);
    std::string gear, more;
    i64 distance = 0;   // centre distance [U]
    double k_next = 0;  // the relation's coefficient per unit r_next ω_next
    if (type == "spur" || type == "internal") {
      next.module_u = cur.module_u;
      const bool ring = type == "internal";
      const i64 z = ring ? 2 * cur.radius / cur.module_u + d.range(8, 40) : d.range(12, 60);
      next.radius = next.module_u * z / 2;
      gear = toothed(z, next.module_u);
      distance = ring ? next.radius - cur.radius : cur.radius + next.radius;
      k_next = ring ? -1 : 1;
    } else {
      next.module_u = 0;
      next.radius = d.range(800, 6000);
      gear = "gear: {pitch_radius: " + len(next.radius) + "}";
      const i64 lo = cur.radius + next.radius + 1000;
      distance = d.range(lo, lo + 30000);
      const bool crossed = d.chance(30);
      if (crossed) more += ", crossed: true";
      if (d.chance(40)) more += ", center_distance: " + len(distance);
      k_next = crossed ? 1 : -1;
    }
    wx += distance * x, wy += distance * y;
    if (d.chance(20)) wz += 325 * d.range(-1000, 1000);  // an axial offset along the shafts
    const std::string name = t.f + "g" + std::to_string(s);
    next.link = name;
    next.joint = t.m.full(name);
    const Quarter q = randomQuarter(d);
    t.gearLink(name, t.host(), gear, last);
    t.transmissionJoint(name, "revolute", t.carrierPort(wx, wy, wz, q), name, t.P.dir(0, 0, 1, next.sign, &q), t.host(),
                        last);
    t.mesh(type, cur.link, next.link, more,
           {{cur.joint, Train::metres(cur.radius) * cur.sign},
            {next.joint, k_next * Train::metres(next.radius) * next.sign}});
    kinds += (kinds.empty() ? "" : " ") + type;
    cur = next;
    if (!last && d.chance(30)) {
      // A compound gear: a second gear fixed on this shaft, its axis given in the shaft's axes.
      const std::string cname = name + "b";
      const int shaft = static_cast<int>(t.m.links.size()) - 1;
      Shaft c = cur;
      c.link = cname;
      const bool pulley = d.chance(30);
      c.module_u = pulley ? 0 : randomModule(d);
      std::string cgear;
      if (pulley) {
        c.radius = d.range(800, 6000);
        cgear = "gear: {pitch_radius: " + len(c.radius);
      } else {
        const i64 z = d.range(12, 60);
        c.radius = c.module_u * z / 2;
        cgear = "gear: {teeth: " + std::to_string(z) + ", module: " + len(c.module_u);
      }
      cgear += ", axis: " + t.P.dir(0, 0, 1, randomSign(d), &q) + ", center: [0, 0, 0]}";
      const std::string seat = addPort(t.m.links[shaft], "xyz: [0, 0, 0]");
      t.gearLink(cname, t.host(), cgear, false);
      t.transmissionJoint(cname, "fixed", seat, cname, "", t.host(), false);
      cur = c;
      kinds += "+compound";
    }
  }
  t.done("gear train", " (" + kinds + ")");
}

/// A bevel pair: the main output gear G at the plane's origin about n, the motor's gear M about
/// h_M at the shaft angle Σ (cos Σ = ca/cc, sin Σ = sb/cc), the axes meeting at the apex O. With
/// h_G = s n and h_M the half-axes from O towards each gear, the pitch circle centres lie
/// L_G = (r_M + r_G cos Σ)/sin Σ and L_M = (r_G + r_M cos Σ)/sin Σ from O (both > 0: each cone's
/// half-angle below 90°). The pitch point P = O + (r_M h_G + r_G h_M)/sin Σ moves alike on both,
/// ω'_G h_G × (P − O) = ω'_M h_M × (P − O) with ω' the rates about the half-axes, so
/// r_G ω'_G + r_M ω'_M = 0.
void bevel(Train& t) {
  Draws& d = t.g.d;
  static const i64 kSigma[][3] = {{0, 1, 1}, {3, 4, 5}, {-3, 4, 5}, {4, 3, 5}, {5, 12, 13}, {-5, 12, 13}};
  const auto& sg = kSigma[d.range(0, 5)];
  const i64 ca = sg[0], sb = sg[1], cc = sg[2];
  const i64 mod = randomModule(d);
  i64 zG, zM, LGn, LMn;
  do {
    zG = d.range(12, 60), zM = d.range(12, 60);
    LGn = (mod * zM / 2) * cc + (mod * zG / 2) * ca;  // L_G · sb
    LMn = (mod * zG / 2) * cc + (mod * zM / 2) * ca;  // L_M · sb
  } while (LGn <= 0 || LMn <= 0);
  const i64 rG = mod * zG / 2, rM = mod * zM / 2;
  t.P.dw = 325 * sb * cc;
  const int s = randomSign(d);
  i64 x, y;
  planeDirection(d, x, y);
  // c_M = O + L_M h_M, O = −s L_G n, h_M = (ca/cc) s n + (sb/cc)(x, y)/325, over dw = 325 sb cc.
  const i64 cz = s * 325 * (LMn * ca - LGn * cc);
  const int sigma_G = randomSign(d), sigma_M = randomSign(d);
  const Quarter qG = randomQuarter(d), qM = randomQuarter(d);
  const int out = t.output("out", "revolute", t.carrierPort(0, 0, 0, qG), t.P.dir(0, 0, 1, sigma_G, &qG),
                           "gear: {teeth: " + std::to_string(zG) + ", module: " + len(mod) + ", center: [0, 0, 0]}");
  const std::string name = t.f + "motor";
  t.gearLink(name, t.host(), "gear: {teeth: " + std::to_string(zM) + ", module: " + len(mod) + ", center: [0, 0, 0]}",
             true);
  t.transmissionJoint(name, "revolute", t.carrierPort(LMn * sb * x, LMn * sb * y, cz, qM), name,
                      t.P.dir(sb * x, sb * y, s * ca * 325, sigma_M, &qM), t.host(), true);
  // ω'_G = (σ_G n)·(s n) q̇_G = σ_G s q̇_G;  ω'_M = σ_M q̇_M.
  t.mesh("bevel", t.m.links[out].name, name, "",
         {{t.m.full(t.m.links[out].name), Train::metres(rG) * sigma_G * s},
          {t.m.full(name), Train::metres(rM) * sigma_M}});
  t.done("bevel pair", " (cos Σ = " + std::to_string(ca) + "/" + std::to_string(cc) + ")");
}

/// A rack on a main prismatic joint along the plane's x axis through its origin, driven by a
/// motor pinion about n at (along, y_p, 0), |y_p| = r. The pitch point is the foot of the common
/// perpendicular, −y_p ŷ from the pinion's axis; a turn ω about +n moves it at
/// ω n × (−y_p ŷ) = ω y_p x̂, so no slip is σ_r q̇_r − y_p σ_p q̇_p = 0.
void rack(Train& t) {
  Draws& d = t.g.d;
  t.P.dw = 1;  // plane coordinates in U
  const i64 mod = randomModule(d), z = d.range(12, 60);
  const i64 r = mod * z / 2;
  const i64 yp = d.chance(50) ? r : -r, along = d.range(-5000, 5000);
  const int sigma_r = randomSign(d), sigma_p = randomSign(d);
  const Quarter qr = randomQuarter(d), qp = randomQuarter(d);
  const int out = t.output("rack", "prismatic", t.carrierPort(0, 0, 0, qr), t.P.dir(1, 0, 0, sigma_r, &qr),
                           "gear: {rack: true, module: " + len(mod) + "}");
  const std::string name = t.f + "pinion";
  t.gearLink(name, t.host(), toothed(z, mod), true);
  t.transmissionJoint(name, "revolute", t.carrierPort(along, yp, 0, qp), name, t.P.dir(0, 0, 1, sigma_p, &qp), t.host(),
                      true);
  t.mesh("rack", t.m.links[out].name, name, "",
         {{t.m.full(t.m.links[out].name), double(sigma_r)}, {t.m.full(name), -Train::metres(yp) * sigma_p}});
  t.done("rack and pinion");
}

/// A planetary train about n: the planet carrier K (the main output) and the sun (a motor) turn
/// on the carrier link at the origin, 1–3 planets on pins of K r_s + r_p out, and a ring
/// (z_r = z_s + 2 z_p) fixed to the carrier link or turned by a second motor. Relative to K
/// (Willis):  sun–planet  r_s (ω_s − ω_K) + r_p ω_p = 0,  ring–planet  r_r (ω_r − ω_K) − r_p ω_p = 0.
void planetary(Train& t) {
  Draws& d = t.g.d;
  t.P.dw = 325;
  const i64 mod = randomModule(d), zs = 2 * d.range(6, 20), zp = 2 * d.range(6, 15), zr = zs + 2 * zp;
  const i64 rs = mod * zs / 2, rp = mod * zp / 2, rr = mod * zr / 2;
  const int sK = randomSign(d), sS = randomSign(d), sR = randomSign(d);
  const bool ring_motor = d.chance(40);
  const Quarter qK = randomQuarter(d), qS = randomQuarter(d), qR = randomQuarter(d);
  const int out = t.output("arm", "revolute", t.carrierPort(0, 0, 0, qK), t.P.dir(0, 0, 1, sK, &qK), "");
  const std::string kname = t.m.links[out].name, kjoint = t.m.full(kname);
  const std::string sun = t.f + "sun", ring = t.f + "ring";
  t.gearLink(sun, t.host(), toothed(zs, mod), true);
  t.transmissionJoint(sun, "revolute", t.carrierPort(0, 0, 0, qS), sun, t.P.dir(0, 0, 1, sS, &qS), t.host(), true);
  if (ring_motor) {
    t.gearLink(ring, t.host(), toothed(zr, mod), true);
    t.transmissionJoint(ring, "revolute", t.carrierPort(0, 0, 0, qR), ring, t.P.dir(0, 0, 1, sR, &qR), t.host(), true);
  } else {
    t.gearLink(ring, t.host(),
               "gear: {teeth: " + std::to_string(zr) + ", module: " + len(mod) + ", axis: " + t.P.dir(0, 0, 1, 1, &qR) +
                   ", center: [0, 0, 0]}",
               false);
    t.transmissionJoint(ring, "fixed", t.carrierPort(0, 0, 0, qR), ring, "", t.host(), false);
  }
  const int planets = static_cast<int>(d.range(1, 3));
  for (int i = 1; i <= planets; ++i) {
    i64 x, y;
    planeDirection(d, x, y);
    const std::string p = t.f + "planet" + std::to_string(i);
    const int sp = randomSign(d);
    // The pin in K's frame: K's origin is the plane's, its axes the port's (Qᵀ).
    const std::string pin =
        addPort(t.m.links[out], "xyz: " + turned(t.P.at((rs + rp) * x, (rs + rp) * y, 0, false), qK).text());
    t.gearLink(p, kname, toothed(zp, mod), false);
    t.transmissionJoint(p, "revolute", pin, p, t.P.dir(0, 0, 1, sp, &qK), kname, false);
    t.mesh("spur", sun, p, "",
           {{t.m.full(sun), Train::metres(rs) * sS},
            {kjoint, -Train::metres(rs) * sK},
            {t.m.full(p), Train::metres(rp) * sp}});
    std::vector<std::pair<std::string, double>> terms = {{kjoint, -Train::metres(rr) * sK},
                                                         {t.m.full(p), -Train::metres(rp) * sp}};
    if (ring_motor) terms.push_back({t.m.full(ring), Train::metres(rr) * sR});
    t.mesh("internal", ring, p, "", terms);
  }
  t.done("planetary", " (" + std::to_string(planets) + " planets, ring " + (ring_motor ? "driven)" : "fixed)"));
}

/// A belt across a joint: the main arm A turns about n on the carrier link (driven directly);
/// the motor's pulley D turns on the carrier link coaxially with A's joint, so its axis is
/// fixed in A too (A is the belt's carrier); the driven pulley E turns on a pin of A (a main
/// link, 50 %, else a transmission pulley). Relative to A:  r_D (ω_D − ω_A) ∓ r_E ω_E = 0
/// (open −, crossed +).
void beltArm(Train& t) {
  Draws& d = t.g.d;
  t.P.dw = 325;
  const int sA = randomSign(d), sD = randomSign(d), sE = randomSign(d);
  const Quarter qA = randomQuarter(d), qD = randomQuarter(d);
  const int arm = t.output("arm", "revolute", t.carrierPort(0, 0, 0, qA), t.P.dir(0, 0, 1, sA, &qA), "", "direct");
  const std::string aname = t.m.links[arm].name, ajoint = t.m.full(aname);
  const i64 rD = d.range(800, 6000), rE = d.range(800, 6000), wz = 325 * d.range(-3000, 3000);
  i64 x, y;
  planeDirection(d, x, y);
  const i64 lo = rD + rE + 1000, distance = d.range(lo, lo + 30000);
  const bool crossed = d.chance(30);
  const std::string drive = t.f + "drive", driven = t.f + "driven";
  t.gearLink(drive, t.host(), "gear: {pitch_radius: " + len(rD) + "}", true);
  t.transmissionJoint(drive, "revolute", t.carrierPort(0, 0, wz, qD), drive, t.P.dir(0, 0, 1, sD, &qD), t.host(), true);
  const std::string pin =
      addPort(t.m.links[arm], "xyz: " + turned(t.P.at(distance * x, distance * y, wz, false), qA).text());
  const std::string axis = t.P.dir(0, 0, 1, sE, &qA);
  if (d.chance(50)) {
    LinkSpec l;
    l.name = driven;
    l.body = mainBody(d);
    l.extra = ", gear: {pitch_radius: " + len(rE) + "}";
    l.origin_used = true;
    t.m.addMain(std::move(l));
    t.m.joints.push_back("{name: " + driven + ", type: revolute, parent: " + pin + ", child: " + driven +
                         ", axis: " + axis + ", actuation: transmission}");
  } else {
    t.gearLink(driven, aname, "gear: {pitch_radius: " + len(rE) + "}", false);
    t.transmissionJoint(driven, "revolute", pin, driven, axis, aname, false);
  }
  std::string more = crossed ? ", crossed: true" : "";
  if (d.chance(40)) more += ", center_distance: " + len(distance);
  const std::string type = d.chance(50) ? "belt" : "chain";
  t.mesh(type, drive, driven, more,
         {{t.m.full(drive), Train::metres(rD) * sD},
          {ajoint, -Train::metres(rD) * sA},
          {t.m.full(driven), (crossed ? 1.0 : -1.0) * Train::metres(rE) * sE}});
  t.done(type + " across a joint", std::string(crossed ? " (crossed)" : " (open)") + " across " + ajoint);
}

/// A mesh into a sub-module (FORMAT.md: a mesh joins gear bodies of its module's scope, links
/// or sub-modules' gateways onto gear links): a new inline sub-module, fixed to the carrier,
/// turns a main gear G (actuation transmission) on its housing and shows it as its gateway
/// `gear`; the parent's motor pinion on the carrier meshes with `sub.gear`. The mesh is the
/// parent's, present at the parent's low level (G, a main link, is present at every level).
/// Spur, both relative to the carrier:  r_p σ_p q̇_p + r_G σ_G q̇_G = 0.
void subModuleGear(Train& t) {
  Draws& d = t.g.d;
  t.P.dw = 325;
  ModuleSpec& s = t.g.store.emplace_back();
  t.g.modules.push_back(&s);
  s.name = "sub" + std::to_string(++t.g.subs_made);
  s.path = t.m.full(s.name);
  s.prefix = "S";
  s.parent = &t.m;
  s.driven_by_parent = true;
  const i64 mod = randomModule(d), zG = d.range(16, 80), zp = d.range(12, 40);
  const i64 rG = mod * zG / 2, rp = mod * zp / 2;
  const i64 hx = 325 * d.range(-10000, 10000), hy = 325 * d.range(-10000, 10000);
  const i64 vx = 325 * d.range(-10000, 10000), vy = 325 * d.range(-10000, 10000);
  i64 x, y;
  planeDirection(d, x, y);
  const int sG = randomSign(d), sp = randomSign(d);
  LinkSpec housing;
  housing.name = s.prefix + std::to_string(++s.links_made);
  housing.body = mainBody(d);
  housing.origin_used = true;
  const int h = s.addMain(std::move(housing));
  LinkSpec gear;
  gear.name = s.prefix + std::to_string(++s.links_made);
  gear.body = mainBody(d);
  gear.extra = ", " + toothed(zG, mod);
  gear.origin_used = true;
  const int gi = s.addMain(std::move(gear));
  const std::string gname = s.links[gi].name, jname = "j" + std::to_string(++s.joints_made);
  const std::string seat = addPort(s.links[h], "xyz: " + t.P.at(vx, vy, 0, false).text());
  s.joints.push_back("{name: " + jname + ", type: revolute, parent: " + seat + ", child: " + gname +
                     ", axis: " + t.P.dir(0, 0, 1, sG) + ", actuation: transmission}");
  const std::string flange = addPort(s.links[gi], "xyz: [0, 0, 0]");
  s.gateways.push_back("{name: mount, port: " + s.links[h].name + "}");
  s.gateways.push_back("{name: gear, port: " + gname + "}");
  s.gateways.push_back("{name: flange, port: " + flange + "}");
  // In the parent: the housing fixed to the carrier, the motor pinion beside G, the mesh.
  t.m.joints.push_back("{name: " + t.f + "mount, type: fixed, parent: " + t.carrierPort(hx, hy, 0, Quarter{}) +
                       ", child: " + s.name + ".mount}");
  const std::string pinion = t.f + "pinion";
  const Quarter q = randomQuarter(d);
  t.gearLink(pinion, t.host(), toothed(zp, mod), true);
  t.transmissionJoint(pinion, "revolute", t.carrierPort(hx + vx + (rG + rp) * x, hy + vy + (rG + rp) * y, 0, q), pinion,
                      t.P.dir(0, 0, 1, sp, &q), t.host(), true);
  t.mesh("spur", pinion, s.name + ".gear", "",
         {{t.m.full(pinion), Train::metres(rp) * sp}, {s.full(jname), Train::metres(rG) * sG}});
  t.m.subs.push_back(&s);
  t.m.pool.push_back({-1, s.name + ".flange"});
  ++t.g.out.submodules;
  t.done("gear in a sub-module", " (" + s.path + ")");
}

}  // namespace

void addGearTrain(Gen& g, ModuleSpec& m, int link) {
  Train t{g, m, link, g.featurePrefix(), randomPlane(g.d, 325)};
  const int r = static_cast<int>(g.d.range(0, 99));
  if (r < 36)
    spurTrain(t);
  else if (r < 50)
    bevel(t);
  else if (r < 61)
    rack(t);
  else if (r < 77)
    planetary(t);
  else if (r < 91)
    beltArm(t);
  else
    subModuleGear(t);
}

}  // namespace rs::testing::gen
