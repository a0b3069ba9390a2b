// Rendering benchmarks (headless, OSMesa llvmpipe): a 1280×720 frame of the PUMA 560 with
// 4× multisampling (ms per frame, read-back included), the same without multisampling, a
// 1280×720 plot, and PNG encoding of a 1280×720 frame (libspng); the HR120 with both
// modules at the low level (meshes, gear trains, X-ray main links, legend): the renderer's frame,
// and the editor's whole 1280×720 frame (UI, viewport, composition) while the camera orbits,
// on the first still frame after it stops (the viewport redrawn in full with 4× MSAA), and idle.
#include "app/editor/document.hpp"
#include "app/editor/editor.hpp"
#include "app/render_scene.hpp"
#include "app/scene_loading.hpp"
#include "engine/solve/kinematics.hpp"
#include "render/camera.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"
#include "render/texture_target.hpp"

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
    rs::app::RenderSceneOptions o;
    o.color_by = rs::app::ColorBy::Level;
    o.legend = true;
    out.scene = rs::app::buildRenderScene(s.graph, s.model, data, meshes, o, warnings);
    out.camera = rs::render::fitCamera(rs::render::CameraPreset::Iso, rs::render::scenePoints(out.scene), 1280.0f / 720);
    return out;
  }();
  return f;
}

/// Renders a prepared frame at width × height (the first frame, with uploads, not timed).
void renderFrameAt(benchmark::State& state, const PumaFrame& f, int width, int height, int samples) {
  rs::render::Renderer* r = renderer();
  if (!r) {
    state.SkipWithError("no OSMesa context");
    return;
  }
  rs::render::RenderOptions o;
  o.width = width;
  o.height = height;
  o.samples = samples;
  benchmark::DoNotOptimize(r->render(f.scene, f.camera, o));
  for (auto _ : state) benchmark::DoNotOptimize(r->render(f.scene, f.camera, o));
  double triangles = 0, translucent = 0;
  for (const rs::render::Body& b : f.scene.bodies) {
    triangles += double(b.mesh->triangles());
    if (b.color.a < 1) translucent += double(b.mesh->triangles());
  }
  state.counters["triangles"] = triangles;
  state.counters["translucent"] = translucent;
}

void BM_RenderHr120Low1280x720Msaa4(benchmark::State& state) { renderFrame(state, hr120LowFrame(), 4); }
BENCHMARK(BM_RenderHr120Low1280x720Msaa4)->Unit(benchmark::kMillisecond);

// The editor's viewport at 1280×720 is about 650 × 650 px; while the camera moves it is drawn
// at half its width and height without multisampling.
void BM_RenderHr120LowViewportMoving(benchmark::State& state) { renderFrameAt(state, hr120LowFrame(), 325, 326, 0); }
BENCHMARK(BM_RenderHr120LowViewportMoving)->Unit(benchmark::kMillisecond);

void BM_RenderHr120LowViewportStill(benchmark::State& state) { renderFrameAt(state, hr120LowFrame(), 650, 652, 4); }
BENCHMARK(BM_RenderHr120LowViewportStill)->Unit(benchmark::kMillisecond);

/// The editor on the HR120 with base and wrist at the low level, headless at 1280×720 (as
/// `rstation edit --headless --set base=low --set wrist=low`), laid out by two frames.
struct EditorBench {
  rs::app::editor::Document doc;
  std::unique_ptr<rs::app::editor::Editor> editor;
  rs::render::TextureTarget target;
  int frames = 0;

  explicit EditorBench(rs::render::Renderer& r) {
    doc.open(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml");
    for (const char* module : {"base", "wrist"})
      doc.edit("low", [module](rs::Scene& sc) { rs::app::editor::findModule(sc, module)->level = rs::Level::Low; });
    rs::app::editor::EditorOptions eo;
    eo.show_frame_time = false;
    eo.autosave_seconds = 0;
    editor = std::make_unique<rs::app::editor::Editor>(doc, r, eo);
    target.resize(1280, 720, 0);
    frame({});
    frame({});
  }
  /// One whole frame: UI, the viewport when it must be drawn, composition, GL finished.
  void frame(const rs::app::editor::FrameInput& input) {
    editor->frame(1280, 720, 1.0 / 60.0, &input);
    target.bind();
    editor->draw();
    rs::render::finishDrawing();
    ++frames;
  }
  /// A left-button drag across the viewport, a step further each call: the camera orbits.
  rs::app::editor::FrameInput orbit() const {
    rs::app::editor::FrameInput in;
    if (const rs::app::editor::WidgetInfo* v = editor->widget("Viewport")) {
      in.mouse_x = 0.5f * (v->x0 + v->x1) + float(frames % 200) * 2.0f - 200.0f;
      in.mouse_y = 0.5f * (v->y0 + v->y1);
      in.mouse_down[0] = frames % 200 != 0;
    }
    return in;
  }
};

EditorBench* editorBench() {
  static std::unique_ptr<EditorBench> bench;
  if (!bench && renderer()) bench = std::make_unique<EditorBench>(*renderer());
  return bench.get();
}

void BM_EditorHr120LowOrbitFrame1280x720(benchmark::State& state) {
  EditorBench* b = editorBench();
  if (!b) return state.SkipWithError("no OSMesa context");
  for (auto _ : state) b->frame(b->orbit());
}
BENCHMARK(BM_EditorHr120LowOrbitFrame1280x720)->Unit(benchmark::kMillisecond);

void BM_EditorHr120LowFirstStillFrame1280x720(benchmark::State& state) {
  EditorBench* b = editorBench();
  if (!b) return state.SkipWithError("no OSMesa context");
  for (auto _ : state) {
    state.PauseTiming();
    // Two frames of a drag (the camera moves), then the mouse held still and released: that
    // frame redraws the viewport in full.
    rs::app::editor::FrameInput drag = b->orbit();
    drag.mouse_down[0] = true;
    b->frame(drag);
    drag = b->orbit();
    drag.mouse_down[0] = true;
    b->frame(drag);
    drag.mouse_down[0] = false;
    state.ResumeTiming();
    b->frame(drag);
  }
}
BENCHMARK(BM_EditorHr120LowFirstStillFrame1280x720)->Unit(benchmark::kMillisecond);

void BM_EditorHr120LowIdleFrame1280x720(benchmark::State& state) {
  EditorBench* b = editorBench();
  if (!b) return state.SkipWithError("no OSMesa context");
  for (auto _ : state) b->frame({});
}
BENCHMARK(BM_EditorHr120LowIdleFrame1280x720)->Unit(benchmark::kMillisecond);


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
