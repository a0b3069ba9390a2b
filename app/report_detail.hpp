// Internal to `rstation report` (not part of the app's interface): the pieces its sections
// share — the progress bar, the level sets and their dynamics runs, the pictures, the gear
// coupling comparison, the interference run — and the functions of report_sections.cpp and
// report_document.cpp that runReport (report_command.cpp) puts together.
#pragma once

#include "app/dynamics_command.hpp"
#include "app/size_command.hpp"
#include "engine/collide/interference.hpp"
#include "engine/model/graph.hpp"
#include "engine/format/model.hpp"
#include "engine/solve/motion.hpp"
#include "engine/solve/dynamics.hpp"
#include "engine/solve/workspace.hpp"
#include "render/image.hpp"
#include "render/mesh_loader.hpp"

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rs::app {

struct ReportOptions;

namespace report {

// [SECTION] helpers (report_command.cpp) ------------------------------------------------------

/// A progress bar on stderr: redrawn in place on a terminal, one line per step otherwise.
class Progress {
 public:
  /// A bar of `steps` steps on `err`; silent unless `enabled`.
  Progress(std::ostream& err, int steps, bool enabled);
  /// Advances one step, naming what comes next.
  void step(const std::string& what);
  /// Ends the bar's line.
  void finish();

 private:
  std::ostream& err_;  ///< where the bar is drawn
  int steps_, done_ = 0;  ///< steps in all, steps done
  bool enabled_, tty_;  ///< drawn at all; redrawn in place (stderr is a terminal)
};

/// A named configuration of levels: every module at one level, or one module focused.
struct LevelSet {
  std::string name;        ///< "high", "intermediate", "low", "focused: wrist low"
  std::string key;         ///< file-name friendly: "high", "focus_wrist"
  LevelOverrides levels;   ///< module path → level
};

/// The result of one dynamics run, or why it could not run.
struct LevelRun {
  LevelSet set;                    ///< the levels it ran at
  std::optional<DynamicsRun> run;  ///< the run, when it could run
  std::string error;               ///< "" or why it could not run
  std::string csv;                 ///< file name of its samples
  std::vector<CoordinateUnits> main_units;  ///< per main joint: rad and N·m, or m and N (prismatic)
  std::vector<std::string> violations;  ///< every limit exceeded (joints, the drives' motors), described
  double us_per_sample = 0.0;      ///< timing over a 1,000-sample motion
  double ms_per_motion = 0.0;      ///< the same, per 1,000-sample motion [ms]
  int nlinks = 0, nq = 0, nc = 0;  ///< size of the compiled model
};

/// The report's samples: "t [s]", "q_J [rad or m]" and "tau_J [N·m or N]" per main joint,
/// "tau_actuator_A [N·m or N]" per actuator (units by joint type, as `rstation dynamics --csv`).
std::string csvOf(const DynamicsRun& run, const Model& model);
/// `s` with every character that is not a letter or digit replaced by '_'.
std::string fileKey(std::string s);
/// The CPU's model name from /proc/cpuinfo, or "unknown CPU".
std::string cpuModel();
/// Writes a PNG atomically (temporary file, then rename); the temporary is removed when either fails.
void writePngAtomically(const render::Image& image, const std::filesystem::path& path);
/// True for the paper's case study, the HR120 (the scene's top module is `hr120`): only its
/// captions cite the paper's figures and tables; any other robot's say what they show alone.
bool paperCaseStudy(const Scene& scene);

// [SECTION] the per-topic sections (report_sections.cpp) --------------------------------------

/// A picture of the report: its file and caption.
struct Picture {
  std::string file, caption;  ///< file name in the report's folder; its caption
};

/// Renders the robot: whole, each top-level module highlighted, and the low-level detail of
/// each module that has transmission elements. Throws render::ContextError without OSMesa.
std::vector<Picture> renderPictures(const Scene& scene, const std::filesystem::path& dir,
                                    std::vector<Diagnostic>& warnings, Progress& progress);
/// One torque plot per main joint, a curve per level set.
std::vector<Picture> renderTorquePlots(const std::vector<LevelRun>& runs, const std::filesystem::path& dir,
                                       bool cite_paper);

/// The level sets of the report: high, intermediate, low, then each top-level module focused.
std::vector<LevelSet> levelSets(const FlatGraph& graph);
/// Inverse dynamics along the motion at one level set, its CSV written, its limits checked, timed.
LevelRun runLevelSet(const Scene& scene, const LevelSet& set, const Motion& motion, int samples,
                     const std::filesystem::path& dir);

/// Main joints commanded as if each motor drove one joint alone (motor = joint / its own
/// ratio) against what the coupled train then makes of them: q_D = q_D0 + G Δm.
struct CouplingComparison {
  std::string text;                 ///< what was found
  std::optional<Picture> plot;      ///< commanded against realised angles
  std::string csv;                  ///< the data
};
/// The gear-coupling comparison at the low level, its plot (coupling.png) and CSV (coupling.csv).
CouplingComparison compareCoupling(const Scene& scene, const FlatGraph& graph, const Motion& motion,
                                   const std::filesystem::path& dir);

/// The workspace of the default frame sampled at the kinematic level (as the paper does),
/// computed apart from its section (no OpenGL) so that it runs on a worker thread.
struct WorkspaceRun {
  FlatGraph graph;                      ///< the scene at the kinematic level
  Model model;                          ///< compiled from graph
  std::optional<WorkspaceResult> result;  ///< the samples, voxels and singular curves
  std::string error;                    ///< "" or why it was not computed
};
/// Samples the workspace for the report (500,000 configurations).
WorkspaceRun workspaceForReport(const Scene& scene);
/// The workspace section: its picture (workspace.png) when a GL context can be made, and its table.
std::string workspaceSection(const WorkspaceRun& run, const std::filesystem::path& dir, std::vector<Diagnostic>& warnings);

/// The interference check along the motion, computed apart from its section: it is the report's
/// longest step (mesh–mesh distances), so it runs on a worker thread beside the others. Holds
/// what the section needs; only the mesh files it reads are shared with the rest of the report
/// (render::MeshCache::shared(), which takes a lock).
struct InterferenceRun {
  FlatGraph graph;  ///< the scene at its own levels
  Model model;      ///< compiled from graph
  render::MeshCache* meshes = &render::MeshCache::shared();  ///< the shapes' meshes
  std::vector<ExcludedPair> excluded;   ///< pairs that may touch, with why
  std::size_t checked = 0;              ///< pairs checked
  MotionInterference result;            ///< what came within the margin along the motion
  std::vector<Diagnostic> warnings;     ///< the collision shapes' (merged into the report's afterwards)
  std::string error;                    ///< "" or why it was not computed
};
/// Every pair of bodies that may not touch, at the scene's own levels, checked densely along the
/// motion against a design margin (no picture: see interferenceSection).
InterferenceRun interferenceAlongMotion(const Scene& scene, const Motion& motion);
/// The interference section from its run: the pairs checked and excluded, those that came within
/// the margin; the closest moment drawn with them red (interference.png).
std::string interferenceSection(const InterferenceRun& run, const Motion& motion, const std::filesystem::path& dir,
                                std::vector<Diagnostic>& warnings);

/// The sizing of every axis over every motion the scene names (each once, at the intermediate
/// level) against the shipped catalogue, computed apart from its section (no OpenGL) so that it
/// runs on a worker thread.
struct SizingForReport {
  std::optional<SizingRun> run;  ///< the sizing
  std::string error;             ///< "" or why it was not computed
};
/// Sizes the scene for the report.
SizingForReport sizingForReport(const Scene& scene);
/// The sizing section with its pictures (`rstation size` does more: a duty cycle, other
/// levels, another catalogue, every failing pair).
std::string sizingSection(const SizingForReport& sizing, const std::filesystem::path& dir);

// [SECTION] the documents (report_document.cpp) -----------------------------------------------

/// Everything the document shows, as runReport computed it.
struct ReportParts {
  std::string motion_name;              ///< the motion's name (or file)
  std::vector<Picture> pictures;        ///< the robot's pictures
  std::string pictures_error;           ///< "" or why pictures or plots are missing
  std::vector<LevelRun> runs;           ///< dynamics per level set
  std::vector<Picture> plots;           ///< torque plots
  CouplingComparison coupling;          ///< the gear-coupling comparison
  std::string workspace, interference, sizing, vibration;  ///< the sections' Markdown
  std::vector<Diagnostic> warnings;     ///< every warning met
};

/// The report's Markdown (index.md).
std::string reportMarkdown(const ReportOptions& o, const Scene& scene, const Motion& motion, const ReportParts& parts);
/// Minimal Markdown → HTML for what the report writes: headings, paragraphs, tables, images.
std::string toHtml(const std::string& md, const std::string& title);

}  // namespace report
}  // namespace rs::app
