// Random valid scenes for the numeric-robustness test (issue 17): from a 64-bit seed, the text
// of a scene file in the project's own format (scenes/FORMAT.md), made of
//   - a random tree of main links (chains and branches, 1 to ~12 links): revolute, prismatic,
//     fixed, spherical and universal joints on random ports, random axes, physically valid
//     inertias (positive mass, principal moments from second moments of a mass distribution so
//     that the triangle inequality holds, principal axes turned by a random rotation, random
//     centre of mass), sometimes limits, friction and initial values;
//   - sometimes closed loops in a random plane on a random link, built so that they close
//     exactly at the home pose: four-bars (crank-rockers), parallelograms, slider-cranks, and
//     parallelograms across two tree joints driven from the link before them (main, or a
//     transmission present at the low level, as scenes/parallelogram_arm.yaml);
//   - sometimes a gear train on a valid carrier: a spur / internal / belt / chain train with
//     idlers and compound gears, a bevel pair, a rack and pinion, a planetary train, or a belt
//     across a joint (the carrier then the link beyond it), a motor driving a main joint;
//   - sometimes inline sub-modules (nested up to two deep) at their own levels.
//
// Determinism across machines: every draw is a raw 64-bit output of std::mt19937_64 (whose
// sequence the standard fixes) mapped by Draws, never by a <random> distribution (their output
// is implementation-defined). Every number in the text is a ratio of two integers below 2^53,
// converted by one correctly rounded division and written as the shortest decimal that reads
// back as it (std::to_chars): geometry is built with exact integer arithmetic on rational
// rotations (from integer quaternions) and Pythagorean directions, so no libm call (but the
// correctly rounded square root) and no floating-point expression that a compiler may contract
// into a fused multiply-add decides a byte of the text (-ffast-math, which may replace a division
// by a product with the reciprocal, is not supported). Every expression draws at most once: the
// operands of an overloaded + are unsequenced, and two draws in one could swap with the compiler.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace rs::testing {

/// Draws from std::mt19937_64 with mappings of our own (the same on every machine).
class Draws {
 public:
  /// The engine seeded with `seed`.
  explicit Draws(std::uint64_t seed) : engine_(seed) {}
  /// One raw 64-bit output.
  std::uint64_t raw() { return engine_(); }
  /// An integer in [lo, hi]: lo + ⌊x·(hi − lo + 1) / 2⁶⁴⌋ of a raw draw x (Lemire's multiply-shift).
  std::int64_t range(std::int64_t lo, std::int64_t hi) {
    const unsigned __int128 span = static_cast<unsigned __int128>(hi - lo) + 1;
    return lo + static_cast<std::int64_t>((static_cast<unsigned __int128>(raw()) * span) >> 64);
  }
  /// True with probability percent / 100.
  bool chance(int percent) { return range(0, 99) < percent; }
  /// A double in [0, 1): the top 53 bits of a raw draw times 2⁻⁵³ (exact).
  double unit() { return static_cast<double>(raw() >> 11) * 0x1.0p-53; }
  /// A double in [−a, a): a · (2u − 1), u = unit().
  double symmetric(double a) { return a * (2.0 * unit() - 1.0); }

 private:
  std::mt19937_64 engine_;
};

/// A linear relation Σ c_j q̇_j = 0 (so Σ c_j (q_j − q_j,init) = 0) between joints, as the
/// generator built them, not from the engine: a gear mesh's no-slip condition at its pitch
/// point (equal pitch-point velocities, or equal belt speeds, relative to the carrier), or a
/// planar loop's turns (they add up to zero round the loop; a parallelogram's opposite bars
/// stay parallel).
struct RateRelation {
  std::string module;    ///< path of the module holding the element ("" the top)
  bool low_only = true;  ///< a transmission element: it holds where its module is at the low level
  std::string what;      ///< the mesh's or loop's full name
  std::vector<std::pair<std::string, double>> terms;  ///< full joint name and coefficient c_j
};

/// A generated scene and what the generator put in it.
struct GeneratedScene {
  std::uint64_t seed = 0;
  std::string text;                     ///< the scene file
  int main_links = 0;                   ///< main links of the random trees (ground excluded)
  int loops = 0;                        ///< closed loops (four-bars, slider-cranks, parallelograms)
  int gear_trains = 0;                  ///< gear features
  int meshes = 0;                       ///< gear meshes, belts and chains
  int submodules = 0;                   ///< inline sub-modules
  std::vector<std::string> features;    ///< one line per loop, train and sub-module, for messages
  std::vector<std::string> kinds;       ///< the kind of each loop, train and sub-module ("slider-crank", "bevel pair")
  std::vector<RateRelation> relations;  ///< one per mesh, one to three per loop
  /// "seed S: N main links; four-bar on L2; spur train (3 meshes) on sub1/S1 (sub1 low); ...".
  std::string summary() const;
};

/// The scene of `seed` (see the header comment): the same text for the same seed everywhere.
GeneratedScene generateScene(std::uint64_t seed);

}  // namespace rs::testing
