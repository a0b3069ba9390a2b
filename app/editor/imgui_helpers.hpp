// Small helpers the editor's panels share: formatted numbers, GL textures as ImGui images, π,
// finished background jobs.
#pragma once

#include <imgui.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <future>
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

/// True when a background job's future holds its result (a frame never waits for it).
template <typename T>
bool ready(const std::future<T>& future) {
  return future.valid() && future.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

/// An OpenGL texture name as the ImTextureID that ImGui::Image takes.
inline ImTextureID textureId(unsigned name) { return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(name)); }

}  // namespace rs::app::editor
