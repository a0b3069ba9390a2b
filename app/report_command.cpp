// `rstation report`: pictures, torque plots per level, gear-coupling comparison, timing table.
// runReport computes the sections (report_sections.cpp; the interference check on a worker
// thread meanwhile), writes the documents (report_document.cpp) and swaps the folder in.
//
// [SECTION] helpers: progress bar, files, runs
// [SECTION] runReport
#include "app/report_command.hpp"

#include "app/atomic_file.hpp"
#include "app/report_detail.hpp"
#include "app/report_folder.hpp"
#include "app/report_vibration.hpp"
#include "app/dynamics_command.hpp"
#include "app/scene_loading.hpp"
#include "engine/model/motion_io.hpp"
#include "engine/model/scene_io.hpp"
#include "render/context.hpp"
#include "render/image.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace rs::app {

namespace report {

namespace fs = std::filesystem;

// [SECTION] helpers: progress bar, files, runs ---------------------------------------------

Progress::Progress(std::ostream& err, int steps, bool enabled)
    : err_(err), steps_(steps), enabled_(enabled), tty_(isatty(2)) {}

void Progress::step(const std::string& what) {
  if (!enabled_) return;
  ++done_;
  const int width = 28;
  const int filled = width * std::min(done_, steps_) / steps_;
  const std::string bar = "[" + std::string(filled, '#') + std::string(width - filled, ' ') + "]";
  const int percent = 100 * std::min(done_, steps_) / steps_;
  if (tty_) {
    err_ << "\r" << bar << " " << percent << "% " << what << "\033[K" << std::flush;
  } else {
    err_ << "report: " << percent << "% " << what << "\n";
  }
}

void Progress::finish() {
  if (enabled_ && tty_) err_ << "\n";
}

/// The report's samples: "t [s]", "q_J [rad or m]" and "tau_J [N·m or N]" per main joint,
/// "tau_actuator_A [N·m or N]" per actuator (units by joint type, as `rstation dynamics --csv`).
std::string csvOf(const DynamicsRun& run, const Model& model) {
  std::ostringstream s;
  s.precision(12);
  s << "t [s]";
  for (const auto& j : run.main_joints) {
    const CoordinateUnits u = coordinateUnits(model, j);
    s << ",q_" << j << " [" << u.position << "],tau_" << j << " [" << u.effort << "]";
  }
  for (const auto& a : run.actuators) s << ",tau_actuator_" << a << " [" << coordinateUnits(model, a).effort << "]";
  s << "\n";
  for (size_t k = 0; k < run.t.size(); ++k) {
    s << run.t[k];
    for (size_t j = 0; j < run.main_joints.size(); ++j) s << "," << run.q[k][j] << "," << run.tau[k][j];
    for (int c = 0; c < run.tau_actuator[k].size(); ++c) s << "," << run.tau_actuator[k][c];
    s << "\n";
  }
  return s.str();
}

std::string fileKey(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

bool paperCaseStudy(const Scene& scene) { return scene.top.name == "hr120" || scene.top.declared_name == "hr120"; }

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

/// Writes a PNG atomically (temporary file, then rename); the temporary is removed when either fails.
void writePngAtomically(const render::Image& image, const fs::path& path) {
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp.png");
  try {
    render::writePng(image, tmp.string());
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace report

// [SECTION] runReport -----------------------------------------------------------------------------

int runReport(const ReportOptions& o, std::ostream& out, std::ostream& err) {
  namespace fs = std::filesystem;
  using namespace report;
  return runReportingErrors(err, [&] {
    const int sources = !o.motion.empty() + !o.profile.empty() + !o.traj.empty();
    if (sources > 1) throw UsageError("report takes at most one of --motion, --profile, --traj");
    if (o.samples < 2) throw UsageError("--samples must be at least 2");
    const Scene scene = loadScene(o.scene);
    const FlatGraph graph = flatten(scene);
    // The named motion, or the scene's first when none is given.
    const Motion motion = !o.profile.empty() ? loadMotionProfile(o.profile)
                          : !o.traj.empty()  ? loadMotionCsv(o.traj)
                                             : loadSceneMotion(scene, o.motion);
    ReportParts parts;
    std::string& motion_name = parts.motion_name;
    motion_name = !o.profile.empty() ? o.profile : !o.traj.empty() ? o.traj : o.motion;
    if (motion_name.empty() && !scene.motions.empty()) motion_name = scene.motions.front().name;
    // Written whole or not at all: into a temporary folder beside the target, swapped in at the end.
    ReportFolder folder(o.output);
    const fs::path dir = folder.path();

    const std::vector<LevelSet> sets = levelSets(graph);
    // Worker threads meanwhile, for what needs no OpenGL: the interference check along the
    // motion (mesh–mesh distances), the workspace's samples, the sizing, and the vibration
    // section's simulations, modes and map.
    std::future<InterferenceRun> interference_run =
        std::async(std::launch::async, [&scene, &motion] { return interferenceAlongMotion(scene, motion); });
    std::vector<VibrationLevelSet> vibration_sets;
    for (const LevelSet& set : sets) vibration_sets.push_back({set.name, set.key, set.levels});
    std::future<WorkspaceRun> workspace_run =
        std::async(std::launch::async, [&scene] { return workspaceForReport(scene); });
    std::future<SizingForReport> sizing_run = std::async(std::launch::async, [&scene] { return sizingForReport(scene); });
    std::future<std::shared_ptr<const VibrationResults>> vibration_run = std::async(
        std::launch::async, [&scene, &motion, &vibration_sets] { return computeVibration(scene, motion, vibration_sets); });
    Progress progress(err, static_cast<int>(sets.size()) + 10, o.progress);
    progress.step("pictures: the robot");
    std::vector<Diagnostic>& warnings = parts.warnings;
    warnings = graph.warnings;
    try {
      parts.pictures = renderPictures(scene, dir, warnings, progress);
    } catch (const render::ContextError& e) {
      parts.pictures_error = std::string("No pictures: ") + e.what();
    }
    for (const LevelSet& set : sets) {
      progress.step("dynamics: " + set.name);
      parts.runs.push_back(runLevelSet(scene, set, motion, o.samples, dir));
    }
    progress.step("torque plots");
    try {
      parts.plots = renderTorquePlots(parts.runs, dir, paperCaseStudy(scene));
    } catch (const render::ContextError& e) {
      parts.pictures_error = std::string("No plots: ") + e.what();
    }
    progress.step("gear coupling");
    parts.coupling = compareCoupling(scene, graph, motion, dir);
    progress.step("workspace");
    parts.workspace = workspaceSection(workspace_run.get(), dir, warnings);
    progress.step("sizing");
    parts.sizing = sizingSection(sizing_run.get(), dir);
    progress.step("vibration");
    parts.vibration = vibrationSection(scene, motion, *vibration_run.get(), dir);
    progress.step("interference");  // last: its worker has had every other section's time
    parts.interference = interferenceSection(interference_run.get(), motion, dir, warnings);

    // ---- the documents
    const std::string md = reportMarkdown(o, scene, motion, parts);
    writeFileAtomically((dir / "index.md").string(), md);
    writeFileAtomically((dir / "index.html").string(), toHtml(md, "RStation report: " + scene.top.name));
    folder.commit();
    progress.step("done");
    progress.finish();
    out << "wrote " << (fs::path(o.output) / "index.html").string() << " and index.md with "
        << parts.pictures.size() + parts.plots.size() << " pictures and " << parts.runs.size() << " dynamics runs\n";
    return kDone;
  }, kAnalysisFailed);
}

}  // namespace rs::app
