// The report's Vibration section: simulation per level set, tool-point error plot, modes.
#include "app/report_vibration.hpp"

#include "app/atomic_file.hpp"
#include "app/scene_loading.hpp"
#include "app/text_format.hpp"
#include "engine/design/catalog.hpp"
#include "engine/design/elastic_drives.hpp"
#include "engine/solve/dynamics.hpp"
#include "engine/solve/modes.hpp"
#include "engine/solve/simulate.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/plot.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace rs::app {

namespace {

namespace fs = std::filesystem;

/// One level set simulated, or why it was not.
struct VibrationRun {
  VibrationLevelSet set;
  std::optional<SimulationRun> run;
  std::vector<double> modes_hz;     ///< natural frequencies, motors held, lowest first
  int elastic_axes = 0;             ///< drives made elastic
  std::string error;
};

/// The frame the report follows: the top module's gateway "tool" where there is one, else the
/// last link's origin.
int toolFrame(const Scene& scene, const FlatGraph& graph, const Model& model) {
  for (const Gateway& g : scene.top.gateways)
    if (g.name == "tool") {
      LoadedScene loaded{scene, graph, model};
      return resolveFrame(loaded, "tool");
    }
  return model.findFrame(model.link_name.back());
}

VibrationRun simulateSet(const Scene& scene, const Catalog& catalog, const Motion& motion, const VibrationLevelSet& set) {
  VibrationRun r;
  r.set = set;
  try {
    const FlatGraph graph = flatten(scene, set.levels);
    const Model model = compile(graph);
    const ElasticDrives drives = elasticDrives(scene, model, catalog);
    r.elastic_axes = static_cast<int>(drives.axes.size());
    Plant plant(model, drives.spec);
    SimulationOptions options;  // computed torque at the plant's own level, 1 kHz, 10 Hz PD
    options.tool_frame = toolFrame(scene, graph, model);
    r.run = simulate(model, plant, model, motion, options);
    // Modes at the motion's first pose, held by the torques that hold it there at rest.
    const DynamicsRun start = inverseDynamicsAt(model, motion, {motion.start_time()});
    const ModalAnalysis modes = modalAnalysis(plant, start.q_all.front(), start.tau_actuator.front());
    for (const Mode& m : modes.modes) r.modes_hz.push_back(m.frequency);
  } catch (const SceneError& e) {
    r.error = e.diagnostics().front().str();
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

std::string csvOf(const std::vector<VibrationRun>& runs) {
  std::ostringstream csv;
  csv << "level set,t [s],tool error [mm],tool angle error [mrad]\n";
  for (const VibrationRun& r : runs) {
    if (!r.run) continue;
    for (size_t n = 0; n < r.run->t.size(); ++n)
      csv << "\"" << r.set.name << "\"," << r.run->t[n] << "," << 1e3 * r.run->tool_error[n] << ","
          << 1e3 * r.run->tool_angle_error[n] << "\n";
  }
  return csv.str();
}

}  // namespace

std::string vibrationSection(const Scene& scene, const Motion& motion, const std::vector<VibrationLevelSet>& sets,
                             const fs::path& dir) {
  std::ostringstream md;
  static const Catalog none;
  const Catalog* catalog = &none;
  try {
    catalog = &defaultCatalog();  // read once per process, as `size` and `simulate` read it
  } catch (const std::exception& e) {
    md << "No catalogue (" << e.what() << "): every drive is rigid.\n\n";
  }
  std::vector<VibrationRun> runs;
  for (const VibrationLevelSet& set : sets) runs.push_back(simulateSet(scene, *catalog, motion, set));

  md << "The robot follows the motion under computed-torque control (1 kHz, zero-order hold, PD at 10 Hz "
        "bandwidth on the motor side, the inverse dynamics of the same level as feed-forward), integrated by "
        "RK4 with the step the plant's fastest mode allows (h ≤ 1/ω_max, every coordinate free). Where a drive's module is at the intermediate or low level, its reducer is "
        "elastic with the catalogue's torsional stiffness (K1/K2/K3; a damping ratio of 5 % assumed: the "
        "datasheets give none); at the high level everything is rigid. Residual vibration: the tool point's "
        "largest excursion, after the motion ends, about where it comes to rest; settling: when it stays "
        "within 0.1 mm.\n\n";
  md << "| levels | elastic drives | peak tool error [mm] | peak orientation error [mrad] | residual vibration [mm] | "
        "settling [s] | first modes, motors held [Hz] | RK4 steps a period |\n|---|---|---|---|---|---|---|---|\n";
  for (const VibrationRun& r : runs) {
    if (!r.run) continue;
    const SimulationRun& s = *r.run;
    std::string modes;
    for (size_t m = 0; m < r.modes_hz.size() && m < 3; ++m) modes += (m ? ", " : "") + number(r.modes_hz[m], 3);
    md << "| " << r.set.name << " | " << r.elastic_axes << " | " << number(1e3 * s.peak_tool_error, 3) << " | "
       << number(1e3 * s.peak_tool_angle_error, 3) << " | " << number(1e3 * s.residual_vibration, 3) << " | "
       << (s.settling_time < 0 ? std::string("not within ") + number(s.t.back() - s.motion_end, 2) + " s"
                               : number(s.settling_time, 3))
       << " | " << (modes.empty() ? "none (rigid)" : modes) << " | " << s.substeps << " |\n";
  }
  md << "\n";
  for (const VibrationRun& r : runs)
    if (!r.error.empty()) md << "Not simulated for " << r.set.name << ": " << r.error << "\n\n";
  writeFileAtomically((dir / "vibration.csv").string(), csvOf(runs));
  try {
    render::OffscreenContext context;
    render::Renderer renderer;
    render::PlotOptions po;
    po.width = 900;
    po.height = 460;
    render::Plot plot;
    plot.title = "Tool-point tracking error along the motion and after it (ends at t = " +
                 number(motion.start_time() + motion.duration(), 3) + " s)";
    render::Panel panel;
    panel.x = {"t", "s", {}, {}};
    panel.y = {"tool position error", "mm", {}, {}};
    for (const VibrationRun& r : runs) {
      if (!r.run) continue;
      render::Series s;
      s.name = r.set.name;
      s.x = r.run->t;
      for (double e : r.run->tool_error) s.y.push_back(1e3 * e);
      panel.series.push_back(s);
    }
    plot.panels.push_back(panel);
    render::writePng(renderer.renderPlot(plot, po), (dir / "vibration_tool_error.png").string());
    md << "![The tool point's position error at each level set: the rigid high level follows closely and comes "
          "to rest; the elastic levels lag and ring after the motion ends (the paper's finding: vibration "
          "comes from the transmissions).](vibration_tool_error.png)\n\n";
  } catch (const render::ContextError& e) {
    md << "No plot: " << e.what() << "\n\n";
  }
  md << "Data: [vibration.csv](vibration.csv)\n";
  return md.str();
}

}  // namespace rs::app
