// The renderer in a real window: a GLFW window with an OpenGL 3.3 core context (under Xvfb in
// CI, Mesa's llvmpipe behind GLX) draws the same frames as the headless OSMesa path. Run by
// CTest through xvfb-run; skipped with a message where no display can be opened.
#include "render_test_util.hpp"

#include "app/render_scene.hpp"
#include "app/scene_loading.hpp"
#include "engine/solve/kinematics.hpp"
#include "render/camera.hpp"
#include "render/context.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

namespace {

/// The process's window and its renderer, made on first use; null (with the reason) when
/// no window can be opened. 320 × 240, no multisampling in the window's own framebuffer.
struct WindowFixture {
  std::unique_ptr<rs::render::WindowContext> window;
  std::unique_ptr<rs::render::Renderer> renderer;
  std::string why, description;

  static WindowFixture& get() {
    static WindowFixture f = [] {
      WindowFixture w;
      ::setenv("GALLIUM_DRIVER", "llvmpipe", 0);
      if (!std::getenv("DISPLAY")) {
        w.why = "no DISPLAY (CTest runs this test through xvfb-run; install xvfb and xauth)";
        return w;
      }
      try {
        w.window = std::make_unique<rs::render::WindowContext>(320, 240, "RStation window test", 0, true);
        w.description = w.window->description();
        w.renderer = std::make_unique<rs::render::Renderer>();
      } catch (const std::exception& e) {
        w.why = e.what();
        w.renderer.reset();
        w.window.reset();
      }
      return w;
    }();
    return f;
  }
};

#define REQUIRE_WINDOW()                                                                        \
  do {                                                                                          \
    if (!WindowFixture::get().renderer) GTEST_SKIP() << "no window: " << WindowFixture::get().why; \
    if (WindowFixture::get().description.find("llvmpipe") == std::string::npos)                 \
      GTEST_SKIP() << "goldens are llvmpipe frames; this window's GL is " << WindowFixture::get().description; \
  } while (0)

/// The PUMA 560 at its assembly pose, as the puma560_iso golden shows it.
struct PumaFrame {
  rs::render::Scene scene;
  rs::render::Camera camera;
};

PumaFrame pumaIso() {
  const rs::app::LoadedScene s = rs::app::loadCompiled(std::string(RSTATION_SOURCE_DIR) + "/scenes/puma560.yaml", {});
  rs::Data data(s.model);
  rs::forwardKinematics(s.model, data, s.model.q_init);
  rs::render::MeshCache meshes;
  std::vector<rs::Diagnostic> warnings;
  PumaFrame f;
  f.scene = rs::app::buildRenderScene(s.graph, s.model, data, meshes, rs::app::RenderSceneOptions{}, warnings);
  f.camera = rs::render::fitCamera(rs::render::CameraPreset::Iso, rs::render::scenePoints(f.scene), 320.0f / 240.0f);
  return f;
}

TEST(Window, OpensAnOpenGl33CoreContext) {
  REQUIRE_WINDOW();
  int w = 0, h = 0;
  WindowFixture::get().window->framebufferSize(w, h);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 240);
  EXPECT_NE(WindowFixture::get().description.find("Core Profile"), std::string::npos) << WindowFixture::get().description;
}

// The offscreen path (render into the renderer's own framebuffers) inside the window's
// context gives the golden frame the OSMesa context gave.
TEST(Window, OffscreenFramesInTheWindowContextMatchTheHeadlessGolden) {
  REQUIRE_WINDOW();
  const PumaFrame f = pumaIso();
  rs::render::RenderOptions o;
  const rs::render::Image img = WindowFixture::get().renderer->render(f.scene, f.camera, o);
  const rs::test::SnapshotResult r = rs::test::compareSnapshot(
      "window_puma560_iso", rs::render::readPng(rs::test::goldenPath("puma560_iso")), img, rs::test::goldenFailureDir());
  EXPECT_TRUE(r.passed) << r.message;
}

// Drawing straight into the window's back buffer gives what the offscreen path gives at the
// same size without multisampling; the screenshot is left in the build tree to look at.
TEST(Window, DrawingIntoTheWindowEqualsTheOffscreenFrame) {
  REQUIRE_WINDOW();
  const PumaFrame f = pumaIso();
  rs::render::RenderOptions o;
  o.samples = 0;
  rs::render::Renderer& renderer = *WindowFixture::get().renderer;
  const rs::render::Image offscreen = renderer.render(f.scene, f.camera, o);
  rs::render::Image shown;
  for (int frame = 0; frame < 3; ++frame) {  // a few frames, as a window shows them
    renderer.draw(f.scene, f.camera, o);
    shown = renderer.readWindow(o.width, o.height);
    WindowFixture::get().window->swapBuffers();
    WindowFixture::get().window->pollEvents();
  }
  rs::render::writePng(shown, std::string(RSTATION_BINARY_DIR) + "/window_screenshot.png");
  const rs::test::SnapshotResult r =
      rs::test::compareSnapshot("window_draw_vs_offscreen", offscreen, shown, rs::test::goldenFailureDir());
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_FALSE(WindowFixture::get().window->shouldClose());
}

}  // namespace
