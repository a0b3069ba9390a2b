// The editor in a real window: a GLFW window with an OpenGL 3.3 core context (under Xvfb in
// CI), the ImGui GLFW backend reading its events, a few frames drawn and a screenshot taken of
// the window's back buffer. Run by CTest through xvfb-run; skipped where no display opens.
#include "app/editor/document.hpp"
#include "app/editor/editor.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"
#include "render/texture_target.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace {

TEST(EditorWindow, OpensTheWorkbenchInAWindowAndDrawsFrames) {
  ::setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (CTest runs this test through xvfb-run; install xvfb and xauth)";
  std::unique_ptr<rs::render::WindowContext> window;
  try {
    window = std::make_unique<rs::render::WindowContext>(1024, 640, "RStation editor window test", 4, true);
  } catch (const std::exception& e) {
    GTEST_SKIP() << "no window: " << e.what();
  }
  rs::render::Renderer renderer;
  rs::app::editor::Document doc;
  ASSERT_TRUE(doc.open(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml"));
  rs::app::editor::EditorOptions options;
  options.glfw_window = window->nativeHandle();
  options.show_frame_time = false;
  options.autosave_seconds = 0;
  rs::render::Image shot;
  {
    rs::app::editor::Editor editor(doc, renderer, options);
    int w = 0, h = 0;
    for (int k = 0; k < 4; ++k) {
      window->pollEvents();
      window->framebufferSize(w, h);
      editor.frame(w, h, 1.0 / 60.0, nullptr);
      rs::render::bindWindowFramebuffer(w, h);
      editor.draw();
      if (k == 3) shot = renderer.readWindow(w, h);
      window->swapBuffers();
    }
    // The window's layout: the panels a designer works with are there.
    EXPECT_NE(editor.widget("Tree/base/lower_arm"), nullptr);
    EXPECT_NE(editor.widget("Menu/File"), nullptr);
    ASSERT_NE(editor.widget("Viewport"), nullptr);
    EXPECT_GT(editor.widget("Viewport")->x1 - editor.widget("Viewport")->x0, 300);
  }
  ASSERT_EQ(shot.width, 1024);
  ASSERT_EQ(shot.height, 640);
  // Not a blank frame: the viewport shows the robot in several colours over the panels.
  std::size_t differing = 0;
  const std::uint8_t* first = shot.at(0, 0);
  for (int y = 0; y < shot.height; y += 4)
    for (int x = 0; x < shot.width; x += 4) {
      const std::uint8_t* p = shot.at(x, y);
      if (std::abs(p[0] - first[0]) + std::abs(p[1] - first[1]) + std::abs(p[2] - first[2]) > 30) ++differing;
    }
  EXPECT_GT(differing, 1000u);
  const std::string out = std::string(RSTATION_BINARY_DIR) + "/editor_window_screenshot.png";
  rs::render::writePng(shot, out);
  std::cout << "wrote " << out << "\n";
}

// `rstation edit --orbit` in a window drags the viewport every frame as the headless benchmark
// does, so its frame rate times the viewport's redraw: the camera has turned by the last frame.
TEST(EditorWindow, OrbitInAWindowTurnsTheCamera) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (CTest runs this test through xvfb-run; install xvfb and xauth)";
  const std::string dir = std::string(RSTATION_BINARY_DIR) + "/editor_window_orbit";
  std::filesystem::create_directories(dir);
  auto run = [&](const std::string& name, const std::string& flags) {
    const std::string shot = dir + "/" + name + ".png", log = dir + "/" + name + ".txt";
    const std::string cmd = std::string(RSTATION_BINARY_DIR) + "/app/rstation edit " + RSTATION_SOURCE_DIR +
                            "/scenes/hr120.yaml --size 1024x640 --frames 16 --report-fps --screenshot " + shot + " " +
                            flags + " > " + log + " 2>&1";
    const int status = std::system(cmd.c_str());
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    return std::make_pair(status, text.str());
  };
  const auto [still_status, still_log] = run("still", "");
  if (still_status != 0 && (still_log.find("cannot start GLFW") != std::string::npos ||
                            still_log.find("cannot open a window") != std::string::npos))
    GTEST_SKIP() << "no window: " << still_log;
  ASSERT_EQ(still_status, 0) << still_log;
  const auto [orbit_status, orbit_log] = run("orbit", "--orbit");
  ASSERT_EQ(orbit_status, 0) << orbit_log;
  EXPECT_NE(orbit_log.find("orbiting, window"), std::string::npos) << orbit_log;
  EXPECT_NE(still_log.find("idle, window"), std::string::npos) << still_log;
  const rs::render::Image still = rs::render::readPng(dir + "/still.png");
  const rs::render::Image orbit = rs::render::readPng(dir + "/orbit.png");
  ASSERT_EQ(still.width, orbit.width);
  ASSERT_EQ(still.height, orbit.height);
  // The panels are the same; the robot in the viewport has moved: many pixels differ.
  std::size_t differing = 0;
  for (int y = 0; y < still.height; y += 2)
    for (int x = 0; x < still.width; x += 2) {
      const std::uint8_t* a = still.at(x, y);
      const std::uint8_t* b = orbit.at(x, y);
      if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 30) ++differing;
    }
  EXPECT_GT(differing, 500u);
}

}  // namespace
