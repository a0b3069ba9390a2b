// The report's "Vibration" section (issue 14, the paper's finding that "the vibrating effects are
// detected only in the low level simulation"): the robot follows the report's motion under
// computed-torque control at each level set, its drives elastic where their module's level has
// transmissions (engine/design/elastic_drives.hpp), and the section shows the tool point's
// tracking error along the motion and its residual vibration after the end in one plot, with the
// first natural frequencies per level set, motors held, a table of the first modes per level set
// (frequency, damping, the joint each moves most), and the map of the first natural frequency over
// the section through the base axis at the intermediate level (engine/solve/frequency_map.hpp;
// 12 × 12 poses, about 0.01 s to compute and 0.3 s to draw for the HR120).
#pragma once

#include "engine/model/graph.hpp"
#include "engine/solve/motion.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace rs::app {

/// A configuration of module levels the section simulates.
struct VibrationLevelSet {
  std::string name;       ///< as the report names it ("high", "focused: wrist low, rest high")
  std::string key;        ///< file-name friendly
  LevelOverrides levels;  ///< module path → level
};

/// What the section shows, computed: each level set simulated with its first modes, and the
/// frequency map at the intermediate level (defined in report_vibration.cpp).
struct VibrationResults;

/// Computes the section's simulations, modes and map. No OpenGL: it runs on a worker thread
/// while the report draws its other sections.
std::shared_ptr<const VibrationResults> computeVibration(const Scene& scene, const Motion& motion,
                                                         const std::vector<VibrationLevelSet>& sets);

/// The section's markdown, its plot and CSV written into `dir`. A level set that cannot be
/// simulated is listed with its reason; no OpenGL context gives the text without the plot.
std::string vibrationSection(const Scene& scene, const Motion& motion, const VibrationResults& results,
                             const std::filesystem::path& dir);

}  // namespace rs::app
