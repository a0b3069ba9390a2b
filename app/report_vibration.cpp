// The report's Vibration section: simulation per level set, tool-point error plot, modes, frequency map.
#include "app/report_vibration.hpp"

#include "app/atomic_file.hpp"
#include "app/frequency_map_picture.hpp"
#include "app/report_detail.hpp"
#include "app/scene_loading.hpp"
#include "app/text_format.hpp"
#include "engine/design/catalog.hpp"
#include "engine/design/elastic_drives.hpp"
#include "engine/solve/dynamics.hpp"
#include "engine/solve/frequency_map.hpp"
#include "engine/solve/modes.hpp"
#include "engine/solve/simulate.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/plot.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

namespace rs::app {

namespace vibration_detail {

/// The tool point counts as settled within 0.01 mm of where it comes to rest: an arm ringing on
/// its reducers after a motion swings about a tenth of a millimetre (the HR120 after its pick:
/// 0.09 mm), so `simulate`'s 0.1 mm would call every level settled at once.
constexpr double kSettleTolerance = 1e-5;  // [m]

namespace fs = std::filesystem;

constexpr int kModesListed = 3;  // modes per level set in the table of first modes
constexpr int kMapGrid = 12;     // poses per joint of the report's frequency map

/// One level set simulated, or why it was not.
struct VibrationRun {
  VibrationLevelSet set;
  std::optional<SimulationRun> run;
  std::vector<double> modes_hz;     ///< natural frequencies, motors held, lowest first
  std::vector<Mode> modes;          ///< the modes themselves (frequency, damping, shape)
  std::vector<std::string> mode_coordinate;  ///< per mode: the free coordinate of its largest entry
  std::vector<std::string> mode_joint;       ///< per mode: the main joint it moves most (δq = Γ̃ φ), "-" none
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
    options.settle_tolerance = kSettleTolerance;
    r.run = simulate(model, plant, model, motion, options);
    // Modes at the motion's first pose, held by the torques that hold it there at rest.
    const DynamicsRun start = inverseDynamicsAt(model, motion, {motion.start_time()});
    const ModalAnalysis modes = modalAnalysis(plant, start.q_all.front(), start.tau_actuator.front());
    for (const Mode& m : modes.modes) r.modes_hz.push_back(m.frequency);
    r.modes = modes.modes;
    for (const Mode& m : modes.modes) {
      Eigen::Index at = 0;
      m.shape.cwiseAbs().maxCoeff(&at);
      r.mode_coordinate.push_back(modes.coordinates[at]);
    }
    for (int j : mainJointOfModes(plant, modes, start.q_all.front(), start.tau_actuator.front(), kModesListed))
      r.mode_joint.push_back(j >= 0 ? model.q_name[j] : "-");
  } catch (const SceneError& e) {
    r.error = e.diagnostics().front().str();
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

/// The frequency map at one level set: the scene there, its map, or why not.
struct VibrationMap {
  std::string set;                  ///< the level set's name
  FlatGraph graph;
  Model model;
  std::optional<FrequencyMap> map;
  std::string error;
};

/// The map at the level set's levels, the other joints at the motion's first pose, carrying what
/// the motion carries there (engine/solve/frequency_map.hpp).
VibrationMap mapSet(const Scene& scene, const Catalog& catalog, const Motion& motion, const VibrationLevelSet& set) {
  VibrationMap v;
  v.set = set.name;
  try {
    v.graph = flatten(scene, set.levels);
    v.model = compile(v.graph);
    const ElasticDrives drives = elasticDrives(scene, v.model, catalog);
    const DynamicsRun start = inverseDynamicsAt(v.model, motion, {motion.start_time()});
    FrequencyMapOptions o;
    o.grid = kMapGrid;
    o.pose = start.q_all.front();
    o.payload = start.payload.empty() ? -1 : start.payload.front();
    o.threads = 0;
    o.frame = toolFrame(scene, v.graph, v.model);
    v.map = frequencyMap(v.model, drives.spec, o);
  } catch (const SceneError& e) {
    v.error = e.diagnostics().front().str();
  } catch (const std::exception& e) {
    v.error = e.what();
    if (v.error.rfind("frequency map: ", 0) == 0) v.error = v.error.substr(15);
  }
  return v;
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

}  // namespace vibration_detail

using namespace vibration_detail;

struct VibrationResults {
  std::string catalog_note;        ///< "" or why every drive is rigid
  std::vector<VibrationRun> runs;  ///< one per level set
  std::optional<VibrationMap> map; ///< at the intermediate level set, where there is one
};

std::shared_ptr<const VibrationResults> computeVibration(const Scene& scene, const Motion& motion,
                                                         const std::vector<VibrationLevelSet>& sets) {
  auto out = std::make_shared<VibrationResults>();
  static const Catalog none;
  const Catalog* catalog = &none;
  try {
    catalog = &defaultCatalog();  // read once per process, as `size` and `simulate` read it
  } catch (const std::exception& e) {
    out->catalog_note = std::string("No catalogue (") + e.what() + "): every drive is rigid.\n\n";
  }
  for (const VibrationLevelSet& set : sets) out->runs.push_back(simulateSet(scene, *catalog, motion, set));
  // The frequency map at the intermediate level (where the report's modes are lumped at the joints).
  for (const VibrationLevelSet& set : sets)
    if (set.key == "intermediate") out->map = mapSet(scene, *catalog, motion, set);
  return out;
}

std::string vibrationSection(const Scene& scene, const Motion& motion, const VibrationResults& results,
                             const fs::path& dir) {
  std::ostringstream md;
  md << results.catalog_note;
  const std::vector<VibrationRun>& runs = results.runs;

  md << "The robot follows the motion under computed-torque control (1 kHz, zero-order hold, PD at 10 Hz "
        "bandwidth on the motor side, the inverse dynamics of the same level as feed-forward), integrated by "
        "RK4 with the step the plant's fastest mode allows (h ≤ 1/ω_max, every coordinate free). Where a drive's module is at the intermediate or low level, its reducer is "
        "elastic with the catalogue's torsional stiffness (K1/K2/K3; a damping ratio of 5 % assumed: the "
        "datasheets give none); at the high level everything is rigid. Residual vibration: the tool point's "
        "largest excursion, after the motion ends, about where it comes to rest; settling: when it stays "
        "within 0.01 mm.\n\n";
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

  // ---- the first modes per level set
  std::ostringstream modes_md;
  modes_md << "The first modes at the motion's first pose, motors held by the torques that hold it at rest (the elastic "
              "elements linearised where the links come to rest under the load, each reducer on its loaded slope); \"moves most\" is the main joint with the largest share of the "
              "mode, δq = Γ̃ φ, \"largest entry\" the plant's own coordinate with the largest share:\n\n";
  modes_md << "| levels | mode | f [Hz] | damping ratio ζ | moves most | largest entry |\n|---|---|---|---|---|---|\n";
  for (const VibrationRun& r : runs) {
    if (!r.error.empty()) continue;
    if (r.modes.empty()) {
      modes_md << "| " << r.set.name << " | - | rigid: none | | | |\n";
      continue;
    }
    for (size_t m = 0; m < r.modes.size() && m < static_cast<size_t>(kModesListed); ++m)
      modes_md << "| " << (m == 0 ? r.set.name : "") << " | " << m + 1 << " | " << number(r.modes[m].frequency, 4) << " | "
               << number(r.modes[m].damping_ratio, 3) << " | " << (m < r.mode_joint.size() ? r.mode_joint[m] : "-") << " | "
               << r.mode_coordinate[m] << " |\n";
  }
  modes_md << "\n";

  // ---- the frequency map at the intermediate level (where the report's modes are lumped at the joints)
  const VibrationMap* map = results.map ? &*results.map : nullptr;
  double draw_seconds = 0.0;  // wall time of the map's picture
  std::ostringstream map_md;
  if (map && !map->map) map_md << "No frequency map at the " << map->set << " level: " << map->error << ".\n\n";

  std::ostringstream plot_md;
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
    // Headroom above the largest error, so that the legend's five rows (top left, inside the axes)
    // cover no curve.
    double peak = 0.0;
    for (const render::Series& s : panel.series)
      for (double y : s.y) peak = std::max(peak, y);
    if (peak > 0.0) panel.y.max = 1.7 * peak;
    plot.panels.push_back(panel);
    // After the motion ends, on its own scale: the ringing about each level's rest.
    const double t_end = motion.start_time() + motion.duration();
    render::Panel after;
    after.title = "after the motion ends";
    after.x = {"t", "s", t_end - 0.05, {}};
    after.y = {"tool position error", "mm", {}, {}};
    after.legend = false;
    for (size_t k = 0; k < panel.series.size(); ++k) {
      const render::Series& full = panel.series[k];
      plot.panels.front().series[k].color = render::paletteColor(static_cast<int>(k));  // the same colour in both panels
      render::Series tail;
      tail.name = full.name;
      tail.color = render::paletteColor(static_cast<int>(k));
      for (size_t n = 0; n < full.x.size(); ++n)
        if (full.x[n] >= t_end - 0.05) {
          tail.x.push_back(full.x[n]);
          tail.y.push_back(full.y[n]);
        }
      after.series.push_back(tail);
    }
    plot.panels.push_back(after);
    po.height = 720;
    render::writePng(renderer.renderPlot(plot, po), (dir / "vibration_tool_error.png").string());
    plot_md << "![The tool point's position error at each level set, along the motion (top) and after it ends "
               "(bottom, on its own scale): the rigid high level follows closely and comes to rest; the elastic "
               "levels lag and ring about their deflected rest after the motion ends"
            << (report::paperCaseStudy(scene) ? " (the paper's finding: vibration comes from the transmissions)" : "")
            << ".](vibration_tool_error.png)\n\n";
    if (map && map->map) {
      const FrequencyMap& f = *map->map;
      const auto drawn = std::chrono::steady_clock::now();
      std::vector<Diagnostic> warnings;  // mesh stand-ins: the report's pictures of the robot warn of them already
      const render::Image img = frequencyMapImage(
          map->graph, map->model, f, renderer, 1000, 750,
          "First natural frequency, motors held: " + scene.top.name + ", " + map->set + " level", warnings);
      render::writePng(img, (dir / "vibration_frequency_map.png").string());
      draw_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - drawn).count();
      map_md << "![The first natural frequency f1 over the workspace at the " << map->set
             << " level, motors held: the section through the base axis that " << f.joint_names[0] << " and "
             << f.joint_names[1] << " move the tool point in (stepped over their limits, " << f.grid << " × " << f.grid
             << " poses; the other joints at the motion's first pose), each pose's tool point a square coloured by f1, "
                "dark where the robot is softest; the softest pose framed red, the robot drawn grey there.]"
                "(vibration_frequency_map.png)\n\n";
    }
  } catch (const render::ContextError& e) {
    plot_md << "No plot: " << e.what() << "\n\n";
  }
  if (map && map->map) {
    const FrequencyMap& f = *map->map;
    const FrequencyMapPose &lo = f.poses[f.lowest], &hi = f.poses[f.highest];
    auto joint = [&](const FrequencyMapPose& p) { return p.joint >= 0 ? map->model.q_name[p.joint] : std::string("-"); };
    map_md << "Over this section f1 runs from " << number(lo.frequency, 4) << " Hz (the softest pose: "
           << frequencyMapPoseText(map->model, f, f.lowest) << ", the tool " << number(lo.radial, 3)
           << " m from the base axis at z = " << number(lo.height, 3) << " m; a mode of " << joint(lo) << ") to "
           << number(hi.frequency, 4) << " Hz (" << frequencyMapPoseText(map->model, f, f.highest) << ", "
           << number(hi.radial, 3) << " m out at z = " << number(hi.height, 3) << " m; a mode of " << joint(hi) << "). "
           << f.valid << " of " << f.poses.size() << " poses mapped";
    if (f.open_loops + f.outside_limits + f.failed > 0)
      map_md << " (" << f.open_loops << " with the loops open, " << f.outside_limits << " past a limit, " << f.failed << " failed)";
    map_md << "; computed in " << number(f.seconds, 2) << " s on " << f.threads << " thread" << (f.threads == 1 ? "" : "s");
    if (draw_seconds > 0) map_md << ", drawn in " << number(draw_seconds, 2) << " s";
    map_md << " (`rstation modes --map` maps it finer).\n\n";
  }
  md << plot_md.str() << modes_md.str() << map_md.str();
  md << "Data: [vibration.csv](vibration.csv)\n";
  return md.str();
}

}  // namespace rs::app
