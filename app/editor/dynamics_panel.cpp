// The editor's Analyse › Run dynamics and its torque plot (see dynamics_panel.hpp).
#include "app/editor/dynamics_panel.hpp"
#include "app/editor/imgui_helpers.hpp"

#include "app/editor/analysis_panel.hpp"
#include "app/editor/inspector_fields.hpp"
#include "app/render_scene.hpp"
#include "app/scene_loading.hpp"
#include "engine/model/motion_io.hpp"
#include "render/plot.hpp"
#include "render/renderer.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

namespace rs::app::editor {

namespace {


/// Runs inverse dynamics along the scene's first motion at its own levels and then with every
/// module at each dynamic level (high, intermediate, low). Runs on a worker thread: it touches
/// only its own copy of the scene.
DynamicsResult runDynamicsJob(const Scene& scene, int samples) {
  DynamicsResult r;
  const auto start = std::chrono::steady_clock::now();
  try {
    if (scene.motions.empty()) throw std::runtime_error("the scene names no motion (add `motions:` to run dynamics)");
    r.motion = scene.motions.front().name;
    const Motion motion = loadSceneMotion(scene, "");
    const FlatGraph own = flatten(scene);
    std::string levels;
    for (const FlatModule& m : own.modules)
      if (!m.path.empty()) levels += (levels.empty() ? "" : ", ") + m.path + " " + toString(m.level);
    r.labels.push_back("as set" + (levels.empty() ? std::string() : " (" + levels + ")"));
    r.levels.push_back(own.modules.front().level);
    r.as_set.push_back(true);
    r.models.push_back(std::make_shared<const Model>(compile(own)));
    r.runs.push_back(inverseDynamicsAlong(*r.models.back(), motion, samples));
    for (Level level : {Level::High, Level::Intermediate, Level::Low}) {
      const FlatGraph g = flatten(scene, uniformLevel(own, level));
      r.labels.push_back(std::string("all ") + toString(level));
      r.levels.push_back(level);
      r.as_set.push_back(false);
      r.models.push_back(std::make_shared<const Model>(compile(g)));
      r.runs.push_back(inverseDynamicsAlong(*r.models.back(), motion, samples));
    }
  } catch (const SceneError& e) {
    r.error = e.diagnostics().empty() ? e.what() : e.diagnostics().front().str();
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

/// The torque plot: a panel per main joint, a curve per level setting.
render::Plot torquePlot(const DynamicsResult& r) {
  render::Plot plot;
  plot.title = "Joint torques along '" + r.motion + "' per level";
  if (r.runs.empty()) return plot;
  for (std::size_t j = 0; j < r.runs.front().main_joints.size(); ++j) {
    const std::string& joint = r.runs.front().main_joints[j];
    render::Panel panel;
    panel.title = joint;
    panel.x = {"t", "s", {}, {}};
    panel.y = {"τ", "N·m", {}, {}};
    panel.legend = j == 0;
    for (std::size_t k = 0; k < r.runs.size(); ++k) {
      const DynamicsRun& run = r.runs[k];
      const auto it = std::find(run.main_joints.begin(), run.main_joints.end(), joint);
      if (it == run.main_joints.end()) continue;
      const auto c = static_cast<std::size_t>(it - run.main_joints.begin());
      render::Series s;
      s.name = r.labels[k];
      s.x = run.t;
      for (const VecX& tau : run.tau) s.y.push_back(tau[static_cast<Eigen::Index>(c)]);
      s.color = r.as_set[k] ? render::Color{0.1f, 0.1f, 0.1f, 1} : levelColor(r.levels[k]);
      panel.series.push_back(std::move(s));
    }
    // The joint's effort limit as a band edge at ±limit, drawn when the torque comes within half
    // of it (a far limit would flatten the curves); a run beyond it crosses the line.
    const Model& model = *r.models.front();
    const int q = model.findCoordinate(joint);
    double peak = 0.0;
    for (const render::Series& s : panel.series)
      for (double y : s.y) peak = std::max(peak, std::abs(y));
    if (q >= 0 && std::isfinite(model.q_effort(q)) && model.q_effort(q) > 0.0 && peak >= 0.5 * model.q_effort(q) &&
        !panel.series.empty()) {
      const double limit = model.q_effort(q);
      const std::vector<double>& t = panel.series.front().x;
      render::Series band;  // +limit, a gap (NaN), −limit: one legend entry
      band.name = "effort limit";
      band.x = {t.front(), t.back(), t.back(), t.front(), t.back()};
      band.y = {limit, limit, std::nan(""), -limit, -limit};
      band.color = render::Color{0.85f, 0.2f, 0.15f, 0.8f};
      panel.series.push_back(std::move(band));
      panel.legend = true;  // name the red lines
    }
    plot.panels.push_back(std::move(panel));
  }
  return plot;
}

}  // namespace

DynamicsPanel::DynamicsPanel(DynamicsHost host) : host_(std::move(host)) {}

DynamicsPanel::~DynamicsPanel() {
  if (job_.valid()) job_.wait();
}

void DynamicsPanel::start() {
  const Scene* s = host_.doc.scene();
  if (!s || job_.valid()) return;
  Scene copy = *s;
  job_ = std::async(std::launch::async, [copy = std::move(copy)] { return runDynamicsJob(copy, 101); });
  setStatus("running dynamics along the scene's motion at every level…");
}

bool DynamicsPanel::update() {
  bool arrived = false;
  if (job_.valid() && job_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    result_ = job_.get();
    if (!result_->error.empty()) {
      setStatus("dynamics failed: " + result_->error, true);
    } else {
      plot_stale_ = true;
      setStatus("dynamics: " + std::to_string(result_->runs.size()) + " level settings × " +
                std::to_string(result_->runs.front().t.size()) + " samples in " + formatNumber(result_->seconds * 1e3) +
                " ms");
      arrived = true;
    }
  }
  if (plot_stale_ && result_ && result_->error.empty()) {
    plot_stale_ = false;
    const render::Plot plot = torquePlot(*result_);
    plot_panels_ = int(plot.panels.size());
    render::PlotOptions po;
    po.width = 900;
    po.height = std::max(300, 170 * plot_panels_ + 60);
    po.font_size = 14;
    try {
      plot_texture_.upload(host_.renderer.renderPlot(plot, po));
    } catch (const std::exception& e) {
      setStatus(std::string("cannot draw the plot: ") + e.what(), true);
    }
    host_.restore_context();
  }
  return arrived;
}

void DynamicsPanel::draw(float x, float y, float w, float h) {
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::Begin("Plots", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                     ImGuiWindowFlags_HorizontalScrollbar);
  if (job_.valid()) {
    ImGui::TextDisabled("running dynamics…");
  } else if (result_ && !result_->error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.75f, 0.08f, 0.06f, 1));
    ImGui::TextWrapped("dynamics failed: %s", result_->error.c_str());
    ImGui::PopStyleColor();
  } else if (plot_texture_.id()) {
    const float avail = ImGui::GetContentRegionAvail().x;
    const float scale = avail / float(plot_texture_.width());
    ImGui::Image(textureId(plot_texture_.id()), ImVec2(avail, float(plot_texture_.height()) * scale));
    host_.record("Plots", std::to_string(plot_panels_) + " panels");
  } else {
    ImGui::TextDisabled("Analyse › Run dynamics draws the joint torques here, one curve per level");
  }
  ImGui::End();
}

void DynamicsPanel::clear() {
  result_.reset();
  plot_panels_ = 0;
}

void DynamicsPanel::exportPlot(const std::string& path) {
  if (!result_ || !result_->error.empty()) return setStatus("export: run Analyse › Run dynamics first", true);
  try {
    const render::Plot plot = torquePlot(*result_);
    render::PlotOptions po;
    po.width = 1200;
    po.height = std::max(400, 220 * int(plot.panels.size()) + 80);
    po.font_size = 16;
    writePngAtomically(host_.renderer.renderPlot(plot, po), path);
    setStatus("exported the torque plot to " + path);
  } catch (const std::exception& e) {
    setStatus(std::string("export failed: ") + e.what(), true);
  }
  host_.restore_context();
}

void DynamicsPanel::exportCsv(const std::string& path) {
  if (!result_ || !result_->error.empty()) return setStatus("export: run Analyse › Run dynamics first", true);
  std::vector<const DynamicsRun*> runs;
  std::vector<const Model*> models;
  for (std::size_t k = 0; k < result_->runs.size() && k < result_->models.size(); ++k) {
    runs.push_back(&result_->runs[k]);
    models.push_back(result_->models[k].get());
  }
  std::vector<std::string> suffixes;
  for (std::size_t k = 0; k < result_->labels.size(); ++k)
    suffixes.push_back(result_->as_set[k] ? "as_set" : result_->labels[k]);
  try {
    const std::vector<std::string> files = writeDynamicsCsvs(path, runs, models, suffixes);
    setStatus("exported " + std::to_string(files.size()) + " CSV file(s): " + path +
              (files.size() > 1 ? " (the scene's levels) and one per uniform level beside it" : ""));
  } catch (const std::exception& e) {
    setStatus(std::string("export failed (nothing replaced): ") + e.what(), true);
  }
}

}  // namespace rs::app::editor
