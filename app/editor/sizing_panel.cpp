// The editor's actuator sizing (see sizing_panel.hpp).
#include "app/editor/sizing_panel.hpp"
#include "app/editor/imgui_helpers.hpp"

#include "app/scene_loading.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <map>

namespace rs::app::editor {

namespace {

/// "base/S" → ("base", "S"); "S" → ("", "S").
std::pair<std::string, std::string> splitName(const std::string& full) {
  const auto slash = full.rfind('/');
  if (slash == std::string::npos) return {"", full};
  return {full.substr(0, slash), full.substr(slash + 1)};
}


}  // namespace

SizingPanel::SizingPanel(AnalysisHost& host) : host_(host) {}

SizingPanel::~SizingPanel() {
  if (job_.valid()) job_.wait();
}

void SizingPanel::start() {
  if (job_.valid()) return;
  const Scene* s = host_.doc.scene();
  if (!s) {
    host_.status("size actuators: no scene is open", true);
    return;
  }
  Scene scene = *s;
  const std::uint64_t revision = host_.doc.revision();
  job_ = std::async(std::launch::async, [scene = std::move(scene), revision]() {
    SizingJobResult r;
    r.revision = revision;
    try {
      r.run = runSizing(scene, defaultCatalog(), SizingSetup{});
    } catch (const SceneError& e) {
      r.error = e.diagnostics().empty() ? e.what() : e.diagnostics().front().str();
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    return r;
  });
  host_.status("sizing the actuators over every motion of the scene…", false);
}

bool SizingPanel::update() {
  if (!ready(job_)) return false;
  result_ = job_.get();
  if (!result_->error.empty()) {
    host_.status("size actuators failed: " + result_->error, true);
    return true;
  }
  int chosen = 0;
  for (const AxisSizing& a : result_->run->result.axes) chosen += a.chosen ? 1 : 0;
  host_.status("sized " + std::to_string(result_->run->result.axes.size()) + " axes (" + std::to_string(chosen) +
                   " with a passing pair) in " + fmt("%.2f", result_->run->seconds) + " s, " +
                   std::to_string(result_->run->result.iterations) + " rounds — Analyse › Sizing tab, Apply to write them",
               chosen == 0);
  return true;
}

std::string SizingPanel::apply() {
  if (!result_ || !result_->run) return "size the actuators first (Analyse › Size actuators)";
  if (result_->revision != host_.doc.revision()) return "the scene changed since the sizing ran: size again before applying";
  const Catalog& catalog = defaultCatalog();
  const SizingResult& r = result_->run->result;
  // What changes, and whether each module it touches may be edited.
  int axes = 0;
  for (const AxisSizing& a : r.axes) {
    if (!a.chosen) continue;
    ++axes;
    const auto [module, joint] = splitName(a.axis.joint);
    if (host_.read_only) {
      const std::string why = host_.read_only(module, a.axis.joint);
      if (!why.empty()) return "apply: " + why;
      if (!a.axis.rotor_link.empty()) {
        const std::string why_rotor = host_.read_only(splitName(a.axis.rotor_link).first, a.axis.rotor_link);
        if (!why_rotor.empty()) return "apply: " + why_rotor;
      }
    }
  }
  if (axes == 0) return "no axis has a passing pair to apply";
  const std::string error = host_.doc.edit("apply the sizing (" + std::to_string(axes) + " drives)", [&](Scene& scene) {
    for (const AxisSizing& a : r.axes) {
      if (!a.chosen) continue;
      const auto [module_path, joint] = splitName(a.axis.joint);
      Module* m = findModule(scene, module_path);
      if (!m) throw std::runtime_error("no module '" + module_path + "' for " + a.axis.joint);
      Drive* d = nullptr;
      for (Drive& x : m->drives)
        if (x.joint == joint) d = &x;
      if (!d) {
        m->drives.push_back(Drive{});
        d = &m->drives.back();
        d->joint = joint;
      }
      d->motor = a.chosen->motor;
      d->reducer = a.chosen->reducer;
      d->ratio = a.chosen->ratio;  // the chosen overall ratio, stated
      // The chosen motor's rotor inertia on the scene's rotor (the reflected N²J of the intermediate level).
      const ServoMotor* motor = nullptr;
      for (const ServoMotor& x : catalog.motors)
        if (x.id == a.chosen->motor) motor = &x;
      if (motor && !a.axis.rotor_link.empty()) {
        const auto [rotor_module, rotor] = splitName(a.axis.rotor_link);
        Module* rm = findModule(scene, rotor_module);
        if (!rm) throw std::runtime_error("no module '" + rotor_module + "' for " + a.axis.rotor_link);
        bool found = false;
        for (Link& l : rm->links)
          if (l.name == rotor) {
            if (!l.motor) l.motor = MotorSpec{};
            l.motor->rotor_inertia = motor->rotor_inertia;
            found = true;
          }
        if (!found) throw std::runtime_error("no rotor link '" + a.axis.rotor_link + "'");
      }
    }
  });
  if (!error.empty()) return "apply: " + error;
  host_.status("applied the sizing to " + std::to_string(axes) + " drives (Edit › Undo takes it back)", false);
  return "";
}

void SizingPanel::draw() {
  if (ImGui::Button(job_.valid() ? "Sizing…###sizerun" : "Size actuators###sizerun") && !job_.valid()) start();
  host_.record("Sizing/Run", "Size actuators");
  if (job_.valid()) {
    ImGui::TextDisabled("sizing every axis over every motion against the catalogue…");
    return;
  }
  if (!result_) {
    ImGui::TextDisabled("Analyse › Size actuators picks a motor and reducer per axis from the catalogue");
    return;
  }
  if (!result_->error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.75f, 0.08f, 0.06f, 1));
    ImGui::TextWrapped("failed: %s", result_->error.c_str());
    ImGui::PopStyleColor();
    host_.record("Sizing/error", result_->error);
    return;
  }
  const SizingRun& run = *result_->run;
  const bool stale = result_->revision != host_.doc.revision();
  const std::string head = std::to_string(run.result.axes.size()) + " axes over " + std::to_string(run.cycle.size()) +
                           " motions, cycle " + fmt("%.3g", run.result.cycle_time) + " s, " +
                           std::to_string(run.result.iterations) + " rounds" + (stale ? " (the scene changed since)" : "");
  ImGui::TextUnformatted(head.c_str());
  host_.record("Sizing/summary", head);
  ImGui::SameLine();
  ImGui::BeginDisabled(stale);
  if (ImGui::Button("Apply")) {
    const std::string why = apply();
    if (!why.empty()) host_.status(why, true);
  }
  ImGui::EndDisabled();
  host_.record("Sizing/Apply", "Apply");
  if (ImGui::BeginTable("sizing", 6, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
    for (const char* h : {"axis", "the scene's drive", "chosen motor + reducer", "N", "RMS/rated", "bearing L10 [h]"})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (const AxisSizing& a : run.result.axes) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(a.axis.joint.c_str());
      ImGui::TableNextColumn();
      const std::string named = a.named ? (a.named->pass ? "passes" : "fails: " + a.named->reason) : "—";
      ImGui::TextUnformatted(named.c_str());
      ImGui::TableNextColumn();
      std::string chosen = a.chosen ? a.chosen->motor + (a.chosen->reducer.empty() ? "" : " + " + a.chosen->reducer) : "none passes";
      ImGui::TextUnformatted(chosen.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(a.chosen ? fmt("%.4g", a.chosen->ratio).c_str() : "—");
      ImGui::TableNextColumn();
      double rated = 0;
      for (const ServoMotor& m : defaultCatalog().motors)
        if (a.chosen && m.id == a.chosen->motor) rated = m.rated_torque;
      ImGui::TextUnformatted(a.chosen && rated > 0 ? fmt("%.2f", a.chosen->rms_torque / rated).c_str() : "—");
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(a.bearing.bearing.empty() ? "—" : fmt("%.3g", a.bearing.life_hours).c_str());
      host_.record("Sizing/axis/" + a.axis.joint, chosen + (a.chosen ? " N=" + fmt("%.4g", a.chosen->ratio) : ""));
    }
    ImGui::EndTable();
  }
  ImGui::TextDisabled("`rstation size` prints every margin and draws the torque–speed diagrams");
}

}  // namespace rs::app::editor
