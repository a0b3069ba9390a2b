// Internal to the random-scene generator (generator.hpp): exact numbers and their text, the
// modules being built, and the features (loops.cpp: closed loops; gear_trains.cpp: gear trains)
// that generator.cpp puts on them.
#pragma once

#include "tests/engine/model/random_model_test/generator.hpp"

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace rs::testing::gen {

using i64 = std::int64_t;

/// Lengths are integers of U = 10 µm (kU units per metre).
inline constexpr i64 kU = 100000;

// ---- exact numbers and their text (generator.cpp)

/// The shortest decimal text that reads back as x ("0.1234", "1e-05"); −0 as 0.
std::string num(double x);
/// n / d by one correctly rounded division of two exact doubles (|n|, d < 2⁵³), as text.
std::string frac(i64 n, i64 d);
/// A length of u units U, as metres.
std::string len(i64 u);
/// "[a, b, c]" of integers.
std::string ints(i64 a, i64 b, i64 c);

/// A rotation R = M / n with integer M, from an integer quaternion (exact, det +1).
struct RatRot {
  i64 M[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  ///< n R
  i64 n = 1;                                        ///< w² + x² + y² + z²
};
/// A rotation from a random integer quaternion with components in [−3, 3].
RatRot randomRotation(Draws& d);

/// A point (or offset) v / den in units U, in some link frame.
struct RVec {
  i64 v[3] = {0, 0, 0};  ///< numerators
  i64 den = 1;           ///< common denominator
  /// "[x, y, z]" in metres.
  std::string text() const;
  /// this − o (the same denominator).
  RVec minus(const RVec& o) const;
};

/// A port rotation by quarter turns, R = Rz(y) Ry(p) Rx(r) with r, p, y multiples of 90°: a
/// signed permutation Q (exact integers), written as rpy_deg; the identity writes no rpy.
struct Quarter {
  i64 Q[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  ///< the rotation
  std::string rpy;                                  ///< ", rpy_deg: [r, p, y]" or ""
  /// Qᵀ v: a vector of the port's link in the axes of the port (of the link it carries).
  void back(const i64 v[3], i64 out[3]) const;
};
/// The identity (70 %) or one of the 64 quarter-turn triples.
Quarter randomQuarter(Draws& d);
/// v in the axes of a port turned by q (Qᵀ v).
RVec turned(const RVec& v, const Quarter& q);

/// The frame of a feature on its link: origin o [U] and rotation R; feature coordinates are
/// integers of U / dw, so that a point is  o + R w / dw = (n dw o + M w) / (n dw).
struct Plane {
  i64 o[3] = {0, 0, 0};  ///< origin in the link frame [U]
  RatRot R;              ///< the feature's axes in the link frame
  i64 dw = 1;            ///< denominator of feature coordinates
  /// The point w / dw [U] of the feature frame in the link frame (without the origin when `origin` is false).
  RVec at(i64 w0, i64 w1, i64 w2, bool origin = true) const;
  /// The direction R h (times `sign`) as an integer vector reduced by its gcd, in the link
  /// frame, or with `q` in the axes of a port turned by q (Qᵀ R h).
  std::string dir(i64 h0, i64 h1, i64 h2, int sign, const Quarter* q = nullptr) const;
};
/// A feature frame at a random origin (±0.2 m) and rotation, coordinates over dw.
Plane randomPlane(Draws& d, i64 dw);
/// A unit direction (x, y) / 325 of a plane: a Pythagorean triple of hypotenuse 5, 13, 25 or
/// 65 (each divides 325), swapped and signed at random.
void planeDirection(Draws& d, i64& x, i64& y);
/// ±1 at random.
int randomSign(Draws& d);

/// A random rigid body "mass: …, com: […], inertia: […]" (see generator.cpp).
std::string bodyText(Draws& d, i64 mass_lo, i64 mass_hi, i64 k_lo, i64 k_hi, i64 com_u);
/// A main link's body: 0.1–20 kg, radii of gyration 5–300 mm, com within 0.2 m.
std::string mainBody(Draws& d);
/// A gear's, shaft's or bar's body: 10 g–2 kg, radii of gyration 3–60 mm, com within 2 cm.
std::string gearBody(Draws& d);

// ---- modules being built (generator.cpp)

/// A link of a module being built.
struct LinkSpec {
  std::string name;                ///< local name
  std::string body;                ///< "mass: …" or "" (massless)
  std::string extra;               ///< ", role: …, host: …, gear: {…}, motor: {…}"
  std::vector<std::string> ports;  ///< "{name: …, xyz: […]…}"
  bool main = true;                ///< a main link (features and tree links may hang from it)
  bool origin_used = false;        ///< its origin is already one joint's port
  int port_count = 0;              ///< for fresh port names
};

/// Where a new joint may start: a link of the module, or a sub-module's gateway (used once).
struct Attach {
  int link = -1;        ///< index into ModuleSpec::links, or −1
  std::string gateway;  ///< "sub.flange", or ""
};

/// A module being built.
struct ModuleSpec {
  std::string name;                     ///< the top's name or the include entry's
  std::string path;                     ///< "" the top, "sub1", "sub1/sub2"
  std::string prefix;                   ///< "L" (top) or "S" (sub-modules)
  std::string level;                    ///< "" inherited (the top: high)
  std::vector<LinkSpec> links;          ///< its links, the ground first in the top
  std::vector<std::string> joints;      ///< flow-map texts
  std::vector<std::string> meshes;      ///< flow-map texts
  std::vector<std::string> gateways;    ///< flow-map texts
  std::vector<ModuleSpec*> subs;        ///< inline sub-modules
  std::vector<Attach> pool;             ///< main links and gateways new links may hang from
  int last = -1;                        ///< pool index of the last tree link (chains grow from it)
  int links_made = 0, joints_made = 0;  ///< for fresh names
  bool transmission = false;            ///< holds gear trains or transmission loops (its level matters)
  /// Its main gear is driven through a mesh of its parent: never at the low level when the
  /// parent is not (the gear's joint would follow a transmission that is not there).
  bool driven_by_parent = false;
  const ModuleSpec* parent = nullptr;  ///< the including module (null: the top)
  /// The full name of a local joint or link.
  std::string full(const std::string& local) const { return path.empty() ? local : path + "/" + local; }
  /// Adds a main link to the links and the pool; its index.
  int addMain(LinkSpec l);
};

/// A fresh port on link `l` at `pose` ("xyz: […]…"): its reference "L.pN".
std::string addPort(LinkSpec& l, const std::string& pose);

/// The generator's state.
struct Gen {
  explicit Gen(std::uint64_t seed) : d(seed) {}
  Draws d;                           ///< every draw
  std::deque<ModuleSpec> store;      ///< every module (stable addresses)
  std::vector<ModuleSpec*> modules;  ///< in creation order, [0] the top
  int subs_made = 0;                 ///< for sub-module names
  int features_made = 0;             ///< for feature prefixes "fN_"
  GeneratedScene out;                ///< what is being made
  /// A fresh prefix "fN_" for a feature's elements.
  std::string featurePrefix() { return "f" + std::to_string(++features_made) + "_"; }
};

// ---- features (loops.cpp, gear_trains.cpp)

/// A closed loop of a random kind on main link `link` of `m`: a four-bar or parallelogram
/// (sometimes geared), a slider-crank, a parallelogram across two tree joints (main, or a
/// transmission at its level), or two coaxial bearings welded together.
void addLoop(Gen& g, ModuleSpec& m, int link);

/// A gear train of a random kind with `link` of `m` as its carrier (see gear_trains.cpp); one
/// kind adds a sub-module to `m` (g.modules grows).
void addGearTrain(Gen& g, ModuleSpec& m, int link);

}  // namespace rs::testing::gen
