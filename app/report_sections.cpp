// `rstation report`, the per-topic sections: the pictures of the robot, the torque plots,
// the dynamics per level and focused, the kinematic comparison through the gear coupling,
// the workspace, the interference along the motion and the sizing. Each section computes its
// analysis, writes its pictures and CSVs into the report's folder and returns what the
// document shows (report_detail.hpp declares them; runReport puts them together).
//
// [SECTION] pictures
// [SECTION] dynamics per level and focused
// [SECTION] kinematic comparison through the gear coupling
// [SECTION] workspace
// [SECTION] interference along the motion
// [SECTION] sizing
#include "app/report_detail.hpp"

#include "app/atomic_file.hpp"
#include "app/collision_shapes.hpp"
#include "app/dynamics_command.hpp"
#include "app/limit_checks.hpp"
#include "app/render_scene.hpp"
#include "app/scene_loading.hpp"
#include "app/text_format.hpp"
#include "app/workspace_command.hpp"
#include "app/size_command.hpp"
#include "engine/collide/interference.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/dynamics.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"
#include "render/camera.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/plot.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

namespace rs::app::report {

namespace fs = std::filesystem;

// [SECTION] pictures -------------------------------------------------------------------------

/// Renders the robot: whole, each top-level module highlighted, and the low-level detail of
/// each module that has transmission elements. Throws render::ContextError without OSMesa.
std::vector<Picture> renderPictures(const Scene& scene, const fs::path& dir, std::vector<Diagnostic>& warnings,
                                    Progress& progress) {
  std::vector<Picture> pictures;
  render::OffscreenContext context;
  render::Renderer renderer;
  render::MeshCache& meshes = render::MeshCache::shared();  // read once for every section
  render::RenderOptions options;
  options.width = 960;
  options.height = 640;
  // Every picture with its colour legend; at the low level the main links are drawn X-ray
  // (translucent) over the gear trains inside them.
  auto shoot = [&](const FlatGraph& graph, const Model& model, const RenderSceneOptions& ro,
                   const std::vector<int>& focus_links, const std::string& file, const std::string& caption) {
    Data data(model);
    VecX q = model.q_init;
    forwardKinematics(model, data, q);
    RenderSceneOptions with_legend = ro;
    with_legend.legend = true;
    render::Scene rs = buildRenderScene(graph, model, data, meshes, with_legend, warnings);
    render::Camera camera;
    if (focus_links.empty()) {
      camera = render::fitCamera(render::CameraPreset::Iso, render::scenePoints(rs),
                                 float(options.width) / float(options.height));
    } else {
      // Frame the focused links whole: every vertex of their shapes, and their ports.
      render::Scene focus;
      for (const render::Body& b : rs.bodies)
        for (int k : focus_links)
          if (b.name == model.link_name[k]) focus.bodies.push_back(b);
      std::vector<render::Vec3f> points = render::scenePoints(focus);
      for (int k : focus_links)
        for (int f = 0; f < static_cast<int>(model.frame_name.size()); ++f)
          if (model.frame_link[f] == k) {
            const Vec3 p = (data.link_pose[k] * model.frame_pose[f]).p;
            points.push_back({float(p.x()), float(p.y()), float(p.z())});
          }
      camera = render::fitCamera(render::CameraPreset::Iso, points, float(options.width) / float(options.height), 0.12f);
    }
    writePngAtomically(renderer.render(rs, camera, options), dir / file);
    pictures.push_back({file, caption});
  };

  const FlatGraph high = flatten(scene, app::uniformLevel(flatten(scene), Level::High));
  const Model high_model = compile(high);
  shoot(high, high_model, {}, {}, "robot_high.png", "The whole robot at the high level (main links), coloured by module.");
  progress.step("pictures: modules");
  for (size_t m = 1; m < high.modules.size(); ++m) {
    if (high.modules[m].parent != 0) continue;
    RenderSceneOptions ro;
    ro.highlight_meaning = "module '" + high.modules[m].path + "'";
    for (int k = 0; k < high_model.nlinks; ++k) {
      int mod = high_model.link_module[k];
      while (mod > 0 && high.modules[mod].parent != 0) mod = high.modules[mod].parent;
      if (mod == static_cast<int>(m)) ro.highlight.push_back(high_model.link_name[k]);
    }
    shoot(high, high_model, ro, {}, "module_" + fileKey(high.modules[m].path) + ".png",
          "Module '" + high.modules[m].path + "' highlighted in red within the robot.");
  }
  progress.step("pictures: low-level detail");
  const FlatGraph low = flatten(scene, app::uniformLevel(high, Level::Low));
  const Model low_model = compile(low);
  RenderSceneOptions by_level;
  by_level.color_by = ColorBy::Level;
  shoot(low, low_model, by_level, {}, "robot_low.png",
        "The whole robot at the low level: every transmission element drawn (darker), seen through the main "
        "links drawn X-ray (translucent), coloured by level.");
  for (size_t m = 1; m < low.modules.size(); ++m) {
    if (low.modules[m].parent != 0) continue;
    std::vector<int> links;
    bool has_transmission = false;
    for (int k = 0; k < low_model.nlinks; ++k) {
      int mod = low_model.link_module[k];
      while (mod > 0 && low.modules[mod].parent != 0) mod = low.modules[mod].parent;
      if (mod != static_cast<int>(m)) continue;
      links.push_back(k);
      has_transmission |= low_model.link_role[k] == Role::Transmission;
    }
    if (!has_transmission || links.empty()) continue;
    RenderSceneOptions ro = by_level;
    ro.highlight_meaning = "transmission of '" + low.modules[m].path + "'";
    for (int k : links)
      if (low_model.link_role[k] == Role::Transmission) ro.highlight.push_back(low_model.link_name[k]);
    shoot(low, low_model, ro, links, "detail_" + fileKey(low.modules[m].path) + "_low.png",
          "Low-level detail of module '" + low.modules[m].path +
              "': its transmission elements (gears, shafts, rotors) in red, seen through its main links drawn "
              "X-ray (translucent); the rest of the robot coloured by level.");
  }
  return pictures;
}

/// One torque plot per main joint, a curve per level set.
std::vector<Picture> renderTorquePlots(const std::vector<LevelRun>& runs, const fs::path& dir, bool cite_paper) {
  std::vector<Picture> plots;
  const LevelRun* first = nullptr;
  for (const LevelRun& r : runs)
    if (r.run) {
      first = &r;
      break;
    }
  if (!first) return plots;
  render::OffscreenContext context;
  render::Renderer renderer;
  render::PlotOptions po;
  po.width = 900;
  po.height = 420;
  for (size_t j = 0; j < first->run->main_joints.size(); ++j) {
    const std::string joint = first->run->main_joints[j];
    const CoordinateUnits& u = first->main_units[j];  // torque [N·m], or force [N] for a prismatic joint
    const std::string quantity = u.effort_name;
    render::Plot plot;
    plot.title = std::string(1, static_cast<char>(std::toupper(quantity[0]))) + quantity.substr(1) + " of joint " + joint +
                 " along the motion";
    render::Panel panel;
    panel.x = {"t", "s", {}, {}};
    panel.y = {quantity, u.effort, {}, {}};
    for (const LevelRun& r : runs) {
      if (!r.run) continue;
      const auto it = std::find(r.run->main_joints.begin(), r.run->main_joints.end(), joint);
      if (it == r.run->main_joints.end()) continue;
      const size_t col = it - r.run->main_joints.begin();
      render::Series s;
      s.name = r.set.name;
      s.x = r.run->t;
      for (const VecX& tau : r.run->tau) s.y.push_back(tau[col]);
      panel.series.push_back(s);
    }
    plot.panels.push_back(panel);
    const std::string file = "torque_" + fileKey(joint) + ".png";
    writePngAtomically(renderer.renderPlot(plot, po), dir / file);
    plots.push_back({file, "Joint " + joint + ": " + quantity + " at each level (and focused)" +
                               (cite_paper ? std::string(", the paper's Figs. 16–20.") : std::string("."))});
  }
  return plots;
}

// [SECTION] dynamics per level and focused ---------------------------------------------------

std::vector<LevelSet> levelSets(const FlatGraph& graph) {
  std::vector<LevelSet> sets;
  for (Level l : {Level::High, Level::Intermediate, Level::Low})
    sets.push_back({toString(l), toString(l), uniformLevel(graph, l)});
  for (size_t m = 1; m < graph.modules.size(); ++m) {
    if (graph.modules[m].parent != 0) continue;
    LevelSet s{"focused: " + graph.modules[m].path + " low, rest high", "focus_" + fileKey(graph.modules[m].path),
               uniformLevel(graph, Level::High)};
    for (size_t k = 0; k < graph.modules.size(); ++k) {
      // The module and everything inside it at the low level.
      int up = static_cast<int>(k);
      while (up > 0 && up != static_cast<int>(m)) up = graph.modules[up].parent;
      if (up == static_cast<int>(m)) s.levels[graph.modules[k].path] = Level::Low;
    }
    sets.push_back(s);
  }
  return sets;
}

LevelRun runLevelSet(const Scene& scene, const LevelSet& set, const Motion& motion, int samples, const fs::path& dir) {
  LevelRun r;
  r.set = set;
  try {
    const Model model = compile(flatten(scene, set.levels));
    r.nlinks = model.nlinks;
    r.nq = model.nq;
    r.nc = model.nc;
    r.run = inverseDynamicsAlong(model, motion, samples);
    r.csv = "dynamics_" + set.key + ".csv";
    writeFileAtomically((dir / r.csv).string(), csvOf(*r.run, model));
    for (const std::string& j : r.run->main_joints) r.main_units.push_back(coordinateUnits(model, j));
    for (const LimitViolation& v : checkRunLimits(scene, model, *r.run)) r.violations.push_back(describe(v, model));
    // The paper's Tables I and II: a 1,000-sample motion, timed.
    const DynamicsRun timing = inverseDynamicsAlong(model, motion, 1000);
    r.us_per_sample = timing.seconds_per_sample * 1e6;
    r.ms_per_motion = timing.seconds_per_sample * 1000 * 1e3;
  } catch (const SceneError& e) {
    r.error = e.diagnostics().front().str();
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

// [SECTION] kinematic comparison through the gear coupling -----------------------------------

CouplingComparison compareCoupling(const Scene& scene, const FlatGraph& graph, const Motion& motion, const fs::path& dir) {
  CouplingComparison out;
  Model low;
  try {
    low = compile(flatten(scene, uniformLevel(graph, Level::Low)));
  } catch (const std::exception& e) {
    out.text = std::string("The low level does not compile: ") + e.what();
    return out;
  }
  std::vector<int> D, motors;
  for (int i = 0; i < low.nq; ++i) {
    if (low.q_role[i] == Role::Main && low.q_actuation[i] == Actuation::Transmission) D.push_back(i);
  }
  for (size_t c = 0; c < low.independent.size(); ++c)
    if (low.q_actuation[low.independent[c]] == Actuation::Motor) motors.push_back(static_cast<int>(c));
  if (D.empty() || motors.empty()) {
    out.text = "No main joint is driven through a transmission at the low level: levels agree kinematically.";
    return out;
  }
  Data data(low);
  loopVelocityMap(low, data, low.q_init);
  // G: rates of the transmitted main joints per motor rate (rows of Γ).
  MatX G(D.size(), motors.size());
  for (size_t r = 0; r < D.size(); ++r) {
    const auto it = std::find(low.dependent.begin(), low.dependent.end(), D[r]);
    for (size_t c = 0; c < motors.size(); ++c)
      G(r, c) = it == low.dependent.end() ? 0.0 : data.gamma(it - low.dependent.begin(), motors[c]);
  }
  std::ostringstream text;
  text << "Coupling matrix G (rates of the main joints per motor rate, at the low level):\n\n";
  text << "| joint |";
  for (int c : motors) text << " " << low.q_name[low.independent[c]] << " |";
  text << "\n|---|";
  for (size_t c = 0; c < motors.size(); ++c) text << "---|";
  text << "\n";
  for (size_t r = 0; r < D.size(); ++r) {
    text << "| " << low.q_name[D[r]] << " |";
    for (size_t c = 0; c < motors.size(); ++c) text << " " << number(G(r, c), 5) << " |";
    text << "\n";
  }
  // Pair each main joint with the motor that moves it most.
  std::vector<int> pair(D.size(), -1);
  for (size_t r = 0; r < D.size(); ++r) {
    int best = -1;
    for (size_t c = 0; c < motors.size(); ++c)
      if (best < 0 || std::abs(G(r, c)) > std::abs(G(r, best))) best = static_cast<int>(c);
    pair[r] = best;
  }
  bool coupled = false;
  for (size_t r = 0; r < D.size(); ++r)
    for (size_t c = 0; c < motors.size(); ++c)
      if (static_cast<int>(c) != pair[r] && std::abs(G(r, c)) > 1e-9 * std::abs(G(r, pair[r]))) coupled = true;
  if (!coupled) {
    text << "\nEach motor drives one joint: the levels agree kinematically.\n";
    out.text = text.str();
    return out;
  }
  // Commanded main-joint angles from the motion (by name); naive motor commands; realised angles.
  std::vector<int> col(D.size(), -1);
  for (size_t r = 0; r < D.size(); ++r)
    for (size_t j = 0; j < motion.joints().size(); ++j)
      if (motion.joints()[j] == low.q_name[D[r]]) col[r] = static_cast<int>(j);
  std::ostringstream csv;
  csv << "t [s]";
  for (int d : D) csv << ",commanded_" << low.q_name[d] << " [rad],realised_" << low.q_name[d] << " [rad]";
  csv << "\n";
  render::Plot plot;
  plot.title = "Main joints driven through the gear coupling, motors commanded as if uncoupled";
  render::Panel panel;
  panel.x = {"t", "s", {}, {}};
  panel.y = {"joint angle", "rad", {}, {}};
  std::vector<render::Series> commanded(D.size()), realised(D.size());
  const int n = 201;
  VecX qm, qdm, qddm;
  for (int k = 0; k < n; ++k) {
    const double t = motion.start_time() + motion.duration() * k / (n - 1);
    motion.sample(t, qm, qdm, qddm);
    VecX dq_cmd(D.size()), dmotor = VecX::Zero(motors.size());
    for (size_t r = 0; r < D.size(); ++r) {
      dq_cmd[r] = col[r] >= 0 ? qm[col[r]] - low.q_init[D[r]] : 0.0;
      dmotor[pair[r]] = dq_cmd[r] / G(r, pair[r]);
    }
    const VecX dq_real = G * dmotor;
    csv << t;
    for (size_t r = 0; r < D.size(); ++r) {
      const double c = low.q_init[D[r]] + dq_cmd[r], re = low.q_init[D[r]] + dq_real[r];
      csv << "," << c << "," << re;
      commanded[r].x.push_back(t);
      commanded[r].y.push_back(c);
      realised[r].x.push_back(t);
      realised[r].y.push_back(re);
    }
    csv << "\n";
  }
  // Only the joints the coupling moves off their command: commanded and realised above, the
  // deviation realised − commanded below.
  render::Panel deviation;
  deviation.title = "deviation caused by the coupling";
  deviation.x = {"t", "s", {}, {}};
  deviation.y = {"realised − commanded", "rad", {}, {}};
  for (size_t r = 0; r < D.size(); ++r) {
    render::Series dev;
    dev.name = low.q_name[D[r]];
    dev.x = commanded[r].x;
    double worst = 0;
    for (size_t k = 0; k < commanded[r].y.size(); ++k) {
      dev.y.push_back(realised[r].y[k] - commanded[r].y[k]);
      worst = std::max(worst, std::abs(dev.y.back()));
    }
    if (worst < 1e-9) continue;
    const render::Color c = render::paletteColor(static_cast<int>(deviation.series.size()));
    commanded[r].name = low.q_name[D[r]] + " commanded";
    realised[r].name = low.q_name[D[r]] + " realised";
    commanded[r].color = render::Color{c.r * 0.55f, c.g * 0.55f, c.b * 0.55f, 1};
    realised[r].color = c;
    dev.color = c;
    panel.series.push_back(commanded[r]);
    panel.series.push_back(realised[r]);
    deviation.series.push_back(dev);
  }
  plot.panels.push_back(panel);
  plot.panels.push_back(deviation);
  out.csv = "coupling.csv";
  writeFileAtomically((dir / out.csv).string(), csv.str());
  try {
    render::OffscreenContext context;
    render::Renderer renderer;
    render::PlotOptions po;
    po.width = 900;
    po.height = 640;
    writePngAtomically(renderer.renderPlot(plot, po), dir / "coupling.png");
    out.plot = Picture{"coupling.png",
                       std::string("Commanded against realised main-joint angles when each motor is commanded as if it "
                                   "drove its joint alone: the gear coupling") +
                           (paperCaseStudy(scene) ? " (the paper's gear interference)" : "") + " moves the others too."};
  } catch (const render::ContextError& e) {
    text << "\nPlot not drawn: " << e.what() << "\n";
  }
  text << "\nThe coupling is not diagonal: driving one wrist motor moves more than one joint.\n";
  out.text = text.str();
  return out;
}

// [SECTION] workspace ------------------------------------------------------------------------

WorkspaceRun workspaceForReport(const Scene& scene) {
  WorkspaceRun run;
  try {
    run.graph = flatten(scene, uniformLevel(flatten(scene), Level::Kinematic));
    run.model = compile(run.graph);
    WorkspaceOptions o;
    o.samples = 500000;
    o.voxel_divisions = 48;  // coarser than the command's reach / 64: enough hits per voxel in 3D at this count
    run.result = computeWorkspace(run.model, o);
  } catch (const std::exception& e) {
    run.error = e.what();
  }
  return run;
}

std::string workspaceSection(const WorkspaceRun& run, const fs::path& dir, std::vector<Diagnostic>& warnings) {
  std::ostringstream md;
  if (!run.result) return "Not computed: " + run.error + "\n";
  const WorkspaceResult& r = *run.result;
  try {
    md << "The reachable set of `" << r.frame << "`: " << r.samples << " configurations drawn uniformly within the "
       << "joint limits at the kinematic level, in voxels of " << number(r.grid.size, 3) << " m, on " << r.threads << " threads; voxels coloured by Yoshikawa's "
       << "manipulability (`rstation workspace` for more samples or another frame).\n\n";
    for (const std::string& w : r.warnings) md << "Note: " << w << ".\n\n";
    try {
      render::OffscreenContext context;
      render::Renderer renderer;
      writePngAtomically(workspaceImage(run.graph, run.model, r, renderer, 1600, 1200, warnings), dir / "workspace.png");
      md << "![Workspace: iso view and sections](workspace.png)\n\n";
    } catch (const render::ContextError& e) {
      md << "No picture: " << e.what() << "\n\n";
    }
    md << "| quantity | value |\n|---|---|\n";
    for (const auto& row : workspaceTable(r)) md << "| " << row[0] << " | " << row[1] << " |\n";
  } catch (const std::exception& e) {
    md << "Not computed: " << e.what() << "\n";
  }
  return md.str();
}

// [SECTION] interference along the motion ----------------------------------------------------

/// Every pair of bodies that may not touch, at the scene's own levels, checked densely along the
/// motion against a design margin (no picture: see interferenceSection).
InterferenceRun interferenceAlongMotion(const Scene& scene, const Motion& motion) {
  InterferenceRun run;
  try {
    run.graph = flatten(scene, {});
    run.model = compile(run.graph);
    const InterferenceChecker checker(run.model, run.graph, collisionShapes(run.graph, run.model, *run.meshes, run.warnings), {});
    MotionCheckOptions mo;
    mo.margin = kDefaultDesignMargin;  // [m], as rstation interference and the editor
    run.result = checker.alongMotion(motion, mo);
    run.excluded = checker.excluded();
    run.checked = checker.checked().size();
  } catch (const std::exception& e) {
    run.error = e.what();
  }
  return run;
}

/// The interference section from its run: the pairs checked and excluded, those that came within
/// the margin; the closest moment drawn with them red (interference.png).
std::string interferenceSection(const InterferenceRun& run, const Motion& motion, const fs::path& dir,
                                std::vector<Diagnostic>& warnings) {
  constexpr double kMargin = kDefaultDesignMargin;
  std::ostringstream md;
  warnings.insert(warnings.end(), run.warnings.begin(), run.warnings.end());
  if (!run.error.empty()) {
    md << "Not computed: " << run.error << "\n";
    return md.str();
  }
  const Model& model = run.model;
  const MotionInterference& r = run.result;
  try {
    md << run.checked << " pairs of bodies checked at the scene's own levels along the motion, "
       << r.samples << " samples (no point moves more than " << number(1000 * r.step_distance, 3)
       << " mm between two), design margin " << number(1000 * kMargin, 3) << " mm (`rstation interference` for "
       << "other levels, poses and margins). " << run.excluded.size() << " pairs may touch:\n\n";
    md << "| pair | why it is not checked |\n|---|---|\n";
    for (const ExcludedPair& p : run.excluded)
      md << "| " << model.link_name[p.a] << " – " << model.link_name[p.b] << " | " << p.reason << " |\n";
    md << "\n";
    for (const std::string& w : r.warnings) md << "Note: " << w << ".\n\n";
    if (r.pairs.empty()) {
      md << "No pair came within the margin.\n\n";
      return md.str();
    }
    md << "| pair | first within the margin [s] | minimum clearance [mm] | at [s] |\n|---|---|---|---|\n";
    std::vector<std::string> red;
    double worst = std::numeric_limits<double>::infinity(), worst_time = motion.start_time();
    for (const PairAlongMotion& p : r.pairs) {
      md << "| " << model.link_name[p.a] << " – " << model.link_name[p.b] << " | " << number(p.first_time, 4) << " | "
         << number(1000 * p.min_distance, 4) << " | " << number(p.min_time, 4) << " |\n";
      red.push_back(model.link_name[p.a]);
      red.push_back(model.link_name[p.b]);
      if (p.min_distance < worst) worst = p.min_distance, worst_time = p.min_time;
    }
    md << "\n";
    try {
      Data data(model);
      forwardKinematics(model, data, inverseDynamicsAt(model, motion, {worst_time}).q_all.front());
      RenderSceneOptions so;
      std::sort(red.begin(), red.end());
      red.erase(std::unique(red.begin(), red.end()), red.end());
      so.highlight = red;
      const RenderSceneBuilder builder(run.graph, model, so, *run.meshes, warnings);
      const render::Scene rs = builder.build(data);
      render::OffscreenContext context;
      render::Renderer renderer;
      render::RenderOptions ro;
      ro.width = 960;
      ro.height = 720;
      const render::Camera camera = render::fitCamera(render::CameraPreset::Iso, render::scenePoints(rs), 960.0f / 720.0f);
      writePngAtomically(renderer.render(rs, camera, ro), dir / "interference.png");
      md << "![The closest moment, t = " << number(worst_time, 4) << " s: the pairs within the margin red](interference.png)\n\n";
    } catch (const render::ContextError& e) {
      md << "No picture: " << e.what() << "\n\n";
    }
  } catch (const std::exception& e) {
    md << "Not computed: " << e.what() << "\n";
  }
  return md.str();
}

// [SECTION] sizing -------------------------------------------------------------------------------

/// The sizing section: every axis sized over every motion the scene names (each once, at the
/// intermediate level) against the shipped catalogue, with its pictures (`rstation size` does
/// more: a duty cycle, other levels, another catalogue, every failing pair).
SizingForReport sizingForReport(const Scene& scene) {
  SizingForReport out;
  try {
    out.run = runSizing(scene, defaultCatalog(), SizingSetup{});
  } catch (const SceneError& e) {
    out.error = e.diagnostics().front().str();
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

std::string sizingSection(const SizingForReport& sizing, const fs::path& dir) {
  std::ostringstream md;
  if (!sizing.run) {
    md << "Not computed: " << sizing.error << "\n";
    return md.str();
  }
  try {
    const Catalog& catalog = defaultCatalog();
    std::vector<SizingPicture> pictures;
    std::string note;
    try {
      render::OffscreenContext context;
      render::Renderer renderer;
      pictures = writeSizingPictures(*sizing.run, catalog, dir.string(), renderer);
    } catch (const render::ContextError& e) {
      note = std::string("No pictures: ") + e.what() + "\n\n";
    }
    md << note << sizingMarkdown(*sizing.run, catalog, pictures);
  } catch (const std::exception& e) {
    md << "Not computed: " << e.what() << "\n";
  }
  return md.str();
}

}  // namespace rs::app::report
