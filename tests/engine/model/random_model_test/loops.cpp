// Closed loops of the random-scene generator (generator_detail.hpp): planar mechanisms in a
// random plane on a link, built at the home pose (every joint at 0) where they close by
// construction, each port the difference of two pin positions in exact rationals; their
// `initial` values are the home pose or guesses near it. Every axis
// is the plane's normal n (±, at random): with σ_j the sign of joint j's axis against n, the
// turns about n add up to zero round a planar loop,  Σ ±σ_j q_j = 0  (rate relations that the
// loop solver must meet, independently of it).
#include "tests/engine/model/random_model_test/generator_detail.hpp"

#include <algorithm>
#include <cmath>

namespace rs::testing::gen {

namespace {

using i128 = __int128;

/// cos of the angle at V between X − V and Y − V lies in [lo, hi] (hundredths, lo < 0 < hi),
/// exactly: the triangle X V Y is far from flat there.
bool angleWithin(const i64 V[2], const i64 X[2], const i64 Y[2], i64 lo_pct, i64 hi_pct) {
  const i128 ax = X[0] - V[0], ay = X[1] - V[1], bx = Y[0] - V[0], by = Y[1] - V[1];
  const i128 dot = ax * bx + ay * by, aa = ax * ax + ay * ay, bb = bx * bx + by * by;
  if (aa == 0 || bb == 0) return false;
  // cos² = dot² / (aa bb) against hi² or lo² by the sign of dot; coordinates below 1e5 keep
  // every product below 2¹²⁷.
  const i128 limit = dot >= 0 ? i128(hi_pct) * hi_pct : i128(lo_pct) * lo_pct;
  return dot * dot * 10000 <= limit * aa * bb;
}

/// |X − Y| [U] (a correctly rounded square root of an exact integer).
double dist(const i64 X[2], const i64 Y[2]) {
  const i64 dx = X[0] - Y[0], dy = X[1] - Y[1];
  return std::sqrt(static_cast<double>(dx * dx + dy * dy));
}

/// |X − Y| ≥ m [U].
bool apart(const i64 X[2], const i64 Y[2], i64 m) {
  const i64 dx = X[0] - Y[0], dy = X[1] - Y[1];
  return dx * dx + dy * dy >= m * m;
}

/// A crank-rocker by Grashof's rule with a margin: the crank a = |AB| is the shortest bar and
/// s + l ≤ 0.9 (p + q), so the crank turns all the way round and the transmission angle never
/// reaches 0 or π (the dyad B–C–D never folds): every crank angle is assembled and regular.
bool crankRocker(const i64 A[2], const i64 B[2], const i64 C[2], const i64 D[2]) {
  const double a = dist(A, B), b = dist(B, C), c = dist(C, D), g = dist(A, D);
  const double l = std::max({b, c, g});
  if (!(a < b && a < c && a < g)) return false;
  return 10.0 * (a + l) <= 9.0 * (a + b + c + g - l);
}

/// What the loops share: the module, the plane, names, signs and relations.
struct Loop {
  Gen& g;
  ModuleSpec& m;
  int carrier;
  std::string f;  ///< name prefix
  Plane P;
  /// A bar of the loop: a main link, or a transmission link hosted by `host`, with a random body.
  int bar(const std::string& name, const std::string& host = "") {
    LinkSpec l;
    l.name = f + name;
    l.body = host.empty() ? mainBody(g.d) : gearBody(g.d);
    if (host.empty()) return m.addMain(std::move(l));
    l.main = false;
    l.extra = ", role: transmission, host: " + host;
    m.links.push_back(std::move(l));
    return static_cast<int>(m.links.size()) - 1;
  }
  /// A revolute joint about ±n, whose `initial` is sometimes (40 %) a guess within ±0.05 rad of
  /// the home pose (the formatter then assembles the loop by Newton from the guesses); its sign σ
  /// against n.
  int joint(const std::string& name, const std::string& parent, const std::string& child, const std::string& more) {
    const int sigma = randomSign(g.d);
    m.joints.push_back("{name: " + f + name + ", type: revolute, parent: " + parent + ", child: " + child +
                       ", axis: " + P.dir(0, 0, 1, sigma) + more + guess(500) + "}");
    return sigma;
  }
  /// ", initial: x" with |x| ≤ limit · 10⁻⁴ (40 %), or "".
  std::string guess(i64 limit) { return g.d.chance(40) ? ", initial: " + frac(g.d.range(-limit, limit), 10000) : ""; }
  /// A relation Σ c_j q̇_j = 0 over local joint names.
  void relation(const std::string& what, bool low_only, std::vector<std::pair<std::string, double>> terms) {
    for (auto& t : terms) t.first = m.full(f + t.first);
    g.out.relations.push_back({m.path, low_only, m.full(f + what), std::move(terms)});
  }
  /// A port on the carrier at the plane point w [U].
  std::string carrierPort(i64 x, i64 y, i64 z) { return addPort(m.links[carrier], "xyz: " + P.at(x, y, z).text()); }
  /// Records the loop among the features: its kind, and what to say of it.
  void done(const std::string& kind, const std::string& note = "") {
    ++g.out.loops;
    g.out.kinds.push_back(kind);
    g.out.features.push_back(kind + note + " " + m.full(f + "*") + " on " + m.full(m.links[carrier].name));
  }
};

/// A planar four-bar (30 %: a parallelogram): pins A and D on the carrier, a crank A→B (driven),
/// a coupler B→C and a rocker D→C, the cut C between coupler and rocker. Turns add up:
/// σ_A q_A + σ_B q_B + σ_C q_C − σ_D q_D = 0; a parallelogram's crank and rocker also stay
/// parallel (σ_A q_A = σ_D q_D) and its coupler parallel to the ground (σ_A q_A + σ_B q_B = 0).
void fourBar(Loop& L) {
  Draws& d = L.g.d;
  const bool parallelogram = d.chance(30);
  i64 A[2] = {0, 0}, D[2] = {0, 0}, B[2] = {0, 0}, C[2] = {0, 0};
  bool ok = false;
  for (int tries = 0; tries < 200 && !ok; ++tries) {
    D[0] = d.range(4000, 40000);
    B[0] = d.range(-20000, 20000), B[1] = d.range(-20000, 20000);
    if (parallelogram)
      C[0] = B[0] + D[0], C[1] = B[1];
    else
      C[0] = d.range(-20000, 50000), C[1] = d.range(-20000, 30000);
    // Every bar at least 3 cm; the dependent dyad B–C–D (and the crank at B) far from flat at
    // home; a four-bar a crank-rocker, a parallelogram (whose change points are the crank along
    // the ground) at least 26° from them: the loop stays assembled and regular as the crank turns
    // a few tenths of a radian (a 10 % acceptance per try, so 200 tries fail with p ~ 3e-10).
    ok = apart(A, B, 3000) && apart(B, C, 3000) && apart(C, D, 3000) && angleWithin(C, B, D, -70, 90) &&
         angleWithin(B, C, D, -70, 90) && angleWithin(D, B, C, -70, 90) && angleWithin(B, A, C, -90, 90) &&
         (parallelogram || crankRocker(A, B, C, D));
  }
  const bool fallback = !ok;
  if (fallback) B[0] = 10000, B[1] = 0, D[0] = 40000, C[0] = 30417, C[1] = 28428;  // fourbar.yaml's, in U
  const RVec pA = L.P.at(A[0], A[1], 0), pB = L.P.at(B[0], B[1], 0), pC = L.P.at(C[0], C[1], 0),
             pD = L.P.at(D[0], D[1], 0);
  const std::string portA = addPort(L.m.links[L.carrier], "xyz: " + pA.text());
  const std::string portD = addPort(L.m.links[L.carrier], "xyz: " + pD.text());
  const int crank = L.bar("crank"), coupler = L.bar("coupler"), rocker = L.bar("rocker");
  const std::string tipB = addPort(L.m.links[crank], "xyz: " + pB.minus(pA).text());
  const std::string tipC = addPort(L.m.links[coupler], "xyz: " + pC.minus(pB).text());
  const std::string pinC = addPort(L.m.links[rocker], "xyz: " + pC.minus(pD).text());
  // Geared (25 %): the rocker driven at the low level by a motor pinion on the carrier through
  // a spur gear fixed to the rocker, coaxial with D; the crank's joint is then actuation
  // transmission, and the gear loop may have to close through D as the loop's cut joint. The
  // rocker then drives, so the crank–coupler dyad (its dependent side) must be 37° from folding
  // (A, B, C in line) at home.
  const bool geared = d.chance(25) && angleWithin(B, A, C, -80, 80);
  const int sA = L.joint("A", portA, L.f + "crank", geared ? ", actuation: transmission" : "");
  const int sB = L.joint("B", tipB, L.f + "coupler", ", actuation: passive");
  const int sC = L.joint("C", tipC, pinC, ", actuation: passive");
  const int sD = L.joint("D", portD, L.f + "rocker", ", actuation: passive");
  L.relation("turns", false, {{"A", sA}, {"B", sB}, {"C", sC}, {"D", -sD}});
  if (parallelogram) {
    L.relation("crank_rocker", false, {{"A", sA}, {"D", -sD}});
    L.relation("coupler", false, {{"A", sA}, {"B", sB}});
  }
  if (geared) {
    // No slip relative to the carrier, both about n: r_g σ_D q̇_D + r_p σ_p q̇_p = 0 (spur).
    const i64 mod = 50 * d.range(1, 6), zg = d.range(20, 80), zp = d.range(12, 40);
    const i64 rg = mod * zg / 2, rp = mod * zp / 2;
    i64 x, y;
    planeDirection(d, x, y);
    const int sp = randomSign(d);
    const std::string host = L.m.links[L.carrier].name;
    LinkSpec wheel;
    wheel.name = L.f + "wheel";
    wheel.main = false;
    wheel.body = gearBody(d);
    wheel.extra = ", role: transmission, host: " + L.f + "rocker, gear: {teeth: " + std::to_string(zg) +
                  ", module: " + len(mod) + ", axis: " + L.P.dir(0, 0, 1, 1) + ", center: [0, 0, 0]}";
    L.m.links.push_back(std::move(wheel));
    LinkSpec pinion;
    pinion.name = L.f + "pinion";
    pinion.main = false;
    pinion.body = gearBody(d);
    pinion.extra = ", role: transmission, host: " + host + ", gear: {teeth: " + std::to_string(zp) +
                   ", module: " + len(mod) + "}, motor: {rotor_inertia: 1e-05}";
    L.m.links.push_back(std::move(pinion));
    const std::string seat = addPort(L.m.links[rocker], "xyz: [0, 0, 0]");
    // The pinion r_g + r_p from D along a plane direction: D [U] + (r_g + r_p)(x, y)/325, over 325.
    Plane P325 = L.P;
    P325.dw = 325;
    const std::string at =
        addPort(L.m.links[L.carrier], "xyz: " + P325.at(325 * D[0] + (rg + rp) * x, (rg + rp) * y, 0).text());
    L.m.joints.push_back("{name: " + L.f + "wheel, type: fixed, role: transmission, host: " + L.f +
                         "rocker, parent: " + seat + ", child: " + L.f + "wheel}");
    L.m.joints.push_back("{name: " + L.f + "pinion, type: revolute, role: transmission, host: " + host + ", parent: " +
                         at + ", child: " + L.f + "pinion, axis: " + L.P.dir(0, 0, 1, sp) + ", actuation: motor}");
    L.m.meshes.push_back("{name: " + L.f + "mesh, type: spur, a: " + L.f + "pinion, b: " + L.f + "wheel}");
    L.g.out.relations.push_back({L.m.path,
                                 true,
                                 L.m.full(L.f + "mesh"),
                                 {{L.m.full(L.f + "D"), static_cast<double>(rg) / kU * sD},
                                  {L.m.full(L.f + "pinion"), static_cast<double>(rp) / kU * sp}}});
    ++L.g.out.meshes;
    L.m.transmission = true;
  }
  L.done(std::string(geared ? "geared " : "") + (parallelogram ? "parallelogram" : "four-bar"),
         fallback ? " (fourbar.yaml's shape)" : "");
}

/// Two coaxial bearings welded together (the gearbox bench's load and output shafts): a link X
/// on the carrier by a revolute (driven), a link Z on the carrier by a coaxial revolute
/// (passive), and a fixed joint from X to Z closing a loop whose six rows have rank 1: the two
/// turns stay equal, σ_X q_X − σ_Z q_Z = 0.
void coaxialBearings(Loop& L) {
  Draws& d = L.g.d;
  const i64 apart_along = d.range(2000, 20000);
  const std::string p1 = L.carrierPort(0, 0, 0), p2 = L.carrierPort(0, 0, apart_along);
  const int X = L.bar("shaft"), Z = L.bar("sleeve");
  const std::string weld = addPort(L.m.links[X], "xyz: " + L.P.at(0, 0, apart_along, false).text());
  const std::string seat = addPort(L.m.links[Z], "xyz: [0, 0, 0]");
  const int sX = L.joint("bearing", p1, L.f + "shaft", "");
  const int sZ = L.joint("second_bearing", p2, L.f + "sleeve", ", actuation: passive");
  L.m.joints.push_back("{name: " + L.f + "weld, type: fixed, parent: " + weld + ", child: " + seat + "}");
  L.relation("weld", false, {{"bearing", sX}, {"second_bearing", -sZ}});
  L.done("coaxial bearings");
}

/// A slider-crank: the crank A→B (driven), the coupler B→C, a slider on a prismatic joint of the
/// carrier along a direction u of the plane through C, pinned to the coupler at C. The crank is
/// at most 1/2.2 of the coupler and u at most 53° from the coupler (the dyad far from its dead
/// points). The slider does not turn: σ_A q_A + σ_B q_B + σ_C q_C = 0.
void sliderCrank(Loop& L) {
  Draws& d = L.g.d;
  i64 B[2] = {0, 0}, C[2] = {0, 0}, ux = 0, uy = 0;
  const i64 A[2] = {0, 0};
  bool ok = false;
  for (int tries = 0; tries < 200 && !ok; ++tries) {
    B[0] = d.range(-12000, 12000), B[1] = d.range(-12000, 12000);
    C[0] = d.range(-40000, 40000), C[1] = d.range(-40000, 40000);
    planeDirection(d, ux, uy);
    const i64 Cu[2] = {C[0] + ux, C[1] + uy};
    // |cos(u, BC)| ≥ 0.6, the angle of u at C against C→B; |BC| ≥ 2.2 |AB| ≥ 6.6 cm.
    ok = apart(A, B, 3000) && 10 * dist(B, C) >= 22 * dist(A, B) && !angleWithin(C, B, Cu, -60, 60) &&
         angleWithin(B, A, C, -90, 90);
  }
  if (!ok) B[0] = 5000, B[1] = 0, C[0] = 20000, C[1] = 0, ux = 325, uy = 0;  // an in-line slider-crank
  const RVec pA = L.P.at(0, 0, 0), pB = L.P.at(B[0], B[1], 0), pC = L.P.at(C[0], C[1], 0);
  const std::string portA = addPort(L.m.links[L.carrier], "xyz: " + pA.text());
  const std::string slide = addPort(L.m.links[L.carrier], "xyz: " + pC.text());
  const int crank = L.bar("crank"), coupler = L.bar("coupler"), slider = L.bar("slider");
  const std::string tipB = addPort(L.m.links[crank], "xyz: " + pB.minus(pA).text());
  const std::string tipC = addPort(L.m.links[coupler], "xyz: " + pC.minus(pB).text());
  const std::string pin = addPort(L.m.links[slider], "xyz: [0, 0, 0]");
  const int sA = L.joint("A", portA, L.f + "crank", "");
  const int sB = L.joint("B", tipB, L.f + "coupler", ", actuation: passive");
  const int sC = L.joint("C", tipC, pin, ", actuation: passive");
  const int su = randomSign(d);
  L.m.joints.push_back("{name: " + L.f + "slide, type: prismatic, parent: " + slide + ", child: " + L.f +
                       "slider, axis: " + L.P.dir(ux, uy, 0, su) + ", actuation: passive" + L.guess(50) + "}");
  L.relation("turns", false, {{"A", sA}, {"B", sB}, {"C", sC}});
  L.done("slider-crank", ok ? "" : " (in line)");
}

/// A parallelogram across two tree joints (scenes/parallelogram_arm.yaml): the arm X turns on
/// the carrier about O, the forearm Y on X about E; a crank on the carrier, coaxial with O and
/// offset w along n, turns its tip K, and a rod K→R parallel and equal to O→E drives Y at
/// R = E + (K − O'). O, E, R, K is a parallelogram at every configuration, so Y keeps the
/// crank's direction: σ_1 q_1 + σ_2 q_2 = σ_c q_c, the rod X's: σ_c q_c + σ_K q_K = σ_1 q_1, and
/// the turns add up: σ_1 q_1 + σ_2 q_2 − σ_c q_c − σ_K q_K − σ_R q_R = 0. OE and OK are 40°–140°
/// apart at home (folding at 0° and 180°). Main (60 %: the crank driven, the elbow passive), or
/// a transmission as in the file: the crank a motor, crank and rod transmission links, the
/// elbow actuation transmission, present (and the loop closed) at the module's low level.
void parallelogramArm(Loop& L) {
  Draws& d = L.g.d;
  const bool transmission = d.chance(40);
  i64 E[2] = {0, 0}, K[2] = {0, 0};
  const i64 O[2] = {0, 0};
  bool ok = false;
  for (int tries = 0; tries < 200 && !ok; ++tries) {
    E[0] = d.range(-30000, 30000), E[1] = d.range(-30000, 30000);
    K[0] = d.range(-20000, 20000), K[1] = d.range(-20000, 20000);
    ok = apart(O, E, 4000) && apart(O, K, 4000) && angleWithin(O, E, K, -77, 77);
  }
  if (!ok) E[0] = 0, E[1] = 30000, K[0] = -10000, K[1] = 0;  // parallelogram_arm.yaml's rectangle, scaled
  const i64 w = d.range(-15000, 15000);
  const std::string host = L.m.links[L.carrier].name;
  const std::string portO = L.carrierPort(0, 0, 0), portC = L.carrierPort(0, 0, w);
  const int X = L.bar("arm"), Y = L.bar("forearm");
  const int crank = L.bar("crank", transmission ? host : ""), rod = L.bar("rod", transmission ? L.f + "arm" : "");
  // Each link's frame sits at its pin with the carrier's axes: the ports are plane offsets.
  const std::string elbow = addPort(L.m.links[X], "xyz: " + L.P.at(E[0], E[1], 0, false).text());
  const std::string tip = addPort(L.m.links[crank], "xyz: " + L.P.at(K[0], K[1], 0, false).text());
  const std::string end = addPort(L.m.links[rod], "xyz: " + L.P.at(E[0], E[1], 0, false).text());
  const std::string rear = addPort(L.m.links[Y], "xyz: " + L.P.at(K[0], K[1], w, false).text());
  const std::string tr = transmission ? ", role: transmission, host: " + L.f + "arm" : "";
  const int s1 = L.joint("shoulder", portO, L.f + "arm", "");
  const int s2 =
      L.joint("elbow", elbow, L.f + "forearm", transmission ? ", actuation: transmission" : ", actuation: passive");
  const int sc = L.joint("crank", portC, L.f + "crank",
                         transmission ? ", role: transmission, host: " + host + ", actuation: motor" : "");
  const int sK = L.joint("rod_K", tip, L.f + "rod", tr + (transmission ? "" : ", actuation: passive"));
  const int sR = L.joint("rod_R", end, rear, tr + (transmission ? "" : ", actuation: passive"));
  L.relation("forearm", transmission, {{"shoulder", s1}, {"elbow", s2}, {"crank", -sc}});
  L.relation("rod", transmission, {{"crank", sc}, {"rod_K", sK}, {"shoulder", -s1}});
  L.relation("turns", transmission, {{"shoulder", s1}, {"elbow", s2}, {"crank", -sc}, {"rod_K", -sK}, {"rod_R", -sR}});
  if (transmission) L.m.transmission = true;
  L.done(transmission ? "transmission parallelogram arm" : "parallelogram arm", ok ? "" : " (rectangle)");
}

}  // namespace

void addLoop(Gen& g, ModuleSpec& m, int link) {
  Loop L{g, m, link, g.featurePrefix(), randomPlane(g.d, 1)};
  const int r = static_cast<int>(g.d.range(0, 99));
  if (r < 50)
    fourBar(L);
  else if (r < 68)
    sliderCrank(L);
  else if (r < 90)
    parallelogramArm(L);
  else
    coaxialBearings(L);
}

}  // namespace rs::testing::gen
