// Small helpers the editor's panels share: formatted numbers, GL textures as ImGui images, π.
#pragma once

#include <imgui.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace rs::app::editor {

/// π as a float, for ImGui's angles.
inline constexpr float kPi = 3.14159265358979f;

/// One number printed with a printf format ("%.3f").
inline std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

/// An OpenGL texture name as the ImTextureID that ImGui::Image takes.
inline ImTextureID textureId(unsigned name) { return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(name)); }

}  // namespace rs::app::editor
