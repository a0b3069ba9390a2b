// The editor's Analyse tools and Export writers (see analysis_panel.hpp).
//
// Index
//   [SECTION] Writers        atomic PNG, dynamics CSVs
//   [SECTION] Jobs           playback sampling, interference, workspace (worker threads)
//   [SECTION] Panel          menu items, polling, the panel's tabs
#include "app/editor/analysis_panel.hpp"
#include "app/editor/imgui_helpers.hpp"
#include "app/editor/sizing_panel.hpp"

#include "app/atomic_file.hpp"
#include "app/collision_shapes.hpp"
#include "app/dynamics_command.hpp"
#include "app/workspace_command.hpp"
#include "engine/collide/interference.hpp"
#include "engine/model/motion_io.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"
#include "engine/solve/workspace.hpp"
#include "render/mesh_loader.hpp"
#include "render/renderer.hpp"
#include "render/texture_target.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace rs::app::editor {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// The message of a failed load or analysis.
std::string messageOf(const std::exception& e) {
  if (const auto* s = dynamic_cast<const SceneError*>(&e); s && !s->diagnostics().empty())
    return s->diagnostics().front().str();
  return e.what();
}



}  // namespace

// ----------------------------------------------------------------------------------------
// [SECTION] Writers
// ----------------------------------------------------------------------------------------

void writePngAtomically(const render::Image& image, const std::string& path) {
  const fs::path target(path);
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp");
  render::writePng(image, tmp.string());
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path + ": " + ec.message());
  }
}

std::vector<std::string> writeDynamicsCsvs(const std::string& path, const std::vector<const DynamicsRun*>& runs,
                                           const std::vector<const Model*>& models,
                                           const std::vector<std::string>& suffixes) {
  std::vector<std::string> written;
  const fs::path p(path);
  for (std::size_t k = 0; k < runs.size() && k < models.size(); ++k) {
    std::string file = path;
    if (k > 0) {
      std::string suffix = k < suffixes.size() ? suffixes[k] : std::to_string(k);
      std::replace(suffix.begin(), suffix.end(), ' ', '_');
      file = (p.parent_path() / (p.stem().string() + "_" + suffix + (p.has_extension() ? p.extension().string() : ".csv")))
                 .string();
    }
    writeFileAtomically(file, dynamicsCsv(*runs[k], *models[k]));
    written.push_back(file);
  }
  return written;
}

// ----------------------------------------------------------------------------------------
// [SECTION] Jobs
// ----------------------------------------------------------------------------------------

namespace {

constexpr int kPlaySamples = 241;  ///< odd: the middle sample is at exactly T/2

/// Samples a motion for playback: q_all from inverseDynamicsAt, else kinematically.
PlayTrack samplePlay(std::shared_ptr<const CompiledScene> cs, Scene scene, std::string name) {
  PlayTrack tr;
  try {
    if (scene.motions.empty()) throw std::runtime_error("the scene names no motion (add `motions:` to play one)");
    tr.motion = name.empty() ? scene.motions.front().name : name;
    const Motion motion = loadSceneMotion(scene, name);
    tr.start = motion.start_time();
    tr.duration = motion.duration();
    for (int k = 0; k < kPlaySamples; ++k) tr.t.push_back(tr.start + tr.duration * double(k) / (kPlaySamples - 1));
    const Model& m = cs->model;
    try {
      DynamicsRun run = inverseDynamicsAt(m, motion, tr.t);
      tr.q_all = std::move(run.q_all);
    } catch (const std::exception&) {
      // No dynamics here (e.g. the kinematic level): the motion's joints set, the loops closed.
      tr.kinematic = true;
      tr.q_all.clear();
      std::vector<int> column;
      for (const std::string& j : motion.joints()) {
        column.push_back(m.findCoordinate(j));
        if (column.back() < 0) throw std::runtime_error("the motion moves '" + j + "', not a coordinate of the model");
      }
      Data d(m);
      VecX q = m.q_init, mq, mqd, mqdd;
      for (double t : tr.t) {
        motion.sample(t, mq, mqd, mqdd);
        for (std::size_t c = 0; c < column.size(); ++c) q[column[c]] = mq[Eigen::Index(c)];
        if (m.nc > 0) solveLoops(m, d, q);
        tr.q_all.push_back(q);
      }
    }
  } catch (const std::exception& e) {
    tr.error = messageOf(e);
  }
  return tr;
}

/// Checks interference at pose q or along a motion.
InterferenceReport checkInterference(std::shared_ptr<const CompiledScene> cs, Scene scene, VecX q, bool along,
                                     std::string motion, double margin) {
  InterferenceReport r;
  const auto start = Clock::now();
  r.along_motion = along;
  r.margin = margin;
  r.q = q;
  try {
    const Model& m = cs->model;
    render::MeshCache meshes;
    std::vector<Diagnostic> warnings;
    const InterferenceChecker checker(m, cs->graph, collisionShapes(cs->graph, m, meshes, warnings), {});
    r.checked_pairs = int(checker.checked().size());
    if (!along) {
      Data d(m);
      forwardKinematics(m, d, q);
      for (const PairClearance& c : checker.atPose(d))
        if (c.colliding || c.distance < margin)
          r.pairs.push_back({m.link_name[c.a], m.link_name[c.b], c.colliding, c.distance, c.depth, 0, 0});
      std::sort(r.pairs.begin(), r.pairs.end(),
                [](const InterferencePair& x, const InterferencePair& y) { return x.distance - x.depth < y.distance - y.depth; });
      r.samples = 1;
    } else {
      if (scene.motions.empty()) throw std::runtime_error("the scene names no motion to check");
      r.motion = motion.empty() ? scene.motions.front().name : motion;
      const Motion mo = loadSceneMotion(scene, motion);
      MotionCheckOptions o;
      o.margin = margin;
      const MotionInterference mi = checker.alongMotion(mo, o);
      r.samples = mi.samples;
      for (const PairAlongMotion& p : mi.pairs)
        r.pairs.push_back({m.link_name[p.a], m.link_name[p.b], p.max_depth > 0, p.min_distance, p.max_depth,
                           p.first_time, p.min_time});
    }
  } catch (const std::exception& e) {
    r.error = messageOf(e);
  }
  r.seconds = secondsSince(start);
  return r;
}

}  // namespace

/// A workspace computed off the UI thread, drawn on it.
struct AnalysisPanel::WorkspaceJob {
  std::shared_ptr<const CompiledScene> scene;
  WorkspaceResult result;
  std::string error;
};

// ----------------------------------------------------------------------------------------
// [SECTION] Panel
// ----------------------------------------------------------------------------------------

AnalysisPanel::AnalysisPanel(AnalysisHost host) : host_(std::move(host)), sizing_(std::make_unique<SizingPanel>(host_)) {}

AnalysisPanel::~AnalysisPanel() {
  if (play_job_.valid()) play_job_.wait();
  if (interference_job_.valid()) interference_job_.wait();
  if (workspace_job_.valid()) workspace_job_.wait();
  if (report_job_.valid()) report_job_.wait();
}

bool AnalysisPanel::busy() const {
  return play_job_.valid() || interference_job_.valid() || workspace_job_.valid() || report_job_.valid() || sizing_->busy();
}

void AnalysisPanel::startPlay(const std::shared_ptr<const CompiledScene>& shown, const std::string& motion) {
  const Scene* s = host_.doc.scene();
  if (!s || !shown || play_job_.valid()) return;
  motion_ = motion;
  tab_ = Tab::Play;
  play_job_ = std::async(std::launch::async, samplePlay, shown, *s, motion);
  track_for_ = shown.get();
  host_.status("sampling the motion for playback…", false);
}

void AnalysisPanel::startInterference(const std::shared_ptr<const CompiledScene>& shown, const VecX& q,
                                      bool along_motion) {
  const Scene* s = host_.doc.scene();
  if (!s || !shown || interference_job_.valid()) return;
  tab_ = Tab::Interference;
  interference_job_ =
      std::async(std::launch::async, checkInterference, shown, *s, q, along_motion, motion_, margin_mm_ * 1e-3);
  host_.status(along_motion ? "checking interference along the motion…" : "checking interference at this pose…", false);
}

void AnalysisPanel::startWorkspace(const std::shared_ptr<const CompiledScene>& shown) {
  if (!shown || workspace_job_.valid()) return;
  tab_ = Tab::Workspace;
  const long long samples = workspace_samples_;
  workspace_job_ = std::async(std::launch::async, [shown, samples] {
    auto job = std::make_shared<WorkspaceJob>();
    job->scene = shown;
    try {
      WorkspaceOptions o;
      o.samples = samples;
      o.threads = 1;  // the UI thread keeps the other core
      o.max_singular_curves = 16;
      job->result = computeWorkspace(shown->model, o);
    } catch (const std::exception& e) {
      job->error = messageOf(e);
    }
    return job;
  });
  host_.status("computing the workspace (" + std::to_string(samples) + " samples)…", false);
}

void AnalysisPanel::startReport(const std::string& dir) {
  if (report_job_.valid()) return;
  const std::string scene = host_.doc.path();
  if (scene.empty()) {
    host_.status("report: save the scene to a file first", true);
    return;
  }
  report_dir_ = dir;
  report_started_ = Clock::now();
  report_unsaved_ = host_.doc.dirty();
  // `rstation report` in a child process: the report draws with its own GL and ImGui contexts,
  // which must not share this process's (ImGui's current context is a process-wide global).
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.filename() != "rstation") exe = exe.parent_path() / "rstation";
  if (!fs::exists(exe, ec)) {
    host_.status("report: cannot find the rstation program beside " + exe.parent_path().string(), true);
    return;
  }
  auto quote = [](const std::string& a) {
    std::string q = "'";
    for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  const std::string command =
      quote(exe.string()) + " report " + quote(scene) + " --output " + quote(dir) + " 2>&1 < /dev/null";
  report_job_ = std::async(std::launch::async, [command] {
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return std::string("the report failed: cannot start rstation report");
    std::string output;
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe)) output += buf;
    const int status = pclose(pipe);
    if (status == 0) return std::string();
    const auto at = output.find("error:");
    std::string why = at == std::string::npos ? output.substr(output.size() > 300 ? output.size() - 300 : 0)
                                              : output.substr(at + 7);
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    return "the report failed: " + why;
  });
  host_.status("writing the report to " + dir + "…", false);
}

void AnalysisPanel::menuItems(const std::shared_ptr<const CompiledScene>& shown, const VecX& q) {
  const Scene* s = host_.doc.scene();
  const bool has_motion = s && !s->motions.empty() && shown;
  auto item = [&](const char* label, const std::string& name, bool enabled) {
    const bool clicked = ImGui::MenuItem(label, nullptr, false, enabled);
    host_.record(name, label);
    return clicked;
  };
  if (item("Play motion", "Menu/Analyse/Play", has_motion && !play_job_.valid())) startPlay(shown, motion_);
  if (item("Interference at this pose", "Menu/Analyse/Interference", shown && !interference_job_.valid()))
    startInterference(shown, q, false);
  if (item("Interference along the motion", "Menu/Analyse/Interference along motion",
           has_motion && !interference_job_.valid()))
    startInterference(shown, q, true);
  if (item("Workspace of the tool frame", "Menu/Analyse/Workspace", shown && !workspace_job_.valid()))
    startWorkspace(shown);
  if (item("Size actuators", "Menu/Analyse/Size actuators", s && !sizing_->busy())) {
    sizing_->start();
    tab_ = Tab::Sizing;
  }
  if (item("Hide the analysis panel", "Menu/Analyse/Hide panel", tab_ != Tab::None)) tab_ = Tab::None;
}

void AnalysisPanel::poseAt(double t, const std::shared_ptr<const CompiledScene>& shown, VecX& q) const {
  if (!track_ || !shown || track_->q_all.empty() || track_->q_all.front().size() != shown->model.nq) return;
  const std::vector<double>& ts = track_->t;
  if (t <= ts.front()) {
    q = track_->q_all.front();
    return;
  }
  if (t >= ts.back()) {
    q = track_->q_all.back();
    return;
  }
  const auto k = std::size_t(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin()) - 1;
  const double a = (t - ts[k]) / (ts[k + 1] - ts[k]);
  q = a == 0 ? track_->q_all[k] : VecX((1 - a) * track_->q_all[k] + a * track_->q_all[k + 1]);
}

bool AnalysisPanel::update(double dt, const std::shared_ptr<const CompiledScene>& shown, VecX& q) {
  bool changed = false;
  sizing_->update();
  if (ready(play_job_)) {
    PlayTrack tr = play_job_.get();
    if (!tr.error.empty()) {
      host_.status("cannot play the motion: " + tr.error, true);
      track_.reset();
    } else {
      const bool resample = track_.has_value();
      time_ = resample ? std::clamp(time_, tr.start, tr.start + tr.duration) : tr.start;
      host_.status("motion '" + tr.motion + "': " + fmt("%.3g", tr.duration) + " s, " + std::to_string(tr.t.size()) +
                       " poses" + (tr.kinematic ? " (kinematic)" : "") + " — Play, or scrub the time slider",
                   false);
      track_ = std::move(tr);
      poseAt(time_, shown, q);
      changed = true;
    }
  }
  // The model changed under the track (an edit, a level): sample again, keeping the time.
  if (track_ && shown && track_for_ != shown.get() && !play_job_.valid()) startPlay(shown, motion_);
  if (playing_ && track_ && !play_job_.valid()) {
    time_ += dt;
    if (time_ >= track_->start + track_->duration) {
      time_ = track_->start + track_->duration;
      playing_ = false;
    }
    poseAt(time_, shown, q);
    changed = true;
  }
  if (ready(interference_job_)) {
    interference_ = interference_job_.get();
    changed = true;  // the colliding links are drawn red
    const InterferenceReport& r = *interference_;
    if (!r.error.empty()) {
      host_.status("interference check failed: " + r.error, true);
    } else {
      int colliding = 0;
      for (const InterferencePair& p : r.pairs) colliding += p.colliding ? 1 : 0;
      std::string what = r.along_motion ? "along '" + r.motion + "' (" + std::to_string(r.samples) + " poses)" : "at this pose";
      host_.status("interference " + what + ": " + std::to_string(colliding) + " colliding, " +
                       std::to_string(r.pairs.size() - std::size_t(colliding)) + " within " + fmt("%.3g", r.margin * 1e3) +
                       " mm, of " + std::to_string(r.checked_pairs) + " pairs checked (" + fmt("%.0f", r.seconds * 1e3) +
                       " ms)",
                   colliding > 0);
    }
  }
  if (ready(workspace_job_)) {
    const std::shared_ptr<WorkspaceJob> job = workspace_job_.get();
    if (!job->error.empty()) {
      host_.status("workspace failed: " + job->error, true);
    } else {
      const WorkspaceResult& w = job->result;
      std::vector<Diagnostic> warnings;
      try {
        const render::Image img =
            workspaceImage(job->scene->graph, job->scene->model, w, host_.renderer, 1200, 900, warnings);
        if (!workspace_texture_) workspace_texture_ = std::make_unique<render::ImageTexture>();
        workspace_texture_->upload(img);
        workspace_w_ = img.width;
        workspace_h_ = img.height;
      } catch (const std::exception& e) {
        host_.status(std::string("cannot draw the workspace: ") + e.what(), true);
      }
      host_.restore_context();
      workspace_voxels_ = w.occupied;
      workspace_summary_ = "frame " + w.frame + ": " + std::to_string(w.accepted) + " samples, " +
                           std::to_string(w.occupied) + " voxels of " + fmt("%.3g", w.grid.size * 1e3) + " mm, " +
                           (w.dimension == 2 ? "area " + fmt("%.4g", w.volume) + " m²" : "volume " + fmt("%.4g", w.volume) + " m³") +
                           ", reach " + fmt("%.4g", w.reach) + " m, " + std::to_string(w.singular_curves.size()) +
                           " singular curves (" + fmt("%.2f", w.seconds) + " s)";
      host_.status("workspace: " + workspace_summary_, false);
    }
  }
  if (report_job_.valid()) {
    if (ready(report_job_)) {
      const std::string error = report_job_.get();
      if (error.empty())
        host_.status("wrote the report to " + report_dir_ + "/index.html" +
                         (report_unsaved_ ? " (of the saved file: unsaved edits are not in it)" : ""),
                     false);
      else
        host_.status(error, true);
    } else {
      host_.status("writing the report to " + report_dir_ + "… " + fmt("%.0f", secondsSince(report_started_)) + " s",
                   false);
    }
  }
  return changed;
}

std::set<std::string> AnalysisPanel::highlighted(const VecX& q) const {
  std::set<std::string> links;
  if (!interference_ || interference_->along_motion || interference_->q.size() != q.size()) return links;
  if ((interference_->q - q).cwiseAbs().maxCoeff() > 1e-12) return links;  // the pose moved on
  for (const InterferencePair& p : interference_->pairs)
    if (p.colliding) links.insert({p.a, p.b});
  return links;
}

bool AnalysisPanel::panel(float x, float y, float w, float h, const std::shared_ptr<const CompiledScene>& shown,
                          VecX& q) {
  if (tab_ == Tab::None) return false;
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::Begin("Analysis", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  const std::pair<const char*, Tab> tabs[] = {{"Play", Tab::Play}, {"Interference", Tab::Interference},
                                              {"Workspace", Tab::Workspace}, {"Sizing", Tab::Sizing}};
  for (const auto& [label, t] : tabs) {
    if (t != Tab::Play) ImGui::SameLine();
    const bool on = tab_ == t;
    if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(label)) tab_ = t;
    if (on) ImGui::PopStyleColor();
    host_.record(std::string("Analysis/") + label, label);
  }
  ImGui::Separator();
  bool changed = false;
  switch (tab_) {
    case Tab::Play: playPanel(shown, q, changed); break;
    case Tab::Interference: interferencePanel(); break;
    case Tab::Workspace: workspacePanel(); break;
    case Tab::Sizing: sizing_->draw(); break;
    case Tab::None: break;
  }
  ImGui::End();
  return changed;
}

void AnalysisPanel::playPanel(const std::shared_ptr<const CompiledScene>& shown, VecX& q, bool& changed) {
  const Scene* s = host_.doc.scene();
  if (!s || s->motions.empty()) {
    ImGui::TextDisabled("the scene names no motion (add `motions:` to the scene file)");
    return;
  }
  const std::string current = motion_.empty() ? s->motions.front().name : motion_;
  ImGui::SetNextItemWidth(200);
  if (ImGui::BeginCombo("motion", current.c_str())) {
    for (const auto& m : s->motions) {
      if (ImGui::Selectable(m.name.c_str(), m.name == current) && m.name != current) {
        playing_ = false;
        startPlay(shown, m.name);
      }
      host_.record("Play/motion/" + m.name, m.name);
    }
    ImGui::EndCombo();
  }
  host_.record("Play/motion", current);
  if (play_job_.valid()) {
    ImGui::TextDisabled("sampling the motion…");
    return;
  }
  if (!track_) {
    if (ImGui::Button("Sample the motion")) startPlay(shown, motion_);
    host_.record("Play/sample", "Sample the motion");
    return;
  }
  ImGui::SameLine();
  const bool at_end = time_ >= track_->start + track_->duration;
  if (ImGui::Button(playing_ ? "Pause###play" : "Play###play")) {
    playing_ = !playing_;
    if (playing_ && at_end) time_ = track_->start;
  }
  host_.record("Play/Play", playing_ ? "Pause" : "Play");
  double t = time_;
  const double lo = track_->start, hi = track_->start + track_->duration;
  ImGui::SetNextItemWidth(-60);
  if (ImGui::SliderScalar("time", ImGuiDataType_Double, &t, &lo, &hi, "%.3f s",
                          ImGuiSliderFlags_NoRoundToFormat | ImGuiSliderFlags_AlwaysClamp)) {
    time_ = t;
    playing_ = false;
    poseAt(time_, shown, q);
    changed = true;
  }
  host_.record("Play/time", fmt("%.6g", time_));
  ImGui::TextDisabled("%zu poses%s; the pose is view state (not an edit)", track_->t.size(),
                      track_->kinematic ? ", sampled kinematically" : " from inverse dynamics (q_all)");
}

void AnalysisPanel::interferencePanel() {
  ImGui::SetNextItemWidth(120);
  ImGui::InputDouble("margin [mm]", &margin_mm_, 0, 0, "%.3g");
  margin_mm_ = std::clamp(margin_mm_, 0.0, 1000.0);
  host_.record("Interference/margin", fmt("%.6g", margin_mm_));
  if (interference_job_.valid()) {
    ImGui::TextDisabled("checking…");
    return;
  }
  if (!interference_) {
    ImGui::TextDisabled("Analyse › Interference checks the current pose or the motion");
    return;
  }
  const InterferenceReport& r = *interference_;
  if (!r.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.75f, 0.08f, 0.06f, 1));
    ImGui::TextWrapped("failed: %s", r.error.c_str());
    ImGui::PopStyleColor();
    host_.record("Interference/error", r.error);
    return;
  }
  const std::string head = (r.along_motion ? "along '" + r.motion + "', " + std::to_string(r.samples) + " poses"
                                           : std::string("at the pose checked")) +
                           ": " + std::to_string(r.pairs.size()) + " pair(s) within " + fmt("%.3g", r.margin * 1e3) +
                           " mm of " + std::to_string(r.checked_pairs) + " checked";
  ImGui::TextUnformatted(head.c_str());
  host_.record("Interference/summary", head);
  if (!r.along_motion) ImGui::TextDisabled("colliding links are drawn red while the pose stays as checked");
  for (std::size_t i = 0; i < r.pairs.size(); ++i) {
    const InterferencePair& p = r.pairs[i];
    std::string line = p.a + " – " + p.b + ": ";
    if (r.along_motion)
      line += (p.colliding ? "collides, depth " + fmt("%.3g", p.depth * 1e3) + " mm"
                           : "closest " + fmt("%.3g", p.distance * 1e3) + " mm") +
              " at t = " + fmt("%.3f", p.min_time) + " s (within the margin from " + fmt("%.3f", p.first_time) + " s)";
    else
      line += p.colliding ? "colliding, depth " + fmt("%.3g", p.depth * 1e3) + " mm"
                          : "clearance " + fmt("%.3g", p.distance * 1e3) + " mm";
    if (p.colliding) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.80f, 0.10f, 0.08f, 1));
    ImGui::BulletText("%s", line.c_str());
    if (p.colliding) ImGui::PopStyleColor();
    host_.record("Interference/" + std::to_string(i), line);
  }
}

void AnalysisPanel::workspacePanel() {
  if (workspace_job_.valid()) {
    ImGui::TextDisabled("sampling the workspace…");
    return;
  }
  if (!workspace_texture_ || !workspace_texture_->id()) {
    ImGui::TextDisabled("Analyse › Workspace samples the tool frame's reachable set");
    return;
  }
  ImGui::TextWrapped("%s", workspace_summary_.c_str());
  host_.record("Workspace/summary", workspace_summary_);
  const float avail = ImGui::GetContentRegionAvail().x;
  const float scale = avail / float(std::max(1, workspace_w_));
  ImGui::Image(textureId(workspace_texture_->id()), ImVec2(avail, float(workspace_h_) * scale));
  host_.record("Workspace/image", std::to_string(workspace_w_) + "×" + std::to_string(workspace_h_));
}

}  // namespace rs::app::editor
