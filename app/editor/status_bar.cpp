// The editor's status bar and Errors panel (see status_bar.hpp).
#include "app/editor/status_bar.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace rs::app::editor {

void StatusBar::draw(float y, float w, float h, double frame_seconds) {
  ImGui::SetNextWindowPos(ImVec2(0, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 3));
  ImGui::Begin("##status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                        ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PopStyleVar();
  if (error_) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.80f, 0.10f, 0.08f, 1));
  ImGui::TextUnformatted(text_.c_str());
  if (error_) ImGui::PopStyleColor();
  host_.record("Status", text_);
  std::string right = host_.model_summary();
  if (host_.dynamics_running()) right = "dynamics running… · " + right;
  if (host_.show_frame_time) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "  ·  %.1f ms", frame_seconds * 1e3);
    right += buf;
  }
  ImGui::SameLine(std::max(ImGui::GetCursorPosX() + 20, w - ImGui::CalcTextSize(right.c_str()).x - 12));
  ImGui::TextDisabled("%s", right.c_str());
  host_.record("Status/model", right);
  ImGui::End();
}

void errorsPanel(bool load_failed, const std::vector<std::string>& errors,
                 const std::function<void(const std::string& name, std::string text)>& record, float x, float y, float w,
                 float h) {
  if (errors.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::SetNextWindowBgAlpha(0.94f);
  const std::string title =
      (load_failed ? "Errors: the file did not open" : "Errors: the scene does not compile") + std::string("###Errors");
  ImGui::Begin(title.c_str(), nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  record("Errors", std::to_string(errors.size()));
  for (std::size_t i = 0; i < errors.size(); ++i) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.75f, 0.08f, 0.06f, 1));
    ImGui::TextWrapped("%s", errors[i].c_str());
    ImGui::PopStyleColor();
    record("Errors/" + std::to_string(i), errors[i]);
  }
  ImGui::End();
}

}  // namespace rs::app::editor
