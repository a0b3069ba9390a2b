// `rstation edit` (see edit_command.hpp): the window loop (GLFW, the ImGui GLFW backend inside
// the editor) and the headless loop (OSMesa, scripted input), sharing the editor and renderer.
#include "app/edit_command.hpp"

#include "app/commands.hpp"
#include "app/editor/document.hpp"
#include "app/editor/editor.hpp"
#include "app/editor/script.hpp"
#include "app/scene_loading.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"
#include "render/texture_target.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <numeric>
#include <vector>

namespace rs::app {

namespace {

using Clock = std::chrono::steady_clock;

/// Parses "WIDTHxHEIGHT". Throws UsageError.
void parseSize(const std::string& text, int& w, int& h) {
  const auto x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    w = std::stoi(text.substr(0, x));
    h = std::stoi(text.substr(x + 1));
  } catch (const std::exception&) {
    throw UsageError("--size: expected WIDTHxHEIGHT, got '" + text + "'");
  }
  if (w < 320 || h < 240 || w > 8192 || h > 8192) throw UsageError("--size: from 320x240 to 8192x8192, got " + text);
}

/// Prints frame-time statistics: mean, median, 95th percentile, frames per second.
void reportFps(std::ostream& out, std::vector<double> seconds, int w, int h, const std::string& where) {
  if (seconds.empty()) return;
  const double mean = std::accumulate(seconds.begin(), seconds.end(), 0.0) / double(seconds.size());
  std::sort(seconds.begin(), seconds.end());
  const double median = seconds[seconds.size() / 2];
  const double p95 = seconds[std::min(seconds.size() - 1, seconds.size() * 95 / 100)];
  out << "frames: " << seconds.size() << " at " << w << "x" << h << " (" << where << ")\n"
      << "frame time: mean " << mean * 1e3 << " ms, median " << median * 1e3 << " ms, p95 " << p95 * 1e3 << " ms\n"
      << "fps: " << 1.0 / mean << " (mean), " << 1.0 / median << " (median)\n";
}

/// Prints why the scene did not open (the editor lists the same in its Errors panel).
void printLoadErrors(const editor::Document& doc, std::ostream& err) {
  for (const Diagnostic& d : doc.loadErrors()) err << "rstation: error: " << d.str() << "\n";
}

/// Sets the levels `--set` names, one undoable edit each. Throws UsageError for a module the
/// scene does not have.
void applyLevelSets(editor::Document& doc, const std::vector<std::string>& sets) {
  if (sets.empty() || !doc.hasScene()) return;
  for (const auto& [path, level] : parseLevelSets(sets)) {
    if (!editor::findModule(*doc.scene(), path)) throw UsageError("--set: the scene has no module '" + path + "'");
    const Level l = level;
    const std::string where = path;
    doc.edit("set " + (where.empty() ? std::string("the scene") : where) + " to the " + toString(l) + " level",
             [where, l](Scene& sc) { editor::findModule(sc, where)->level = l; });
  }
}

/// Frame k of `--orbit`: a slow left-button drag across the viewport, every 200 frames a sweep
/// of up to 400 px (at most 80 % of the viewport's width, so that it never leaves it) with the
/// button released on the first, so that the camera moves every frame.
editor::FrameInput orbitDrag(const editor::Editor& ed, int k) {
  editor::FrameInput input;
  if (const editor::WidgetInfo* v = ed.widget("Viewport")) {
    const float step = std::min(2.0f, 0.8f * (v->x1 - v->x0) / 200.0f);  // px a frame
    input.mouse_x = 0.5f * (v->x0 + v->x1) + (float(k % 200) - 100.0f) * step;
    input.mouse_y = 0.5f * (v->y0 + v->y1);
    input.mouse_down[0] = k % 200 != 0;
  }
  return input;
}

int runHeadless(const EditOptions& o, int w, int h, std::ostream& out, std::ostream& err) {
  std::vector<editor::ScriptCommand> script;
  if (!o.script.empty()) script = editor::loadScript(o.script);
  render::OffscreenContext context;
  render::Renderer renderer;
  editor::Document doc;
  if (!o.scene.empty() && !doc.open(o.scene)) printLoadErrors(doc, err);
  applyLevelSets(doc, o.sets);
  editor::EditorOptions eo;
  eo.show_frame_time = false;  // frames are compared with goldens: no changing text
  eo.autosave_seconds = 0;
  eo.viewport_samples = o.samples;
  editor::Editor ed(doc, renderer, eo);
  render::TextureTarget target;
  target.resize(w, h, 0);
  auto frame = [&](const editor::FrameInput& input) {
    ed.frame(w, h, 1.0 / 60.0, &input);
    target.bind();
    ed.draw();
  };
  editor::ScriptHost host;
  host.screenshot = [&](const std::string& path) { render::writePng(target.read(), path); };
  // Two frames to lay the panels out before any input.
  frame({});
  frame({});
  int status = kDone;
  if (!script.empty()) {
    editor::ScriptRunner runner(std::move(script));
    editor::FrameInput input;
    while (runner.next(ed, input, host)) frame(input);
    if (!runner.failure().empty()) {
      err << "rstation: error: script step failed: " << runner.failure() << "\n";
      status = kAnalysisFailed;
    } else {
      out << "script: " << o.script << ": done, " << runner.expectationsMet() << " expectation(s) met\n";
    }
  }
  std::vector<double> times;
  for (int k = 0; k < o.frames; ++k) {
    const editor::FrameInput input = o.orbit ? orbitDrag(ed, k) : editor::FrameInput{};
    const auto start = Clock::now();
    ed.frame(w, h, 1.0 / 60.0, &input);
    target.bind();
    ed.draw();
    render::finishDrawing();
    times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  if (!o.screenshot.empty()) {
    render::writePng(target.read(), o.screenshot);
    out << "wrote " << o.screenshot << "\n";
  }
  if (o.report_fps)
    reportFps(out, times, w, h,
              std::string(o.orbit ? "orbiting, " : "idle, ") + "headless, OSMesa " + context.description());
  out << "status: " << ed.status() << "\n";
  return status;
}

int runWindow(const EditOptions& o, int w, int h, std::ostream& out, std::ostream& err) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
    err << "rstation: error: no display to open a window on (use --headless, or run under xvfb-run)\n";
    return kBadInput;
  }
  std::vector<editor::ScriptCommand> script;
  if (!o.script.empty()) script = editor::loadScript(o.script);
  // No multisampling in the window's framebuffer: it holds the panels, which ImGui smooths
  // itself, and the viewport's picture, drawn with its own samples (--samples); 4× MSAA there
  // cost a third of an orbiting frame under llvmpipe.
  render::WindowContext window(w, h, "RStation" + (o.scene.empty() ? std::string() : " — " + o.scene), 0, true);
  render::Renderer renderer;
  editor::Document doc;
  if (!o.scene.empty() && !doc.open(o.scene)) printLoadErrors(doc, err);
  applyLevelSets(doc, o.sets);
  editor::EditorOptions eo;
  eo.glfw_window = window.nativeHandle();
  eo.viewport_samples = o.samples;
  editor::Editor ed(doc, renderer, eo);
  auto* glfw_window = static_cast<GLFWwindow*>(window.nativeHandle());
  int status = kDone;
  if (!script.empty()) {
    // The script drives the window frame by frame instead of GLFW's input (as a person would,
    // through the same widgets); the window shows every frame.
    editor::ScriptHost host;
    host.screenshot = [&](const std::string& path) {
      int sw = w, sh = h;
      window.framebufferSize(sw, sh);
      render::writePng(renderer.readWindow(sw, sh), path);
    };
    editor::ScriptRunner runner(std::move(script));
    editor::FrameInput input;
    for (int warm = 0; warm < 2; ++warm) {
      ed.frame(w, h, 1.0 / 60.0, &input);
      render::bindWindowFramebuffer(w, h);
      ed.draw();
      window.swapBuffers();
    }
    while (runner.next(ed, input, host)) {
      window.pollEvents();
      int sw = w, sh = h;
      window.framebufferSize(sw, sh);
      ed.frame(sw, sh, 1.0 / 60.0, &input);
      render::bindWindowFramebuffer(sw, sh);
      ed.draw();
      window.swapBuffers();
    }
    if (!runner.failure().empty()) {
      err << "rstation: error: script step failed: " << runner.failure() << "\n";
      status = kAnalysisFailed;
    } else {
      out << "script: " << o.script << ": done, " << runner.expectationsMet() << " expectation(s) met\n";
    }
    if (o.frames <= 0) {
      out << "status: " << ed.status() << "\n";
      return status;
    }
  }
  std::vector<double> times;
  auto last = Clock::now();
  int fbw = w, fbh = h;
  for (int k = 0; o.frames <= 0 || k < o.frames; ++k) {
    window.pollEvents();
    if (window.shouldClose()) {
      glfwSetWindowShouldClose(glfw_window, GLFW_FALSE);
      ed.requestQuit();
    }
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    window.framebufferSize(fbw, fbh);
    // --orbit drags the viewport as the headless loop does, in place of the window's own input
    // (a benchmark: with --frames 0 the window stays the designer's, whose input it reads).
    const bool orbiting = o.orbit && o.frames > 0;
    const editor::FrameInput input = orbitDrag(ed, k);
    ed.frame(fbw, fbh, dt, orbiting ? &input : nullptr);
    render::bindWindowFramebuffer(fbw, fbh);
    ed.draw();
    if (o.frames > 0 && k == o.frames - 1 && !o.screenshot.empty()) {
      render::writePng(renderer.readWindow(fbw, fbh), o.screenshot);
      out << "wrote " << o.screenshot << "\n";
    }
    window.swapBuffers();
    if (k > 0) times.push_back(dt);
    if (ed.quitConfirmed()) break;
  }
  if (o.report_fps)
    reportFps(out, times, fbw, fbh, std::string(o.orbit && o.frames > 0 ? "orbiting, " : "idle, ") + "window, " + window.description());
  return status;
}

}  // namespace

int runEdit(const EditOptions& o, std::ostream& out, std::ostream& err) {
  return runReportingErrors(err, [&]() -> int {
    int w = 0, h = 0;
    parseSize(o.size, w, h);
    if (o.frames < 0) throw UsageError("--frames must not be negative");
    try {
      return o.headless ? runHeadless(o, w, h, out, err) : runWindow(o, w, h, out, err);
    } catch (const editor::ScriptError& e) {
      throw UsageError(e.what());
    } catch (const render::ContextError& e) {
      err << "rstation: error: " << e.what() << "\n";
      return kBadInput;
    }
  }, kAnalysisFailed);
}

}  // namespace rs::app
