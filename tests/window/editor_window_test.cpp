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

#include <cstdlib>
#include <filesystem>
#include <memory>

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

}  // namespace
