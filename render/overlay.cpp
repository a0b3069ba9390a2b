// The ImGui draw-list overlay (see overlay.hpp).
#include "render/overlay.hpp"

#include <glad/gl.h>
// glad before the backend header, which declares nothing GL itself.
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <filesystem>
#include <stdexcept>

namespace rs::render {

namespace {

constexpr const char* kRegularFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* kBoldFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

/// Glyphs in the atlas: Latin-1, Greek (θ, ω, τ), general punctuation (–, ·, ′) and the
/// minus sign. ImGui keeps the pointer until the atlas is built, hence static storage.
const ImWchar* glyphRanges() {
  static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x205E, 0x2212, 0x2212, 0};
  return ranges;
}

}  // namespace

Overlay::Overlay() {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini, no log file: this context only draws
  io.LogFilename = nullptr;
  sizes_[0] = 14;
  sizes_[1] = 22;
  std::error_code ec;
  truetype_ = std::filesystem::exists(kRegularFont, ec) && std::filesystem::exists(kBoldFont, ec);
  for (int style = 0; style < 2; ++style)
    for (int s = 0; s < 2; ++s) {
      if (truetype_) {
        ImFontConfig config;
        config.OversampleH = 3;
        config.OversampleV = 2;
        fonts_[style][s] =
            io.Fonts->AddFontFromFileTTF(style == 0 ? kRegularFont : kBoldFont, sizes_[s], &config, glyphRanges());
      } else {
        ImFontConfig config;
        config.SizePixels = 13;
        fonts_[style][s] = io.Fonts->AddFontDefault(&config);
      }
    }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous);
    throw std::runtime_error("cannot initialise the ImGui OpenGL3 backend");
  }
  if (previous) ImGui::SetCurrentContext(previous);
}

Overlay::~Overlay() {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(context_);
  ImGui::SetCurrentContext(previous == context_ ? nullptr : previous);
}

ImDrawList* Overlay::begin(int width, int height) {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = 1.0f / 60.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  return ImGui::GetBackgroundDrawList();
}

void Overlay::end() {
  ImGui::SetCurrentContext(context_);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

ImFont* Overlay::font(FontStyle style, float size) const {
  // The smallest loaded size not below the one asked for, else the largest: glyphs are then
  // only ever scaled down, which keeps them sharp.
  const int st = style == FontStyle::Bold ? 1 : 0;
  return size <= sizes_[0] ? fonts_[st][0] : fonts_[st][1];
}

}  // namespace rs::render
