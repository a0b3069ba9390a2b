// `rstation simulate` and `rstation modes`: the elastic plant of a scene's drives, simulated along
// a motion under joint-space control, or linearised at a pose.
#include "app/simulate_command.hpp"

#include "app/atomic_file.hpp"
#include "app/dynamics_command.hpp"
#include "app/frequency_map_picture.hpp"
#include "app/limit_checks.hpp"
#include "app/render_scene.hpp"
#include "app/scene_loading.hpp"
#include "app/text_format.hpp"
#include "engine/design/catalog.hpp"
#include "engine/design/elastic_drives.hpp"
#include "engine/model/motion_io.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/dynamics.hpp"
#include "engine/solve/frequency_map.hpp"
#include "engine/solve/modes.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/simulate.hpp"
#include "render/camera.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

namespace rs::app {

namespace {

using nlohmann::json;

/// The scene at its levels, compiled, and its drives made elastic.
struct ElasticScene {
  Scene scene;
  FlatGraph graph;
  Model model;
  ElasticDrives elastic;
};

/// Every module at --level (when given), then --set; a level that is none of the four is a usage error.
LevelOverrides levelsOf(const Scene& scene, const std::string& level, const std::vector<std::string>& sets,
                        const char* option = "--level") {
  LevelOverrides levels;
  if (!level.empty()) {
    const auto l = parseLevel(level);
    if (!l) throw UsageError(std::string(option) + ": unknown level '" + level + "' (one of kinematic, high, intermediate, low)");
    levels = uniformLevel(flatten(scene), *l);
  }
  for (const auto& [path, l] : parseLevelSets(sets)) levels[path] = l;
  return levels;
}

ElasticScene loadElastic(const std::string& path, const std::string& level, const std::vector<std::string>& sets,
                         bool rigid, bool elastic_high, std::ostream& err) {
  ElasticScene s;
  s.scene = loadScene(path);
  s.graph = flatten(s.scene, levelsOf(s.scene, level, sets));
  s.model = compile(s.graph);
  printWarnings(s.graph.warnings, err);
  for (int m = 0; m < static_cast<int>(s.model.module_level.size()); ++m)
    if (s.model.module_level[m] == Level::Kinematic)
      throw UsageError("module '" + (s.model.module_path[m].empty() ? s.scene.top.name : s.model.module_path[m]) +
                       "' is at the kinematic level, which has no dynamics to simulate");
  if (!rigid) {
    ElasticDriveOptions o;
    o.elastic_high = elastic_high;
    s.elastic = elasticDrives(s.scene, s.model, defaultCatalog(), o);
  }
  return s;
}

/// "base=intermediate wrist=low": the level of every module.
json levelsJson(const ElasticScene& s) {
  json levels = json::object();
  for (const FlatModule& m : s.graph.modules) levels[m.path.empty() ? s.scene.top.name : m.path] = toString(m.level);
  return levels;
}

std::string levelsLine(const ElasticScene& s) {
  std::string line = "levels:";
  const json levels = levelsJson(s);
  for (const auto& [name, level] : levels.items()) line += " " + name + "=" + level.get<std::string>();
  return line;
}

/// What is elastic, one line per axis.
json elasticJson(const ElasticScene& s) {
  json axes = json::array();
  for (const ElasticAxis& a : s.elastic.axes) {
    json j = {{"joint", a.joint},          {"reducer", a.reducer},  {"level", toString(a.level)},
              {"k1", a.stiffness.k1},      {"k2", a.stiffness.k2},  {"k3", a.stiffness.k3},
              {"t1", a.stiffness.t1},      {"t2", a.stiffness.t2},  {"damping", a.damping},
              {"link_inertia", a.link_inertia}};
    if (!a.meshes.empty()) j["meshes"] = a.meshes, j["mesh_stiffness"] = a.mesh_scale;
    axes.push_back(j);
  }
  return axes;
}

void printElastic(const ElasticScene& s, std::ostream& out) {
  if (s.elastic.axes.empty()) {
    out << "plant: rigid (no elastic transmission at the levels in force)\n";
  } else {
    out << "plant: " << s.elastic.spec.joints.size() << " elastic joints, " << s.elastic.spec.meshes.size()
        << " elastic meshes (reducer stiffness from the catalogue; damping ratio 0.05 assumed)\n";
    std::vector<std::vector<std::string>> rows{{"axis", "level", "reducer", "K1 [N·m/rad]", "c [N·m·s/rad]", "elastic meshes"}};
    for (const ElasticAxis& a : s.elastic.axes) {
      std::string meshes;
      for (const std::string& m : a.meshes) meshes += (meshes.empty() ? "" : ", ") + m;
      rows.push_back({a.joint, toString(a.level), a.reducer, number(a.stiffness.k1, 4), number(a.damping, 4),
                      meshes.empty() ? "-" : meshes + " (K " + number(a.mesh_scale, 4) + ")"});
    }
    out << table(rows);
  }
  for (const std::string& n : s.elastic.notes) out << "note: " << n << "\n";
}

/// As the workspace's default frame: on the main link with the most joints between it and the
/// ground, the frame farthest from the link's origin (a tool port).
int defaultToolFrame(const Model& m) {
  int best = -1, best_depth = 0;
  for (int k = 1; k < m.nlinks; ++k) {
    if (m.link_role[k] != Role::Main) continue;
    int depth = 0;
    for (int j = k; j > 0; j = m.link_parent[j]) depth += m.link_q[j] >= 0 ? 1 : 0;
    if (depth >= best_depth && depth > 0) best = k, best_depth = depth;
  }
  if (best < 0) return -1;
  int frame = -1;
  double farthest = -1.0;
  for (size_t f = 0; f < m.frame_name.size(); ++f)
    if (m.frame_link[f] == best && m.frame_pose[f].p.norm() > farthest + 1e-12)
      farthest = m.frame_pose[f].p.norm(), frame = static_cast<int>(f);
  return frame;
}

/// Torque limit of each actuator (model.independent order): the drive's catalogue motor, its peak
/// torque × the drive's ratio at the joint (the motor's own peak at the low level, where the
/// rotor is the actuator), else the joint's effort limit, else none (∞).
VecX torqueLimits(const ElasticScene& s, std::vector<std::string>& source) {
  const Model& m = s.model;
  const int na = static_cast<int>(m.independent.size());
  VecX limit = VecX::Constant(na, std::numeric_limits<double>::infinity());
  source.assign(na, "none");
  const std::vector<MotorOnJoint> motors = driveMotorLimits(s.scene, m);
  for (int r = 0; r < na; ++r) {
    const int i = m.independent[r];
    for (const MotorOnJoint& mo : motors)
      if (mo.joint == m.q_name[i] && mo.peak_torque > 0.0) {
        limit[r] = mo.peak_torque * mo.ratio;  // τ_joint = N τ_motor
        source[r] = mo.motor;
      }
    if (!std::isfinite(limit[r]) && m.q_effort.size() == m.nq && m.q_effort[i] > 0.0 && std::isfinite(m.q_effort[i])) {
      limit[r] = m.q_effort[i];
      source[r] = "effort limit";
    }
  }
  return limit;
}

/// The simulation's samples as CSV, every header "NAME [UNIT]".
std::string simulationCsv(const SimulationRun& run, const Model& model) {
  std::ostringstream s;
  s.precision(12);
  s << "t [s]";
  for (const std::string& j : run.joints) {
    const CoordinateUnits u = coordinateUnits(model, j);
    s << ",q_" << j << " [" << u.position << "],q_ref_" << j << " [" << u.position << "]";
  }
  for (const std::string& a : run.actuators) {
    const CoordinateUnits u = coordinateUnits(model, a);
    s << ",motor_" << a << " [" << u.position << "],tau_" << a << " [" << u.effort << "]";
  }
  const bool tool = !run.tool_error.empty();
  if (tool) s << ",tool_error [mm],tool_angle_error [mrad],tool_x [m],tool_y [m],tool_z [m]";
  s << "\n";
  for (size_t k = 0; k < run.t.size(); ++k) {
    s << run.t[k];
    for (size_t j = 0; j < run.joints.size(); ++j) s << "," << run.q[k][j] << "," << run.q_ref[k][j];
    for (size_t a = 0; a < run.actuators.size(); ++a) s << "," << run.motor[k][a] << "," << run.tau[k][a];
    if (tool)
      s << "," << run.tool_error[k] * 1e3 << "," << run.tool_angle_error[k] * 1e3 << "," << run.tool_position[k].x()
        << "," << run.tool_position[k].y() << "," << run.tool_position[k].z();
    s << "\n";
  }
  return s.str();
}


/// The mode shapes as exaggerated deformed poses, one picture per mode (at most six, three to a
/// row) in one PNG: the pose at rest as a grey ghost, the deformed pose in the modules' colours,
/// y = y0 + a φ with a such that the largest main-joint excursion is 0.15 rad (or the largest free
/// coordinate's, for a mode that moves no main joint), the loops closed at it.
void drawModes(const ElasticScene& s, Plant& plant, const ModalAnalysis& modes, const std::vector<VecX>& main_shape,
               const VecX& q0, int width, int height, const std::string& path) {
  const int n = std::min<int>(6, static_cast<int>(modes.modes.size()));
  if (n == 0) return;
  const Model& m = s.model;
  RenderSceneOptions so;
  so.grid = true;
  so.legend = true;  // the modules' colours, for the deformed pose
  render::MeshCache meshes;
  std::vector<Diagnostic> warnings;
  const RenderSceneBuilder builder(s.graph, m, so, meshes, warnings);
  Data data(m);
  const VecX y0 = plant.stateOf(q0), zero = VecX::Zero(plant.ny());
  forwardKinematics(m, data, q0);
  render::Scene rest = builder.build(data);
  const render::Color ghost{0.55f, 0.57f, 0.6f, 0.25f};
  for (render::Body& b : rest.bodies) b.color = ghost;
  std::vector<render::Scene> tiles;
  std::vector<render::Vec3f> points = render::scenePoints(rest);
  for (int k = 0; k < n; ++k) {
    const Mode& mode = modes.modes[k];
    const double peak = main_shape[k].size() > 0 ? main_shape[k].cwiseAbs().maxCoeff() : 0.0;
    // main_shape is normalised to 1 at its largest joint; φ relates to it through the largest
    // entry of Γ̃ φ before normalising, so scale φ until the largest joint moves 0.15 rad.
    VecX y = y0, q = q0, qd = VecX::Zero(m.nq);
    double a = 0.15;
    if (peak > 1e-9) {
      // one probe step gives the joints' excursion per unit a
      VecX probe = y0;
      for (size_t f = 0; f < modes.free.size(); ++f) probe[modes.free[f]] += 1e-4 * mode.shape[f];
      plant.coordinates(probe, zero, q, qd);
      double moved = 0.0;
      for (int i = 0; i < m.nq; ++i)
        if (m.q_role[i] == Role::Main) moved = std::max(moved, std::abs(q[i] - q0[i]));
      a = moved > 0.0 ? 0.15 * 1e-4 / moved : 0.15;
      q = q0;
    }
    for (size_t f = 0; f < modes.free.size(); ++f) y[modes.free[f]] += a * mode.shape[f];
    plant.coordinates(y, zero, q, qd);
    forwardKinematics(m, data, q);
    render::Scene tile = builder.build(data);
    const std::vector<render::Vec3f> p = render::scenePoints(tile);
    points.insert(points.end(), p.begin(), p.end());
    tile.bodies.insert(tile.bodies.end(), rest.bodies.begin(), rest.bodies.end());
    tile.legend_title = "Mode " + std::to_string(k + 1) + ": " + number(mode.frequency, 4) + " Hz, zeta " +
                        number(mode.damping_ratio, 2) + "; deformed, largest joint 0.15 rad";
    tile.legend.insert(tile.legend.begin(), render::LegendEntry{ghost, "at rest"});
    tiles.push_back(std::move(tile));
  }
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const render::Camera camera = render::fitCamera(render::CameraPreset::Iso, points, aspect);
  render::OffscreenContext context;
  render::Renderer renderer;
  render::RenderOptions ro;
  ro.width = width;
  ro.height = height;
  const int columns = std::min(n, 3), rows = (n + columns - 1) / columns;
  render::Image sheet = render::Image::filled(columns * width, rows * height, 255, 255, 255);
  for (int k = 0; k < n; ++k) {
    const render::Image img = renderer.render(tiles[k], camera, ro);
    const int x0 = (k % columns) * width, y0p = (k / columns) * height;
    for (int y = 0; y < height; ++y)
      std::copy(img.rgba.begin() + 4 * static_cast<size_t>(y) * width, img.rgba.begin() + 4 * static_cast<size_t>(y + 1) * width,
                sheet.at(x0, y0p + y));
  }
  render::writePng(sheet, path);
}

/// --size: WIDTHxHEIGHT, at least 64x64.
void parseModesSize(const std::string& text, int& width, int& height) {
  char x = 0;
  std::istringstream size(text);
  if (!(size >> width >> x >> height) || x != 'x' || width < 64 || height < 64)
    throw UsageError("--size: expected WIDTHxHEIGHT of at least 64x64, got '" + text + "'");
}

/// --payload: one of the scene's payloads by name; "" or "none": nothing (−1).
int payloadIndex(const Model& m, const std::string& name) {
  if (name.empty() || name == "none") return -1;
  if (const int p = m.findPayload(name); p >= 0) return p;
  std::vector<std::string> names;
  for (const PayloadBody& p : m.payloads) names.push_back(p.name);
  const std::string hint = didYouMean(name, names);
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw UsageError("--payload: the scene has no payload '" + name + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                   (names.empty() ? "; it lists none (`payloads:`)" : "; it has " + list));
}

/// A --map-joints name: a coordinate's full name, or its last part when no other ends so.
int mapJoint(const Model& m, const std::string& name) {
  if (const int i = m.findCoordinate(name); i >= 0) return i;
  int found = -1, matches = 0;
  for (int i = 0; i < m.nq; ++i) {
    const std::string& full = m.q_name[i];
    if (full.size() > name.size() && full.compare(full.size() - name.size(), name.size(), name) == 0 &&
        full[full.size() - name.size() - 1] == '/')
      found = i, ++matches;
  }
  if (matches == 1) return found;
  std::vector<std::string> candidates = m.q_name;
  for (const std::string& n : m.q_name) candidates.push_back(n.substr(n.rfind('/') + 1));
  const std::string hint = didYouMean(name, candidates);
  std::string driven;
  for (int i = 0; i < m.nq; ++i)
    if (m.q_role[i] == Role::Main && (m.q_actuation[i] == Actuation::Direct || m.q_actuation[i] == Actuation::Transmission))
      driven += (driven.empty() ? "" : ", ") + m.q_name[i];
  throw UsageError("--map-joints: " + std::string(matches > 1 ? "'" + name + "' names several coordinates; give the full name"
                                                              : "no joint '" + name + "' at the levels in force") +
                   (hint.empty() || matches > 1 ? "" : " (did you mean '" + hint + "'?)") + "; the driven main joints are " + driven);
}

/// "intermediate level", or "mixed levels" when the modules' differ.
std::string levelWords(const ElasticScene& s) {
  std::string level;
  for (const FlatModule& m : s.graph.modules) {
    if (!level.empty() && level != toString(m.level)) return "mixed levels";
    level = toString(m.level);
  }
  return level + " level";
}

/// `modes --map`: the first natural frequency over a grid of poses (engine/solve/frequency_map.hpp).
ExitStatus runFrequencyMap(const ModesOptions& o, const ElasticScene& s, const VecX& q, const std::string& pose, int payload,
                    std::ostream& out, std::ostream& err) {
  const Model& m = s.model;
  FrequencyMapOptions mo;
  if (o.map_grid < 2 || o.map_grid > 200) throw UsageError("--map-grid: 2 to 200 poses per joint, got " + std::to_string(o.map_grid));
  mo.grid = o.map_grid;
  mo.payload = payload;
  mo.pose = q;
  mo.threads = 0;
  if (!o.map_joints.empty()) {
    std::string text = o.map_joints;
    std::replace(text.begin(), text.end(), ',', ' ');
    std::istringstream in(text);
    for (std::string name; in >> name;) mo.joints.push_back(mapJoint(m, name));
    if (mo.joints.size() != 2)
      throw UsageError("--map-joints: two joints, as J1,J2; got '" + o.map_joints + "'");
  }
  int width = 0, height = 0;
  if (!o.output.empty()) parseModesSize(o.size.empty() ? "1200x900" : o.size, width, height);
  FrequencyMap map;
  try {
    map = frequencyMap(m, s.elastic.spec, mo);
  } catch (const std::invalid_argument& e) {
    std::string what = e.what();
    if (what.rfind("frequency map: ", 0) == 0) what = what.substr(15);
    const bool joints = what.find("is not a driven main joint") != std::string::npos || what.find("stepped twice") != std::string::npos;
    throw UsageError((joints ? "--map-joints: " : "--map: ") + what);
  }
  if (!o.output.empty()) {
    render::OffscreenContext context;
    render::Renderer renderer;
    std::vector<Diagnostic> warnings;
    const std::string title = "First natural frequency, motors held: " + s.scene.top.name + ", " + levelWords(s) +
                              (payload >= 0 ? ", carrying " + o.payload : "");
    const render::Image img = frequencyMapImage(s.graph, m, map, renderer, width, height, title, warnings);
    printWarnings(warnings, err);
    render::writePng(img, o.output);
  }
  auto coordinate = [&](const FrequencyMapPose& p) {
    return p.dominant >= 0 && p.dominant < static_cast<int>(map.coordinates.size()) ? map.coordinates[p.dominant] : std::string();
  };
  auto joint = [&](const FrequencyMapPose& p) { return p.joint >= 0 ? m.q_name[p.joint] : std::string("-"); };
  if (o.json) {
    json poses = json::array();
    for (int p = 0; p < static_cast<int>(map.poses.size()); ++p) {
      const FrequencyMapPose& x = map.poses[p];
      json j = {{"q", {x.q[0], x.q[1]}}, {"valid", x.valid}};
      if (x.valid) {
        j["f1"] = x.frequency;
        j["damping_ratio"] = x.damping_ratio;
        j["dominant"] = coordinate(x);
        j["mode_of"] = joint(x);
        j["point"] = {x.point.x(), x.point.y(), x.point.z()};
        j["r"] = x.radial;
        j["z"] = x.height;
      }
      poses.push_back(j);
    }
    auto extreme = [&](int p) {
      const FrequencyMapPose& x = map.poses[p];
      return json{{"pose", p},
                  {"q", {x.q[0], x.q[1]}},
                  {"f1", x.frequency},
                  {"dominant", coordinate(x)},
                  {"mode_of", joint(x)},
                  {"point", {x.point.x(), x.point.y(), x.point.z()}},
                  {"r", x.radial},
                  {"z", x.height}};
    };
    json j = {{"scene", o.scene},
              {"levels", levelsJson(s)},
              {"pose", pose},
              {"elastic", elasticJson(s)},
              {"notes", s.elastic.notes},
              {"map",
               {{"joints", {map.joint_names[0], map.joint_names[1]}},
                {"grid", map.grid},
                {"values", {map.values[0], map.values[1]}},
                {"frame", map.frame},
                {"payload", payload >= 0 ? json(o.payload) : json(nullptr)},
                {"free_coordinates", map.coordinates},
                {"section",
                 {{"axis_point", {map.axis_point.x(), map.axis_point.y(), map.axis_point.z()}},
                  {"axis", {map.axis.x(), map.axis.y(), map.axis.z()}},
                  {"radial_direction", {map.radial_direction.x(), map.radial_direction.y(), map.radial_direction.z()}}}},
                {"poses", poses},
                {"mapped", map.valid},
                {"skipped", {{"loops_open", map.open_loops}, {"past_limits", map.outside_limits}, {"failed", map.failed}}},
                {"lowest", extreme(map.lowest)},
                {"highest", extreme(map.highest)},
                {"threads", map.threads},
                {"seconds", map.seconds}}}};
    if (!o.output.empty()) j["files"] = {o.output};
    out << j.dump(2) << "\n";
    return kDone;
  }
  out << levelsLine(s) << "\n";
  printElastic(s, out);
  auto range = [&](int c) {
    return jointValueText(m, map.joints[c], map.values[c].front()) + " to " + jointValueText(m, map.joints[c], map.values[c].back());
  };
  out << "frequency map: " << map.joint_names[0] << " (" << range(0) << ") × " << map.joint_names[1] << " (" << range(1)
      << "), " << map.grid << " × " << map.grid << " poses; the other joints at " << pose << "; motors held by the holding torques\n";
  out << "point: " << map.frame << ", in the section through the base axis (r radial, z up)\n";
  out << map.valid << " of " << map.poses.size() << " poses mapped";
  if (map.open_loops + map.outside_limits + map.failed > 0)
    out << "; skipped: " << map.open_loops << " with the loops open, " << map.outside_limits << " past a limit, " << map.failed
        << " failed" << (map.failure.empty() ? "" : " (" + map.failure + ")");
  out << "; " << number(map.seconds, 3) << " s on " << map.threads << " thread" << (map.threads == 1 ? "" : "s") << "\n\n";
  std::vector<std::vector<std::string>> rows{{"", "f1 [Hz]", "ζ", "mode of (main joint)", map.joint_names[0],
                                              map.joint_names[1], "r [m]", "z [m]", "point x y z [m]"}};
  for (const auto& [what, p] : {std::pair<const char*, int>{"lowest (softest)", map.lowest}, {"highest", map.highest}}) {
    const FrequencyMapPose& x = map.poses[p];
    rows.push_back({what, number(x.frequency, 5), number(x.damping_ratio, 3), joint(x), jointValueText(m, map.joints[0], x.q[0]),
                    jointValueText(m, map.joints[1], x.q[1]), number(x.radial, 4), number(x.height, 4),
                    number(x.point.x(), 4) + " " + number(x.point.y(), 4) + " " + number(x.point.z(), 4)});
  }
  out << table(rows);
  if (!o.output.empty()) out << "wrote " << o.output << " (" << width << "x" << height << ")\n";
  return kDone;
}

}  // namespace

int runSimulate(const SimulateOptions& o, std::ostream& out, std::ostream& err) {
  return runReportingErrors(err, [&] {
    if (o.motion.empty()) throw UsageError("simulate needs --motion NAME");
    if (o.controller != "pd" && o.controller != "computed-torque")
      throw UsageError("--controller: '" + o.controller + "' is none of pd, computed-torque");
    if (!(o.rate > 0.0)) throw UsageError("--rate must be positive");
    if (!(o.bandwidth > 0.0)) throw UsageError("--bandwidth must be positive");
    if (!(o.tolerance > 0.0)) throw UsageError("--tolerance must be positive");
    if (!o.ff_level.empty() && o.controller == "pd") throw UsageError("--ff-level: plain PD has no feed-forward");
    if (o.integrator != "rk4" && o.integrator != "bdf")
      throw UsageError("--integrator: '" + o.integrator + "' is none of rk4, bdf");
    if (o.rtol < 0.0 || o.atol < 0.0 || !std::isfinite(o.rtol) || !std::isfinite(o.atol))
      throw UsageError("--rtol and --atol must be positive");
    if ((o.rtol > 0.0 || o.atol > 0.0) && o.integrator != "bdf")
      throw UsageError("--rtol and --atol are the BDF integrator's tolerances: add --integrator bdf");
    ElasticScene s = loadElastic(o.scene, o.level, o.sets, o.rigid, o.elastic_high, err);
    const Motion motion = loadSceneMotion(s.scene, o.motion);
    // The feed-forward's model: every module at --ff-level, else the plant's own.
    Model ff_model;
    if (!o.ff_level.empty()) {
      ff_model = compile(flatten(s.scene, levelsOf(s.scene, o.ff_level, {}, "--ff-level")));
    }
    SimulationOptions so;
    so.controller = o.controller == "pd" ? Controller::PD : Controller::ComputedTorque;
    so.rate = o.rate;
    so.bandwidth = o.bandwidth;
    so.settle_tolerance = o.tolerance * 1e-3;
    so.integrator = o.integrator == "bdf" ? Integrator::BDF : Integrator::RK4;
    if (o.rtol > 0.0) so.rtol = o.rtol;
    if (o.atol > 0.0) so.atol = o.atol;
    if (o.duration > 0.0) {
      if (o.duration < motion.duration())
        throw UsageError("--duration " + number(o.duration) + " s is shorter than the motion (" +
                         number(motion.duration()) + " s)");
      so.settle = o.duration - motion.duration();
    }
    std::vector<std::string> limit_source;
    so.torque_limit = torqueLimits(s, limit_source);
    so.tool_frame = o.frame.empty() ? defaultToolFrame(s.model) : [&] {
      LoadedScene ls{s.scene, s.graph, s.model};
      return resolveFrame(ls, o.frame);
    }();
    Plant plant(s.model, s.elastic.spec);
    const SimulationRun run = simulate(s.model, plant, o.ff_level.empty() ? s.model : ff_model, motion, so);
    if (!o.csv.empty()) writeFileAtomically(o.csv, simulationCsv(run, s.model));

    const double simulated = run.t.empty() ? 0.0 : run.t.back() - run.t.front();
    const long periods = std::max<long>(0, static_cast<long>(run.t.size()) - 1);
    const double realtime = run.seconds > 0.0 ? simulated / run.seconds : 0.0;
    const std::string tool_name = so.tool_frame >= 0 ? s.model.frame_name[so.tool_frame] : "";
    std::vector<double> peak_tau(run.actuators.size(), 0.0);
    for (const VecX& tau : run.tau)
      for (size_t a = 0; a < peak_tau.size(); ++a) peak_tau[a] = std::max(peak_tau[a], std::abs(tau[a]));
    const std::string ff = o.controller == "pd" ? "none"
                           : o.ff_level.empty() ? "inverse dynamics at the plant's levels"
                                                : "inverse dynamics at the " + o.ff_level + " level";
    const bool bdf = so.integrator == Integrator::BDF;
    // Which integrator ran: RK4 at its fixed step, or BDF to its tolerances (Jacobians counted).
    json integrator_json = bdf ? json{{"method", "bdf"}, {"library", "SUNDIALS CVODE"}, {"rtol", so.rtol},
                                     {"atol", so.atol}, {"atol_rates", so.atol * so.rate}, {"jacobians", run.jacobians}}
                              : json{{"method", "rk4"}, {"steps_per_period", run.substeps}};
    if (o.json) {
      json joints = json::object(), actuators = json::object();
      for (size_t j = 0; j < run.joints.size(); ++j)
        joints[run.joints[j]] = {{"peak_error", run.peak_joint_error[j]},
                                 {"unit", coordinateUnits(s.model, run.joints[j]).position}};
      for (size_t a = 0; a < run.actuators.size(); ++a)
        actuators[run.actuators[a]] = {{"peak_torque", peak_tau[a]},
                                       {"limit", std::isfinite(so.torque_limit[a]) ? json(so.torque_limit[a]) : json(nullptr)},
                                       {"limit_from", limit_source[a]},
                                       {"unit", coordinateUnits(s.model, run.actuators[a]).effort}};
      json tool = nullptr;
      if (so.tool_frame >= 0)
        tool = {{"frame", tool_name},
                {"peak_position_error_mm", run.peak_tool_error * 1e3},
                {"peak_orientation_error_mrad", run.peak_tool_angle_error * 1e3},
                {"residual_vibration_mm", run.residual_vibration * 1e3},
                {"settling_time", run.settling_time < 0.0 ? json(nullptr) : json(run.settling_time)},
                {"settling_tolerance_mm", o.tolerance},
                {"final_error_mm", run.final_tool_error * 1e3}};
      out << json{{"scene", o.scene},
                  {"motion", o.motion},
                  {"levels", levelsJson(s)},
                  {"elastic", elasticJson(s)},
                  {"notes", s.elastic.notes},
                  {"controller", o.controller},
                  {"feed_forward", ff},
                  {"rate", o.rate},
                  {"bandwidth", o.bandwidth},
                  {"motion_duration", motion.duration()},
                  {"simulated", simulated},
                  {"tool", tool},
                  {"main_joints", joints},
                  {"actuators", actuators},
                  {"saturated_periods", run.saturated},
                  {"integrator", integrator_json},
                  {"steps", run.steps},
                  {"steps_per_period", run.substeps},
                  {"rhs_evaluations", run.rhs_evaluations},
                  {"control_periods", periods},
                  {"max_loop_residual", run.max_loop_residual},
                  {"seconds", run.seconds},
                  {"real_time_factor", realtime}}
                 .dump(2)
          << "\n";
      return kDone;
    }
    out << levelsLine(s) << "\n";
    printElastic(s, out);
    out << "controller: " << (o.controller == "pd" ? "PD" : "computed torque") << ", feed-forward " << ff << "; PD at "
        << number(o.bandwidth) << " Hz bandwidth, critically damped, " << number(o.rate) << " Hz zero-order hold; ";
    if (bdf)
      out << "BDF (SUNDIALS CVODE), rtol " << number(so.rtol) << ", atol " << number(so.atol) << " on positions and "
          << number(so.atol * so.rate) << " on rates, restarted every period\n";
    else
      out << "RK4, " << run.substeps << " steps a period\n";
    out << "motion " << o.motion << ": " << number(motion.duration()) << " s, simulated " << number(simulated) << " s\n\n";
    if (so.tool_frame >= 0) {
      out << "tool " << tool_name << ":\n";
      out << "  peak tracking error during the motion: " << number(run.peak_tool_error * 1e3, 4) << " mm, "
          << number(run.peak_tool_angle_error * 1e3, 4) << " mrad\n";
      out << "  residual vibration after the motion ends: " << number(run.residual_vibration * 1e3, 4) << " mm peak, ";
      if (run.settling_time < 0.0)
        out << "not settled to " << number(o.tolerance) << " mm within the " << number(so.settle) << " s simulated after\n";
      else
        out << "settles to " << number(o.tolerance) << " mm in " << number(run.settling_time, 4) << " s\n";
      out << "  error at the last sample: " << number(run.final_tool_error * 1e3, 4) << " mm\n\n";
    }
    std::vector<std::vector<std::string>> jrows{{"main joint", "peak tracking error"}};
    for (size_t j = 0; j < run.joints.size(); ++j) {
      const bool angular = std::string(coordinateUnits(s.model, run.joints[j]).position) == "rad";
      jrows.push_back({run.joints[j], number(run.peak_joint_error[j] * 1e3, 4) + (angular ? " mrad" : " mm")});
    }
    out << table(jrows) << "\n";
    std::vector<std::vector<std::string>> arows{{"actuator", "peak torque", "limit", "from"}};
    for (size_t a = 0; a < run.actuators.size(); ++a) {
      const char* unit = coordinateUnits(s.model, run.actuators[a]).effort;
      arows.push_back({run.actuators[a], number(peak_tau[a], 5) + " " + unit,
                       std::isfinite(so.torque_limit[a]) ? number(so.torque_limit[a], 5) + " " + unit : "-", limit_source[a]});
    }
    out << table(arows) << "\n";
    out << "saturated: " << run.saturated << " of " << periods << " control periods\n";
    out << (bdf ? "BDF: " : "RK4: ") << run.steps << " integration steps, " << run.rhs_evaluations
        << " right-hand-side evaluations";
    if (bdf) out << " (" << run.jacobians << " Jacobians)";
    out << " in " << number(run.seconds, 3) << " s: " << number(realtime, 3) << "× real time\n";
    if (!o.csv.empty()) out << "wrote " << o.csv << "\n";
    return kDone;
  }, kAnalysisFailed);
}

int runModes(const ModesOptions& o, std::ostream& out, std::ostream& err) {
  return runReportingErrors(err, [&] {
    if (!o.q.empty() && !o.motion.empty()) throw UsageError("modes takes --q or --motion, not both");
    ElasticScene s = loadElastic(o.scene, o.level, o.sets, false, o.elastic_high, err);
    Data data(s.model);
    VecX q;
    std::string pose = "the assembly pose (q_init)";
    if (!o.motion.empty()) {
      const Motion motion = loadSceneMotion(s.scene, o.motion);
      DynamicsSampler sampler(s.model, motion);
      sampler.sample(motion.start_time());
      q = sampler.q;
      pose = "the first pose of " + o.motion;
    } else {
      q = parseConfiguration(s.model, data, o.q, o.deg);
      if (!o.q.empty()) pose = "--q " + o.q;
    }
    const int payload = payloadIndex(s.model, o.payload);
    if (payload >= 0) pose += ", carrying " + o.payload;
    if (o.map) return runFrequencyMap(o, s, q, pose, payload, out, err);
    if (!o.map_joints.empty()) throw UsageError("--map-joints needs --map");
    Plant plant(s.model, s.elastic.spec);
    plant.dynamics.payload = payload;
    const VecX holding = holdingTorques(s.model, q, payload);
    const ModalAnalysis modes = modalAnalysis(plant, q, holding);
    // Each mode seen on the main joints: δq = Γ̃ φ (Γ̃ at the pose; θ of an elastic joint moves no
    // joint), largest 1, so a mode of the freed gear coordinates reads as the joints it moves.
    std::vector<int> main_q;
    for (int i = 0; i < s.model.nq; ++i)
      if (s.model.q_role[i] == Role::Main) main_q.push_back(i);
    std::vector<VecX> main_shape;
    {
      VecX qq = q, qd = VecX::Zero(s.model.nq), ydd(plant.ny());
      plant.accelerations(plant.stateOf(q), VecX::Zero(plant.ny()), holding, qq, qd, ydd);
      const MatX& G = plant.dynamics.gamma_full;
      for (const Mode& m : modes.modes) {
        VecX d = VecX::Zero(main_q.size());
        for (size_t r = 0; r < main_q.size(); ++r)
          for (size_t f = 0; f < modes.free.size(); ++f)
            if (modes.free[f] < plant.nu) d[r] += G(main_q[r], modes.free[f]) * m.shape[f];
        Eigen::Index at = 0;
        const double peak = d.size() > 0 ? d.cwiseAbs().maxCoeff(&at) : 0.0;
        main_shape.push_back(peak > 0.0 ? VecX(d / d[at]) : d);
      }
    }
    auto largest = [&](const VecX& shape) {
      std::vector<int> order(shape.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
      std::sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(shape[a]) > std::abs(shape[b]); });
      order.resize(std::min<size_t>(order.size(), static_cast<size_t>(std::max(o.shown, 1))));
      return order;
    };
    if (!o.output.empty() && !modes.modes.empty()) {
      int width = 0, height = 0;
      const std::string size = o.size.empty() ? "640x480" : o.size;
      parseModesSize(size, width, height);
      drawModes(s, plant, modes, main_shape, q, width, height, o.output);
    }
    if (o.json) {
      json list = json::array();
      for (size_t n = 0; n < modes.modes.size(); ++n) {
        const Mode& m = modes.modes[n];
        json shape = json::object(), joints = json::object();
        for (int i = 0; i < m.shape.size(); ++i) shape[modes.coordinates[i]] = m.shape[i];
        for (size_t r = 0; r < main_q.size(); ++r) joints[s.model.q_name[main_q[r]]] = main_shape[n][r];
        list.push_back({{"frequency", m.frequency}, {"damping_ratio", m.damping_ratio}, {"shape", shape},
                        {"main_joint_shape", joints}});
      }
      out << json{{"scene", o.scene},
                  {"levels", levelsJson(s)},
                  {"pose", pose},
                  {"elastic", elasticJson(s)},
                  {"notes", s.elastic.notes},
                  {"free_coordinates", modes.coordinates},
                  {"modes", list},
                  {"rigid", modes.modes.empty()}}
                 .dump(2)
          << "\n";
      return kDone;
    }
    out << levelsLine(s) << "\n";
    printElastic(s, out);
    out << "pose: " << pose << ", the motors held by the holding torques\n\n";
    if (modes.modes.empty()) {
      out << "the model is rigid with the motors held: it has no modes" << (o.output.empty() ? "" : " (nothing drawn)") << "\n";
      return kDone;
    }
    std::vector<std::vector<std::string>> rows{
        {"mode", "f [Hz]", "ζ", "main joints it moves (largest 1)", "free coordinates (largest 1)"}};
    for (size_t n = 0; n < modes.modes.size(); ++n) {
      const Mode& m = modes.modes[n];
      std::string coords, joints;
      for (int i : largest(m.shape)) coords += (coords.empty() ? "" : ", ") + modes.coordinates[i] + " " + number(m.shape[i], 3);
      for (int r : largest(main_shape[n]))
        if (std::abs(main_shape[n][r]) > 1e-3)
          joints += (joints.empty() ? "" : ", ") + s.model.q_name[main_q[r]] + " " + number(main_shape[n][r], 3);
      rows.push_back({std::to_string(n + 1), number(m.frequency, 5), number(m.damping_ratio, 3), joints.empty() ? "-" : joints, coords});
    }
    out << table(rows);
    if (!o.output.empty())
      out << "wrote " << o.output << " (the first " << std::min<size_t>(6, modes.modes.size()) << " mode shapes)\n";
    if (std::any_of(modes.modes.begin(), modes.modes.end(), [](const Mode& m) { return m.frequency < 0.0; }))
      out << "a negative frequency: the pose is unstable in that mode (gravity outweighs the stiffness)\n";
    return kDone;
  }, kAnalysisFailed);
}

}  // namespace rs::app
