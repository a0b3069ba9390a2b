// Rendering benchmarks (headless, OSMesa llvmpipe): a 1280×720 frame of the PUMA 560 with
// 4× multisampling (ms per frame, read-back included), the same without multisampling, a
// 1280×720 plot, and PNG encoding of a 1280×720 frame (stb_image_write).
#include "app/render_scene.hpp"
#include "app/scene_loading.hpp"
#include "engine/solve/kinematics.hpp"
#include "render/camera.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace {

/// The process's context and renderer; null when no OSMesa context can be made.
rs::render::Renderer* renderer() {
  static std::unique_ptr<rs::render::OffscreenContext> context;
  static std::unique_ptr<rs::render::Renderer> r;
  static bool tried = false;
  if (!tried) {
    tried = true;
    try {
      context = std::make_unique<rs::render::OffscreenContext>();
      r = std::make_unique<rs::render::Renderer>();
    } catch (const std::exception&) {
      r.reset();
      context.reset();
    }
  }
  return r.get();
}

/// The PUMA at a fixed pose, its scene and a fitted iso camera.
struct PumaFrame {
  rs::render::Scene scene;
  rs::render::Camera camera;
};

const PumaFrame& pumaFrame() {
  static const PumaFrame f = [] {
    const rs::app::LoadedScene s =
        rs::app::loadCompiled(std::string(RSTATION_SOURCE_DIR) + "/scenes/puma560.yaml", {});
    rs::Data data(s.model);
    rs::VecX q(6);
    q << 0.3, -0.6, 0.8, 0.2, 0.5, 0.1;
    rs::forwardKinematics(s.model, data, q);
    rs::render::MeshCache meshes;
    std::vector<rs::Diagnostic> warnings;
    rs::app::RenderSceneOptions o;
    o.show_frames = true;
    PumaFrame out;
    out.scene = rs::app::buildRenderScene(s.graph, s.model, data, meshes, o, warnings);
    out.camera = rs::render::fitCamera(rs::render::CameraPreset::Iso, rs::render::scenePoints(out.scene), 1280.0f / 720);
    return out;
  }();
  return f;
}

/// Renders a prepared frame at 1280×720 (the first frame, with uploads, not timed).
void renderFrame(benchmark::State& state, const PumaFrame& f, int samples) {
  rs::render::Renderer* r = renderer();
  if (!r) {
    state.SkipWithError("no OSMesa context");
    return;
  }
  rs::render::RenderOptions o;
  o.width = 1280;
  o.height = 720;
  o.samples = samples;
  benchmark::DoNotOptimize(r->render(f.scene, f.camera, o));  // first frame: uploads, framebuffers
  for (auto _ : state) benchmark::DoNotOptimize(r->render(f.scene, f.camera, o));
}

/// The HR120 with every module at the low level (all gears, shafts and rotors drawn), at its
/// assembly configuration, with a fitted iso camera.
const PumaFrame& hr120LowFrame() {
  static const PumaFrame f = [] {
    const std::string path = std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml";
    const rs::LevelOverrides low{{"", rs::Level::Low}, {"base", rs::Level::Low}, {"wrist", rs::Level::Low}};
    const rs::app::LoadedScene s = rs::app::loadCompiled(path, low);
    rs::Data data(s.model);
    rs::forwardKinematics(s.model, data, s.model.q_init);
    rs::render::MeshCache meshes;
    std::vector<rs::Diagnostic> warnings;
    PumaFrame out;
    out.scene = rs::app::buildRenderScene(s.graph, s.model, data, meshes, {}, warnings);
    out.camera = rs::render::fitCamera(rs::render::CameraPreset::Iso, rs::render::scenePoints(out.scene), 1280.0f / 720);
    return out;
  }();
  return f;
}

void BM_RenderHr120Low1280x720Msaa4(benchmark::State& state) { renderFrame(state, hr120LowFrame(), 4); }
BENCHMARK(BM_RenderHr120Low1280x720Msaa4)->Unit(benchmark::kMillisecond);

void BM_RenderPuma1280x720Msaa4(benchmark::State& state) { renderFrame(state, pumaFrame(), 4); }
BENCHMARK(BM_RenderPuma1280x720Msaa4)->Unit(benchmark::kMillisecond);

void BM_RenderPuma1280x720NoMsaa(benchmark::State& state) { renderFrame(state, pumaFrame(), 0); }
BENCHMARK(BM_RenderPuma1280x720NoMsaa)->Unit(benchmark::kMillisecond);

void BM_RenderPlot1280x720(benchmark::State& state) {
  rs::render::Renderer* r = renderer();
  if (!r) {
    state.SkipWithError("no OSMesa context");
    return;
  }
  rs::render::Plot plot;
  plot.title = "benchmark";
  rs::render::Panel panel;
  panel.x = {"t", "s", {}, {}};
  panel.y = {"q", "rad", {}, {}};
  for (int k = 0; k < 6; ++k) {
    rs::render::Series s{"q" + std::to_string(k + 1), {}, {}, {}};
    for (int i = 0; i <= 1000; ++i) {
      s.x.push_back(i * 0.002);
      s.y.push_back(std::sin(i * 0.002 * (k + 1)));
    }
    panel.series.push_back(s);
  }
  plot.panels = {panel, panel};
  for (auto _ : state) benchmark::DoNotOptimize(r->renderPlot(plot, {1280, 720, 0}));
}
BENCHMARK(BM_RenderPlot1280x720)->Unit(benchmark::kMillisecond);

void BM_EncodePng1280x720(benchmark::State& state) {
  rs::render::Renderer* r = renderer();
  if (!r) {
    state.SkipWithError("no OSMesa context");
    return;
  }
  const PumaFrame& f = pumaFrame();
  rs::render::RenderOptions o;
  o.width = 1280;
  o.height = 720;
  const rs::render::Image img = r->render(f.scene, f.camera, o);
  const std::string path = "/tmp/rstation_bench_frame.png";
  for (auto _ : state) rs::render::writePng(img, path);
  std::remove(path.c_str());
}
BENCHMARK(BM_EncodePng1280x720)->Unit(benchmark::kMillisecond);

}  // namespace
