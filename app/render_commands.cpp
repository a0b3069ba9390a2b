// `rstation render` and `rstation plot` (see render_commands.hpp).
#include "app/render_commands.hpp"

#include "engine/model/motion_io.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/dynamics.hpp"

#include "app/render_scene.hpp"
#include "app/scene_loading.hpp"
#include "app/text_format.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"
#include "render/camera.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>

namespace rs::app {

namespace {

using nlohmann::json;

/// A rendering failure that is not the input's fault (no GL context, a file not written).
class RenderFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs a command body, turning every failure into "rstation: error: …" and its exit status.
int guardedRendering(std::ostream& err, const std::function<int()>& body) {
  try {
    return body();
  } catch (const SceneError& e) {
    for (const Diagnostic& d : e.diagnostics()) err << "rstation: error: " << d.str() << "\n";
    return kBadInput;
  } catch (const render::ContextError& e) {
    err << "rstation: error: cannot render: " << e.what() << "\n";
    return kAnalysisFailed;
  } catch (const RenderFailure& e) {
    err << "rstation: error: " << e.what() << "\n";
    return kAnalysisFailed;
  } catch (const std::exception& e) {
    err << "rstation: error: " << e.what() << "\n";
    return kBadInput;
  }
}

std::vector<std::string> splitList(const std::vector<std::string>& items) {
  std::vector<std::string> out;
  for (const std::string& item : items) {
    std::stringstream in(item);
    std::string token;
    while (std::getline(in, token, ','))
      if (!token.empty()) out.push_back(token);
  }
  return out;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

render::Camera parseCamera(const std::string& text, const render::Scene& scene, float aspect) {
  if (auto preset = render::parseCameraPreset(text)) return render::fitCamera(*preset, render::scenePoints(scene), aspect);
  std::vector<double> v;
  try {
    v = parseNumbers(text, "--camera");
  } catch (const UsageError&) {
    throw UsageError("--camera expects iso, front, side, top or \"ex ey ez tx ty tz [ux uy uz]\", got '" + text + "'");
  }
  if (v.size() != 6 && v.size() != 9)
    throw UsageError("--camera expects 6 numbers (eye, target) or 9 (eye, target, up), got " + std::to_string(v.size()));
  auto f = [&](int i) { return static_cast<float>(v[i]); };
  const render::Vec3f eye{f(0), f(1), f(2)}, target{f(3), f(4), f(5)};
  if (render::length(eye - target) <= 0) throw UsageError("--camera: the eye and the target coincide");
  std::optional<render::Vec3f> up;
  if (v.size() == 9) up = render::Vec3f{f(6), f(7), f(8)};
  return render::lookAtCamera(eye, target, up);
}

/// Throws the SceneError of a CSV problem at FILE:LINE:COL.
[[noreturn]] void csvError(const std::string& path, int line, int column, const std::string& message) {
  Diagnostic d;
  d.mark.file = path;
  d.mark.line = line;
  d.mark.column = column;
  d.message = message;
  throw SceneError(std::vector<Diagnostic>{d});
}

}  // namespace

void parseSize(const std::string& text, const std::string& option, int& width, int& height) {
  const auto x = text.find_first_of("xX");
  bool ok = x != std::string::npos && x > 0 && x + 1 < text.size();
  if (ok) {
    try {
      size_t used_w = 0, used_h = 0;
      width = std::stoi(text.substr(0, x), &used_w);
      height = std::stoi(text.substr(x + 1), &used_h);
      ok = used_w == x && used_h == text.size() - x - 1;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok || width < 1 || height < 1 || width > 8192 || height > 8192)
    throw UsageError(option + " expects WIDTHxHEIGHT (1 to 8192 pixels each), got '" + text + "'");
}

int CsvTable::find(const std::string& name) const {
  // "tau_J1" or "tau_J1 [N·m]" (spaces before the bracket optional): the name, and the unit
  // when one is given.
  std::string bare = trim(name), unit;
  const auto open = bare.rfind('[');
  if (open != std::string::npos && !bare.empty() && bare.back() == ']') {
    unit = trim(bare.substr(open + 1, bare.size() - open - 2));
    bare = trim(bare.substr(0, open));
  }
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name || (names[i] == bare && (unit.empty() || units[i] == unit))) return static_cast<int>(i);
  return -1;
}

CsvTable readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) csvError(path, 0, 0, "cannot open CSV file '" + path + "'");
  CsvTable t;
  t.path = path;
  std::string line;
  int line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    // Cells with their 1-based starting columns, for the error marks.
    std::vector<std::pair<std::string, int>> cells;
    std::size_t start = 0;
    while (true) {
      const auto comma = line.find(',', start);
      cells.emplace_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start),
                         static_cast<int>(start) + 1);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (!header) {
      for (auto& [cell, col] : cells) {
        std::string name = trim(cell), unit;
        if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
        const auto open = name.rfind('[');
        if (open != std::string::npos && name.back() == ']') {
          unit = trim(name.substr(open + 1, name.size() - open - 2));
          name = trim(name.substr(0, open));
        }
        if (name.empty()) csvError(path, line_no, col, "a column has no name in the header");
        t.names.push_back(name);
        t.units.push_back(unit);
      }
      t.columns.resize(t.names.size());
      header = true;
      continue;
    }
    if (cells.size() != t.names.size())
      csvError(path, line_no, 1,
               "row has " + std::to_string(cells.size()) + " cells; the header has " + std::to_string(t.names.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string cell = trim(cells[c].first);
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!cell.empty() && cell != "nan" && cell != "NaN") {
        try {
          size_t used = 0;
          v = std::stod(cell, &used);
          if (used != cell.size()) throw std::invalid_argument(cell);
        } catch (const std::exception&) {
          csvError(path, line_no, cells[c].second, "'" + cell + "' in column '" + t.names[c] + "' is not a number");
        }
      }
      t.columns[c].push_back(v);
    }
  }
  if (!header) csvError(path, line_no, 0, "the CSV file has no header row");
  return t;
}

int runRender(const RenderCommandOptions& o, std::ostream& out, std::ostream& err) {
  return guardedRendering(err, [&] {
    if (o.output.empty()) throw UsageError("render needs -o OUT.png");
    int width = 0, height = 0;
    parseSize(o.size, "--size", width, height);
    RenderSceneOptions so;
    for (const std::string& s : splitList(o.show)) {
      if (s == "frames") so.show_frames = true;
      else if (s == "ports") so.show_ports = true;
      else if (s == "labels") so.show_labels = true;
      else if (s == "legend") so.legend = true;
      else throw UsageError("--show: unknown item '" + s + "' (one of frames, ports, labels, legend)");
    }
    if (o.color_by == "module") so.color_by = ColorBy::Module;
    else if (o.color_by == "level") so.color_by = ColorBy::Level;
    else throw UsageError("--color-by expects module or level, got '" + o.color_by + "'");
    so.highlight = splitList(o.highlight);
    so.stand_in = o.stand_in;
    so.grid = !o.no_grid;
    so.xray_low = !o.opaque;

    LevelOverrides levels;
    if (!o.level.empty()) {
      const auto l = parseLevel(o.level);
      if (!l) throw UsageError("--level: unknown level '" + o.level + "' (one of kinematic, high, intermediate, low)");
      levels = uniformLevel(flatten(loadScene(o.scene)), *l);
    }
    for (const auto& [path, l] : parseLevelSets(o.sets)) levels[path] = l;
    // With --stand-in a missing mesh file is a warning, and the link is drawn procedurally.
    LoadOptions load;
    load.missing_mesh_is_warning = o.stand_in;
    const LoadedScene s = loadCompiled(o.scene, levels, load);
    printWarnings(s.graph.warnings, err);
    const Model& m = s.model;
    Data data(m);
    // Every configuration first, so a bad one fails before anything is drawn.
    std::vector<VecX> poses;
    if (!o.motion.empty()) {
      if (!o.q.empty()) throw UsageError("render takes --q or --motion, not both");
      // Poses along the motion, every coordinate solved through the constraints.
      const Motion motion = loadSceneMotion(s.scene, o.motion);
      const int n = o.frames > 0 ? o.frames : std::max(2, static_cast<int>(std::ceil(30 * motion.duration())) + 1);
      std::vector<double> times(n);
      for (int k = 0; k < n; ++k) times[k] = motion.start_time() + motion.duration() * k / std::max(1, n - 1);
      poses = inverseDynamicsAt(m, motion, times).q_all;
    } else {
      std::stringstream in(o.q);
      std::string one;
      while (std::getline(in, one, ';')) poses.push_back(parseConfiguration(m, data, one, o.deg));
      if (poses.empty()) poses.push_back(parseConfiguration(m, data, "", o.deg));
    }
    if (o.motion.empty() && o.frames > 0) throw UsageError("--frames goes with --motion");
    render::MeshCache meshes;
    std::vector<Diagnostic> warnings;
    const RenderSceneBuilder builder(s.graph, m, so, meshes, warnings);
    printWarnings(warnings, err);

    // The camera is fitted once, to every pose together, so a sequence neither zooms nor
    // loses the robot out of the frame.
    render::Scene all_poses;
    for (const VecX& q : poses) {
      forwardKinematics(m, data, q);
      render::Scene one = builder.build(data);
      all_poses.bodies.insert(all_poses.bodies.end(), one.bodies.begin(), one.bodies.end());
      all_poses.triads.insert(all_poses.triads.end(), one.triads.begin(), one.triads.end());
    }
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const render::Camera camera = parseCamera(o.camera, all_poses, aspect);

    std::unique_ptr<render::OffscreenContext> context = std::make_unique<render::OffscreenContext>();
    render::Renderer renderer;
    render::RenderOptions ro;
    ro.width = width;
    ro.height = height;
    ro.samples = o.samples;
    std::vector<std::string> written;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      forwardKinematics(m, data, poses[i]);
      const render::Image img = renderer.render(builder.build(data), camera, ro);
      const std::string path = poses.size() == 1 ? o.output : render::numberedPath(o.output, static_cast<int>(i));
      try {
        render::writePng(img, path);
      } catch (const std::exception& e) {
        throw RenderFailure(e.what());
      }
      written.push_back(path);
    }
    if (o.json) {
      out << json{{"scene", o.scene}, {"width", width}, {"height", height}, {"files", written}}.dump(2) << "\n";
    } else {
      for (const std::string& w : written) out << "wrote " << w << " (" << width << "x" << height << ")\n";
    }
    return kDone;
  });
}

int runPlot(const PlotCommandOptions& o, std::ostream& out, std::ostream& err) {
  return guardedRendering(err, [&] {
    if (o.output.empty()) throw UsageError("plot needs -o OUT.png");
    if (o.y.empty()) throw UsageError("plot needs --y COL[,COL...]");
    int width = 0, height = 0;
    parseSize(o.size, "--size", width, height);
    const CsvTable t = readCsv(o.csv);
    auto column = [&](const std::string& name) {
      const int c = t.find(name);
      if (c < 0) {
        const std::string hint = didYouMean(name, t.names);
        std::string all;
        for (const std::string& n : t.names) all += (all.empty() ? "" : ", ") + n;
        throw UsageError("no column '" + name + "' in " + t.path + (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                         "; columns: " + all);
      }
      return c;
    };
    const int xc = column(o.x);
    render::Plot plot;
    plot.title = o.title;
    for (const std::string* list : {&o.y, &o.y2}) {
      const std::vector<std::string> names = splitList({*list});
      if (names.empty()) continue;
      render::Panel panel;
      panel.x = {t.names[xc], t.units[xc], {}, {}};
      std::string unit = "";
      bool same_unit = true;
      std::string label;
      for (std::size_t i = 0; i < names.size(); ++i) {
        const int c = column(names[i]);
        panel.series.push_back({t.names[c], t.columns[xc], t.columns[c], {}});
        if (i == 0) unit = t.units[c];
        same_unit = same_unit && t.units[c] == unit;
        label += (i ? ", " : "") + t.names[c];
      }
      // The y axis names its curves when they are few, and their unit when they share one.
      panel.y = {names.size() <= 3 ? label : std::string("value"), same_unit ? unit : "", {}, {}};
      panel.legend = true;
      plot.panels.push_back(std::move(panel));
    }
    std::unique_ptr<render::OffscreenContext> context = std::make_unique<render::OffscreenContext>();
    render::Renderer renderer;
    const render::Image img = renderer.renderPlot(plot, {width, height, 0});
    try {
      render::writePng(img, o.output);
    } catch (const std::exception& e) {
      throw RenderFailure(e.what());
    }
    if (o.json)
      out << json{{"csv", o.csv}, {"width", width}, {"height", height}, {"files", {o.output}}}.dump(2) << "\n";
    else
      out << "wrote " << o.output << " (" << width << "x" << height << ")\n";
    return kDone;
  });
}

}  // namespace rs::app
