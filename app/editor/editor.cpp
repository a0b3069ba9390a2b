// The workbench UI (see editor.hpp): the frame loop and the wiring of its panels.
//
// Index
//   [SECTION] Impl      the widget registry, the selection, edits; the panels and their hosts
//   [SECTION] Editor    the public class: ImGui set-up, the frame (input, layout, drawing)
//
// The panels, each in its own file:
//   main_menu       the menu bar, its shortcuts, the open / save / export dialogs and prompts
//   tree_panel      the assembly tree (structure_actions: its context menus and dialogs)
//   inspector_panel the selected element's properties and the joint sliders (inspector_fields)
//   viewport        the rendered scene, orbit / pan / zoom, picking, the IK drag
//   scene_view      the view state under them: the compiled scene shown, the pose, the IK target
//   dynamics_panel  Analyse › Run dynamics and the torque plot
//   analysis_panel  the other Analyse tools (sizing_panel: Size actuators)
//   status_bar      the status bar and the Errors panel
#include "app/editor/editor.hpp"

#include "app/editor/analysis_panel.hpp"
#include "app/editor/dynamics_panel.hpp"
#include "app/editor/inspector_panel.hpp"
#include "app/editor/main_menu.hpp"
#include "app/editor/scene_view.hpp"
#include "app/editor/status_bar.hpp"
#include "app/editor/structure_actions.hpp"
#include "app/editor/tree_panel.hpp"
#include "app/editor/viewport.hpp"
#include "render/renderer.hpp"
#include "render/texture_target.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>

namespace rs::app::editor {

namespace {

constexpr const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Glyphs of the editor's font: Latin-1, Greek, general punctuation, arrows, the minus sign.
const ImWchar* glyphRanges() {
  static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x205E, 0x2190, 0x21FF, 0x2212, 0x2212, 0};
  return ranges;
}

}  // namespace

// ----------------------------------------------------------------------------------------
// [SECTION] Impl
// ----------------------------------------------------------------------------------------

struct Editor::Impl {
  Document& doc;
  render::Renderer& renderer;
  EditorOptions options;
  ImGuiContext* context = nullptr;
  bool glfw = false;

  // Widgets of the frame being built, then of the last frame.
  std::map<std::string, WidgetInfo> building, widgets;
  std::string reveal_name;

  Selection selection;
  bool show_plots = true;
  double frame_seconds = 0;
  double since_autosave = 0;

  StatusBar status_bar{StatusBarHost{[this](const std::string& n, std::string t) { record(n, std::move(t)); },
                                     [this] { return modelSummary(); }, [this] { return dynamics->running(); },
                                     options.show_frame_time}};
  /// The compiled scene shown, the pose, the IK target (scene_view.hpp).
  SceneView view{SceneViewHost{doc, [this](std::string t, bool error) { setStatus(std::move(t), error); },
                               [this] { inspector->clearFields(); }}};
  /// Context menus, structural dialogs, ctrl+click multi-selection, closed file modules.
  StructureActions structure{doc, [this](const std::string& n, std::string t) { record(n, std::move(t)); },
                             [this](std::string t, bool error) { setStatus(std::move(t), error); }};
  std::unique_ptr<TreePanel> tree;            ///< the assembly tree (tree_panel.hpp)
  std::unique_ptr<InspectorPanel> inspector;  ///< the inspector and the joint sliders (inspector_panel.hpp)
  std::unique_ptr<Viewport> viewport;         ///< the rendered scene (viewport.hpp)
  std::unique_ptr<DynamicsPanel> dynamics;    ///< Analyse › Run dynamics, the Plots panel (dynamics_panel.hpp)
  std::unique_ptr<AnalysisPanel> analysis;    ///< the other Analyse tools and Export writers (analysis_panel.hpp)
  std::unique_ptr<MainMenu> menu;             ///< the menu bar and its dialogs (main_menu.hpp)

  Impl(Document& d, render::Renderer& r, const EditorOptions& o) : doc(d), renderer(r), options(o) {}

  void setStatus(std::string text, bool error = false) { status_bar.set(std::move(text), error); }

  // ---- widget registry ----------------------------------------------------------------

  /// Registers the last item under `name` with the text it shows.
  void record(const std::string& name, std::string text = {}) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    WidgetInfo w{a.x, a.y, b.x, b.y, ImGui::IsItemVisible(), std::move(text)};
    building[name] = std::move(w);
    if (name == reveal_name) {
      ImGui::SetScrollHereY(0.5f);
      reveal_name.clear();
    }
  }
  /// Registers a rectangle that is not the last item (menu headers).
  void recordRect(const std::string& name, float x0, float y0, float x1, float y1, std::string text = {}) {
    building[name] = WidgetInfo{x0, y0, x1, y1, true, std::move(text)};
  }

  // ---- selection and edits ------------------------------------------------------------

  std::string selectedLinkName() const {
    if (selection.kind != Selection::Kind::Link && selection.kind != Selection::Kind::Port) return "";
    return prefixOf(selection.module) + selection.name;
  }

  void select(const Selection& s) {
    if (s == selection) return;
    selection = s;
    inspector->clearFields();
    view.markStale();
  }

  /// Poses the view's scene when it is stale (fitting the camera when a fit is pending) and gives it.
  const render::Scene& poseScene() {
    if (view.pose(selectedLinkName(), tree->visibility(), *analysis)) viewport->fitIfPending(view.scene());
    return view.scene();
  }

  /// Shows the IK target at the selected link's (or port's) tool frame, or the model's default one.
  void startIk() {
    view.startIk(selectedLinkName(), selection.kind == Selection::Kind::Port ? selection.port : "");
  }

  /// Applies an edit through the document and reports it in the status bar: "" when applied,
  /// else why it was refused.
  std::string applyEdit(const std::string& what, const std::function<void(Scene&)>& change) {
    const std::string error = doc.edit(what, change);
    if (!error.empty()) {
      setStatus(what + ": " + error, true);
      return error;
    }
    if (!doc.compileErrors().empty())
      setStatus(what + "; the scene does not compile: " + doc.compileErrors().front().str(), true);
    else
      setStatus(what);
    return error;
  }

  /// A file was opened: nothing selected, no field typed in, the camera fitted again, no results.
  void opened() {
    selection = {};
    inspector->clearFields();
    viewport->refit();
    dynamics->clear();
  }

  /// "8 links, 6 coordinates, 0 gear loops" of the compiled model ("" when none compiled).
  std::string modelSummary() const {
    const auto c = doc.compiled();
    if (!c) return "";
    return std::to_string(c->model.nlinks - 1) + " links, " + std::to_string(c->model.nq) + " coordinates, " +
           std::to_string(c->model.ngear) + " gear loops";
  }

  /// The Errors panel: the problems of a file that did not open, else of a scene that does not compile.
  void errors(float x, float y, float w, float h) {
    const bool load_failed = !doc.loadErrors().empty();
    std::vector<std::string> messages;
    for (const Diagnostic& d : load_failed ? doc.loadErrors() : doc.compileErrors()) messages.push_back(d.str());
    errorsPanel(load_failed, messages, [this](const std::string& n, std::string t) { record(n, std::move(t)); }, x, y,
                w, h);
  }

  void applyInput(int width, int height, double dt, const FrameInput& in);
};

/// The headless frame's input as ImGui's (what the GLFW backend would have set).
void Editor::Impl::applyInput(int width, int height, double dt, const FrameInput& in) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = static_cast<float>(dt > 0 ? dt : 1.0 / 60.0);
  io.MousePos = ImVec2(in.mouse_x, in.mouse_y);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.mouse_down[b];
  io.MouseWheel = in.wheel;
  io.KeyCtrl = in.ctrl;
  io.KeyShift = in.shift;
  io.KeyAlt = in.alt;
  io.KeySuper = false;
  std::fill(std::begin(io.KeysDown), std::end(io.KeysDown), false);
  for (int k : in.keys_down)
    if (k >= 0 && k < 512) io.KeysDown[k] = true;
  for (char32_t c : in.text) io.AddInputCharacter(static_cast<unsigned>(c));
}

// ----------------------------------------------------------------------------------------
// [SECTION] Editor
// ----------------------------------------------------------------------------------------

Editor::Editor(Document& document, render::Renderer& renderer, const EditorOptions& options)
    : impl_(std::make_unique<Impl>(document, renderer, options)) {
  Impl& m = *impl_;
  auto record = [&m](const std::string& name, std::string text) { m.record(name, std::move(text)); };
  auto record_rect = [&m](const std::string& name, float x0, float y0, float x1, float y1, std::string text) {
    m.recordRect(name, x0, y0, x1, y1, std::move(text));
  };
  auto status = [&m](std::string text, bool error) { m.setStatus(std::move(text), error); };
  auto restore_context = [&m] { ImGui::SetCurrentContext(m.context); };
  m.analysis = std::make_unique<AnalysisPanel>(AnalysisHost{
      document, renderer, record, status, restore_context,
      [&m](const std::string& path, const std::string& element) { return m.structure.readOnlyReason(path, element); }});
  m.tree = std::make_unique<TreePanel>(TreeHost{
      document, m.structure, record, [&m]() -> const Selection& { return m.selection; },
      [&m](const Selection& s) { m.select(s); },
      [&m](const std::string& what, const std::function<void(Scene&)>& change) { m.applyEdit(what, change); },
      [&m] { m.view.markStale(); }});
  m.inspector = std::make_unique<InspectorPanel>(InspectorHost{
      document, m.structure, m.view, record, status, [&m]() -> const Selection& { return m.selection; },
      [&m](const Selection& s) { m.select(s); },
      [&m](const std::string& what, const std::function<void(Scene&)>& change) { return m.applyEdit(what, change); }});
  m.viewport = std::make_unique<Viewport>(ViewportHost{
      document, renderer, m.view, record, record_rect, status, [&m] { return m.selectedLinkName(); },
      [&m](const Selection& s) { m.select(s); }, [&m]() -> const render::Scene& { return m.poseScene(); },
      restore_context, options.viewport_samples});
  m.dynamics = std::make_unique<DynamicsPanel>(DynamicsHost{document, renderer, record, status, restore_context});
  m.menu = std::make_unique<MainMenu>(MainMenuHost{
      document, m.view, *m.viewport, *m.dynamics, *m.analysis, m.show_plots, record, record_rect, status,
      [&m] { return m.selectedLinkName(); }, [&m] { m.startIk(); }, [&m] { m.opened(); }});
  m.context = ImGui::CreateContext();
  ImGui::SetCurrentContext(m.context);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is fixed; nothing written next to the scene
  io.LogFilename = nullptr;
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0;
  style.FrameRounding = 2;
  std::error_code ec;
  if (std::filesystem::exists(kFont, ec)) {
    ImFontConfig config;
    config.OversampleH = 2;
    io.Fonts->AddFontFromFileTTF(kFont, 15.0f, &config, glyphRanges());
  } else {
    io.Fonts->AddFontDefault();
  }
  if (options.glfw_window) {
    m.glfw = true;
    if (!ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(options.glfw_window), true)) {
      ImGui::DestroyContext(m.context);
      throw std::runtime_error("cannot start the ImGui GLFW backend");
    }
  } else {
    // Headless: keys arrive as GLFW codes (key::), mapped as the GLFW backend maps them.
    io.KeyMap[ImGuiKey_Tab] = key::Tab;
    io.KeyMap[ImGuiKey_LeftArrow] = key::Left;
    io.KeyMap[ImGuiKey_RightArrow] = key::Right;
    io.KeyMap[ImGuiKey_UpArrow] = key::Up;
    io.KeyMap[ImGuiKey_DownArrow] = key::Down;
    io.KeyMap[ImGuiKey_PageUp] = key::PageUp;
    io.KeyMap[ImGuiKey_PageDown] = key::PageDown;
    io.KeyMap[ImGuiKey_Home] = key::Home;
    io.KeyMap[ImGuiKey_End] = key::End;
    io.KeyMap[ImGuiKey_Insert] = key::Insert;
    io.KeyMap[ImGuiKey_Delete] = key::Delete;
    io.KeyMap[ImGuiKey_Backspace] = key::Backspace;
    io.KeyMap[ImGuiKey_Space] = key::Space;
    io.KeyMap[ImGuiKey_Enter] = key::Enter;
    io.KeyMap[ImGuiKey_Escape] = key::Escape;
    io.KeyMap[ImGuiKey_KeyPadEnter] = key::KeypadEnter;
    io.KeyMap[ImGuiKey_A] = 'A';
    io.KeyMap[ImGuiKey_C] = 'C';
    io.KeyMap[ImGuiKey_V] = 'V';
    io.KeyMap[ImGuiKey_X] = 'X';
    io.KeyMap[ImGuiKey_Y] = 'Y';
    io.KeyMap[ImGuiKey_Z] = 'Z';
    io.ConfigInputTextCursorBlink = false;  // scripted frames stay repeatable
  }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    if (m.glfw) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(m.context);
    throw std::runtime_error("cannot start the ImGui OpenGL3 backend");
  }
  if (!document.hasScene() && !document.loadErrors().empty())
    m.setStatus("cannot open " + document.path() + ": " + std::to_string(document.loadErrors().size()) +
                    " error(s), listed in Errors",
                true);
  else if (document.hasScene()) {
    m.setStatus("opened " + document.path());
    if (document.hasRecoverableAutosave()) m.menu->offerRecovery();
  }
}

Editor::~Editor() {
  Impl& m = *impl_;
  m.dynamics.reset();  // waits for its job; frees its texture while the GL context is current
  ImGui::SetCurrentContext(m.context);
  m.analysis.reset();  // waits for its jobs; frees its texture while the GL context is current
  ImGui_ImplOpenGL3_Shutdown();
  if (m.glfw) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(m.context);
}

void Editor::frame(int width, int height, double dt, const FrameInput* input) {
  Impl& m = *impl_;
  const auto start = std::chrono::steady_clock::now();
  ImGui::SetCurrentContext(m.context);
  if (m.dynamics->update()) m.show_plots = true;
  m.view.sync();
  if (m.analysis->update(dt, m.view.shown(), m.view.q())) m.view.markStale();
  if (m.options.autosave_seconds > 0 && m.doc.dirty()) {
    m.since_autosave += dt;
    if (m.since_autosave >= m.options.autosave_seconds) {
      m.since_autosave = 0;
      const std::string error = m.doc.autosave();
      if (!error.empty()) m.setStatus("autosave failed: " + error, true);
    }
  }
  if (m.glfw && !input)  // a window takes its input from GLFW, unless a script drives it
    ImGui_ImplGlfw_NewFrame();
  else
    m.applyInput(width, height, dt, input ? *input : FrameInput{});
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  m.building.clear();

  // Layout: menu bar, tree on the left, inspector on the right, viewport (and plots) between,
  // status bar at the bottom.
  const float W = ImGui::GetIO().DisplaySize.x, H = ImGui::GetIO().DisplaySize.y;
  m.menu->draw();
  const float top = ImGui::GetFrameHeight();
  const float status_h = ImGui::GetFrameHeight() + 4;
  const float body_h = std::max(50.0f, H - top - status_h);
  const float tree_w = std::clamp(W * 0.24f, 250.0f, 360.0f), inspector_w = std::clamp(W * 0.25f, 220.0f, 380.0f);
  const float centre_x = tree_w, centre_w = std::max(50.0f, W - tree_w - inspector_w);
  const bool plots = m.show_plots && (m.dynamics->running() || m.dynamics->hasResult());
  const bool tools = m.analysis->visible();
  const float viewport_h = plots || tools ? std::floor(body_h * 0.55f) : body_h;
  const float plots_w = tools ? std::floor(centre_w * 0.5f) : centre_w;
  m.tree->draw(0, top, tree_w, body_h);
  m.inspector->draw(W - inspector_w, top, inspector_w, body_h);
  m.viewport->draw(centre_x, top, centre_w, viewport_h);
  m.view.stepIk();
  if (plots) m.dynamics->draw(centre_x, top + viewport_h, plots_w, body_h - viewport_h);
  if (tools && m.analysis->panel(plots ? centre_x + plots_w : centre_x, top + viewport_h, plots ? centre_w - plots_w : centre_w,
                                 body_h - viewport_h, m.view.shown(), m.view.q()))
    m.view.markStale();
  m.errors(centre_x + 16, top + 16, centre_w - 32, std::min(viewport_h - 32, 260.0f));
  m.status_bar.draw(H - status_h, W, status_h, m.frame_seconds);
  m.menu->dialogs();
  m.structure.dialogs();
  m.menu->shortcuts();
  ImGui::Render();
  m.widgets.swap(m.building);
  m.viewport->render();
  ImGui::SetCurrentContext(m.context);
  m.frame_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void Editor::draw() {
  ImGui::SetCurrentContext(impl_->context);
  render::clearFramebuffer(render::Color{0.94f, 0.94f, 0.95f, 1});
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

const std::map<std::string, WidgetInfo>& Editor::widgets() const { return impl_->widgets; }

const WidgetInfo* Editor::widget(const std::string& name) const {
  const auto it = impl_->widgets.find(name);
  return it == impl_->widgets.end() ? nullptr : &it->second;
}

void Editor::reveal(const std::string& name) { impl_->reveal_name = name; }

bool Editor::busy() const { return impl_->dynamics->busy() || impl_->analysis->busy(); }

const VecX& Editor::pose() const { return impl_->view.q(); }

const AnalysisPanel& Editor::analysis() const { return *impl_->analysis; }

const IkDrag& Editor::ikTarget() const { return impl_->view.ik(); }

std::string Editor::status() const { return impl_->status_bar.text(); }

std::string Editor::selectedLink() const { return impl_->selectedLinkName(); }

std::vector<std::string> Editor::drawnBodies() const {
  std::vector<std::string> names;
  for (const render::Body& b : impl_->view.scene().bodies) names.push_back(b.name);
  return names;
}

const render::Scene& Editor::viewScene() const { return impl_->view.scene(); }

int Editor::plotPanels() const { return impl_->dynamics->panels(); }

void Editor::requestQuit() { impl_->menu->requestQuit(); }

bool Editor::quitConfirmed() const { return impl_->menu->quitConfirmed(); }

}  // namespace rs::app::editor
