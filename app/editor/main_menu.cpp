// The editor's main menu and its dialogs (see main_menu.hpp).
//
// Index
//   [SECTION] Actions   undo, redo, open, save (the save plan and its choices)
//   [SECTION] Menus     the menu bar and its shortcuts
//   [SECTION] Dialogs   the path dialog, the save dialog, the unsaved-changes and recovery prompts
#include "app/editor/main_menu.hpp"

#include "app/editor/analysis_panel.hpp"
#include "app/editor/dynamics_panel.hpp"
#include "app/editor/scene_view.hpp"
#include "app/editor/viewport.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace rs::app::editor {

MainMenu::MainMenu(MainMenuHost host) : host_(std::move(host)) {}

// ----------------------------------------------------------------------------------------
// [SECTION] Actions
// ----------------------------------------------------------------------------------------

void MainMenu::undo() {
  const std::string what = host_.doc.undoLabel();
  if (host_.doc.undo()) setStatus("undid: " + what);
}

void MainMenu::redo() {
  const std::string what = host_.doc.redoLabel();
  if (host_.doc.redo()) setStatus("redid: " + what);
}

void MainMenu::save() {
  if (host_.doc.path().empty()) return openDialog(Dialog::SaveAs);
  planSaveFiles(host_.doc.path(), false);
}

/// Plans saving to `path`. A plain save that writes only the scene file goes ahead; else
/// (and always when `ask`, Save As) the save dialog lists the files and asks where changed
/// included files go, defaulting to a new file for each.
void MainMenu::planSaveFiles(const std::string& path, bool ask) {
  try {
    save_plan_ = host_.doc.planSave(path);
  } catch (const std::exception& e) {
    return setStatus(std::string("save failed (nothing written): ") + e.what(), true);
  }
  save_choices_.clear();
  bool others = false;
  for (const PlannedFile& f : save_plan_.files) {
    if (f.needs_decision)
      save_choices_.push_back({f.owner, f.kind == PlannedFile::Kind::Motion, false, f.suggested, f.original});
    others = others || (f.kind != PlannedFile::Kind::Top && f.state != PlannedFile::State::Unchanged);
  }
  if (!ask && !others) return finishSave(path, {});
  save_files_path_ = path;
  replanSaveFiles();
  save_files_opening_ = true;
}

/// The dialog's choices as save options.
SaveOptions MainMenu::saveChoices() const {
  SaveOptions o;
  for (const SaveChoice& c : save_choices_) {
    if (c.overwrite)
      (c.motion ? o.overwrite_motions : o.overwrite_modules).insert(c.owner);
    else
      (c.motion ? o.motion_files : o.module_files)[c.owner] = c.file;
  }
  return o;
}

void MainMenu::replanSaveFiles() {
  save_files_error_.clear();
  try {
    save_plan_ = host_.doc.planSave(save_files_path_, saveChoices());
  } catch (const std::exception& e) {
    save_files_error_ = e.what();
  }
}

void MainMenu::finishSave(const std::string& path, const SaveOptions& options) {
  const std::string error = host_.doc.saveAs(path, options);
  if (error.empty())
    setStatus("saved " + host_.doc.path());
  else
    setStatus("save failed (nothing written): " + error, true);
  if (error.empty() && pending_ == Pending::Quit) quit_confirmed_ = true;
}

void MainMenu::openDialog(Dialog d) {
  dialog_ = d;
  dialog_opening_ = true;
  dialog_path_ = d == Dialog::ExportPng      ? "view.png"
                 : d == Dialog::ExportPlots  ? "torques.png"
                 : d == Dialog::ExportCsv    ? "dynamics.csv"
                 : d == Dialog::ExportReport ? "report"
                                             : host_.doc.path();
}

/// Open…: the path dialog, after the unsaved-changes prompt when there are unsaved changes.
void MainMenu::requestOpen() {
  if (host_.doc.dirty()) {
    pending_ = Pending::Open;
    prompt_opening_ = true;
  } else {
    openDialog(Dialog::Open);
  }
}

/// Opens `path` into the document; on failure the errors are listed and nothing is lost.
void MainMenu::openFile(const std::string& path) {
  if (host_.doc.open(path)) {
    host_.opened();
    setStatus("opened " + path);
    if (host_.doc.hasRecoverableAutosave()) recover_opening_ = true;
  } else {
    setStatus("cannot open " + path + ": " + std::to_string(host_.doc.loadErrors().size()) +
                  " error(s), listed in Errors",
              true);
  }
}

// ----------------------------------------------------------------------------------------
// [SECTION] Menus
// ----------------------------------------------------------------------------------------

/// BeginMenu, registering its header's rectangle under `name`.
bool MainMenu::beginMenu(const char* label, const std::string& name, bool enabled) {
  const ImVec2 pos = ImGui::GetCursorScreenPos();
  const ImVec2 size = ImGui::CalcTextSize(label);
  host_.record_rect(name, pos.x, pos.y, pos.x + size.x, pos.y + std::max(size.y, ImGui::GetTextLineHeight()), label);
  return ImGui::BeginMenu(label, enabled);
}

/// MenuItem, registered under `name`.
bool MainMenu::menuItem(const char* label, const std::string& name, const char* shortcut, bool selected, bool enabled) {
  const bool clicked = ImGui::MenuItem(label, shortcut, selected, enabled);
  record(name, label);
  return clicked;
}

/// Button, registered under `name`.
bool MainMenu::button(const char* label, const std::string& name) {
  const bool clicked = ImGui::Button(label);
  record(name, label);
  return clicked;
}

void MainMenu::draw() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (beginMenu("File", "Menu/File")) {
    if (menuItem("Open…", "Menu/File/Open", "Ctrl+O")) requestOpen();
    if (menuItem("Save", "Menu/File/Save", "Ctrl+S", false, host_.doc.hasScene())) save();
    if (menuItem("Save As…", "Menu/File/Save As", "Ctrl+Shift+S", false, host_.doc.hasScene())) openDialog(Dialog::SaveAs);
    ImGui::Separator();
    if (menuItem("Export view as PNG…", "Menu/File/Export PNG", nullptr, false, host_.doc.hasScene()))
      openDialog(Dialog::ExportPng);
    ImGui::Separator();
    if (menuItem("Quit", "Menu/File/Quit", "Ctrl+Q")) quit_requested_ = true;
    ImGui::EndMenu();
  }
  if (beginMenu("Edit", "Menu/Edit")) {
    const std::string undo_label = host_.doc.canUndo() ? "Undo " + host_.doc.undoLabel() : std::string("Undo");
    const std::string redo_label = host_.doc.canRedo() ? "Redo " + host_.doc.redoLabel() : std::string("Redo");
    if (menuItem((undo_label + "###undo").c_str(), "Menu/Edit/Undo", "Ctrl+Z", false, host_.doc.canUndo())) undo();
    if (menuItem((redo_label + "###redo").c_str(), "Menu/Edit/Redo", "Ctrl+Y", false, host_.doc.canRedo())) redo();
    ImGui::EndMenu();
  }
  if (beginMenu("View", "Menu/View")) {
    ViewOptions& opt = host_.view.options();
    if (menuItem("Colour by level", "Menu/View/Colour by level", nullptr, opt.color_by == ColorBy::Level)) {
      opt.color_by = ColorBy::Level;
      host_.view.rebuildShapes();
    }
    if (menuItem("Colour by module", "Menu/View/Colour by module", nullptr, opt.color_by == ColorBy::Module)) {
      opt.color_by = ColorBy::Module;
      host_.view.rebuildShapes();
    }
    if (menuItem("Link frames", "Menu/View/Frames", nullptr, opt.show_frames)) {
      opt.show_frames = !opt.show_frames;
      host_.view.rebuildShapes();
    }
    if (menuItem("Link labels", "Menu/View/Labels", nullptr, opt.show_labels)) {
      opt.show_labels = !opt.show_labels;
      host_.view.rebuildShapes();
    }
    if (menuItem("Colour legend", "Menu/View/Legend", nullptr, opt.show_legend)) {
      opt.show_legend = !opt.show_legend;
      host_.view.rebuildShapes();
    }
    if (menuItem("X-ray main links at the low level", "Menu/View/X-ray", nullptr, opt.xray_low)) {
      opt.xray_low = !opt.xray_low;
      host_.view.rebuildShapes();
    }
    if (menuItem("Plots", "Menu/View/Plots", nullptr, host_.show_plots)) host_.show_plots = !host_.show_plots;
    ImGui::Separator();
    if (menuItem("Frame selection", "Menu/View/Frame selection", nullptr, false, !host_.selected_link().empty()))
      host_.viewport.frameSelection();
    const std::pair<const char*, render::CameraPreset> presets[] = {{"Iso", render::CameraPreset::Iso},
                                                                    {"Front", render::CameraPreset::Front},
                                                                    {"Side", render::CameraPreset::Side},
                                                                    {"Top", render::CameraPreset::Top}};
    for (const auto& [label, preset] : presets)
      if (menuItem((std::string("Camera: ") + label).c_str(), std::string("Menu/View/") + label))
        host_.viewport.fitTo(preset);
    ImGui::EndMenu();
  }
  if (beginMenu("Analyse", "Menu/Analyse")) {
    const bool can = host_.doc.compiled() && !host_.dynamics.running();
    if (menuItem("Run dynamics (torques per level)", "Menu/Analyse/Dynamics", nullptr, false, can))
      host_.dynamics.start();
    if (menuItem("IK target (Shift+drag in the viewport)", "Menu/Analyse/IK target", nullptr, host_.view.ik().active(),
                 host_.view.shown() != nullptr))
      host_.view.ik().active() ? host_.view.hideIk() : host_.start_ik();
    host_.analysis.menuItems(host_.view.shown(), host_.view.q());
    ImGui::EndMenu();
  }
  if (beginMenu("Export", "Menu/Export")) {
    const bool ran = host_.dynamics.ran();
    if (menuItem("Torque plot as PNG…", "Menu/Export/Plots", nullptr, false, ran)) openDialog(Dialog::ExportPlots);
    if (menuItem("Dynamics samples as CSV…", "Menu/Export/CSV", nullptr, false, ran)) openDialog(Dialog::ExportCsv);
    if (menuItem("Report (HTML and Markdown)…", "Menu/Export/Report", nullptr, false, !host_.doc.path().empty()))
      openDialog(Dialog::ExportReport);
    if (menuItem("View as PNG…", "Menu/Export/View", nullptr, false, host_.doc.hasScene())) openDialog(Dialog::ExportPng);
    ImGui::EndMenu();
  }
  // The document's name and state on the right of the bar.
  const Document& doc = host_.doc;
  const std::string title = (doc.path().empty() ? std::string("(no file)") : doc.path()) + (doc.dirty() ? " *" : "");
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 16);
  ImGui::TextUnformatted(title.c_str());
  record("Title", title);
  ImGui::EndMainMenuBar();
}

void MainMenu::shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || !io.KeyCtrl) return;
  if (ImGui::IsKeyPressed('Z', false)) io.KeyShift ? redo() : undo();
  if (ImGui::IsKeyPressed('Y', false)) redo();
  if (ImGui::IsKeyPressed('S', false)) io.KeyShift ? openDialog(Dialog::SaveAs) : save();
  if (ImGui::IsKeyPressed('O', false)) requestOpen();
}

// ----------------------------------------------------------------------------------------
// [SECTION] Dialogs
// ----------------------------------------------------------------------------------------

void MainMenu::saveFilesDialog() {
  if (save_files_opening_) {
    ImGui::OpenPopup("Save files###savefiles");
    save_files_opening_ = false;
  }
  ImGui::SetNextWindowSize(ImVec2(680, 0));
  if (!ImGui::BeginPopupModal("Save files###savefiles", nullptr, ImGuiWindowFlags_NoSavedSettings)) return;
  ImGui::Text("Saving %s writes:", save_files_path_.c_str());
  std::string list;
  int unchanged = 0;
  for (const PlannedFile& f : save_plan_.files) {
    if (f.state == PlannedFile::State::Unchanged) {
      ++unchanged;
      continue;
    }
    list += std::string(f.state == PlannedFile::State::New ? "new      " : "changed  ") + f.path;
    if (f.needs_decision) list += "  (its own file: choose below)";
    if (!f.comments_kept) list += "  (written afresh: no comments kept)";
    list += "\n";
  }
  if (list.empty()) list = "nothing: every file is as on disk\n";
  ImGui::TextUnformatted(list.c_str());
  record("Dialog/SaveFiles/list", list);
  if (unchanged > 0) ImGui::Text("%d unchanged file%s not written.", unchanged, unchanged == 1 ? " is" : "s are");
  bool changed = false;
  for (SaveChoice& c : save_choices_) {
    const std::string name = std::string("Dialog/SaveFiles/") + (c.motion ? "motion/" : "module/") + c.owner;
    ImGui::PushID(name.c_str());
    ImGui::Separator();
    ImGui::Text("%s %s changed; its file %s belongs to the scene you opened.", c.motion ? "Motion" : "Module",
                c.owner.c_str(), c.original.c_str());
    if (ImGui::RadioButton(c.motion ? "save motion as" : "save module as", !c.overwrite)) {
      changed = changed || c.overwrite;
      c.overwrite = false;
    }
    record(name + "/saveas", c.overwrite ? "off" : "on");
    ImGui::SameLine();
    char buf[1024];
    std::snprintf(buf, sizeof buf, "%s", c.file.c_str());
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##file", buf, sizeof buf);
    if (c.file != buf) {
      c.file = buf;
      changed = true;
    }
    record(name + "/file", c.file);
    if (ImGui::RadioButton(("overwrite " + c.original).c_str(), c.overwrite)) {
      changed = changed || !c.overwrite;
      c.overwrite = true;
    }
    record(name + "/overwrite", c.overwrite ? "on" : "off");
    ImGui::PopID();
  }
  if (changed) replanSaveFiles();
  if (!save_files_error_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", save_files_error_.c_str());
    ImGui::PopStyleColor();
    record("Dialog/SaveFiles/error", save_files_error_);
  }
  ImGui::Separator();
  if (button("Save", "Dialog/SaveFiles/OK") && save_files_error_.empty()) {
    ImGui::CloseCurrentPopup();
    finishSave(save_files_path_, saveChoices());
  }
  ImGui::SameLine();
  if (button("Cancel", "Dialog/SaveFiles/Cancel")) {
    ImGui::CloseCurrentPopup();
    setStatus("save cancelled: nothing written");
  }
  ImGui::EndPopup();
}

void MainMenu::dialogs() {
  // The path dialog (open, save as, export).
  if (dialog_opening_) {
    ImGui::OpenPopup("Path###dialog");
    dialog_opening_ = false;
  }
  ImGui::SetNextWindowSize(ImVec2(520, 0));
  if (ImGui::BeginPopupModal("Path###dialog", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    const char* what = dialog_ == Dialog::Open           ? "Open scene file"
                       : dialog_ == Dialog::SaveAs       ? "Save scene as"
                       : dialog_ == Dialog::ExportPlots  ? "Export the torque plot as PNG"
                       : dialog_ == Dialog::ExportCsv    ? "Export the dynamics samples as CSV"
                       : dialog_ == Dialog::ExportReport ? "Write the report into the directory"
                                                         : "Export view as PNG";
    ImGui::TextUnformatted(what);
    char buf[1024];
    std::snprintf(buf, sizeof buf, "%s", dialog_path_.c_str());
    ImGui::SetNextItemWidth(-1);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool entered = ImGui::InputText("##path", buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue);
    dialog_path_ = buf;
    record("Dialog/path", dialog_path_);
    bool ok = button("OK", "Dialog/OK") || entered;
    ImGui::SameLine();
    if (button("Cancel", "Dialog/Cancel")) {
      dialog_ = Dialog::None;
      ImGui::CloseCurrentPopup();
      ok = false;
    }
    if (ok && !dialog_path_.empty()) {
      const Dialog d = dialog_;
      dialog_ = Dialog::None;
      ImGui::CloseCurrentPopup();
      if (d == Dialog::Open) {
        openFile(dialog_path_);
      } else if (d == Dialog::SaveAs) {
        planSaveFiles(dialog_path_, true);
      } else if (d == Dialog::ExportPlots) {
        host_.dynamics.exportPlot(dialog_path_);
      } else if (d == Dialog::ExportCsv) {
        host_.dynamics.exportCsv(dialog_path_);
      } else if (d == Dialog::ExportReport) {
        host_.analysis.startReport(dialog_path_);
      } else {
        host_.viewport.exportPng(dialog_path_);
      }
    }
    ImGui::EndPopup();
  }

  saveFilesDialog();

  // The unsaved-changes prompt, before opening another file or quitting.
  if (quit_requested_) {
    quit_requested_ = false;
    if (host_.doc.dirty()) {
      pending_ = Pending::Quit;
      prompt_opening_ = true;
    } else {
      quit_confirmed_ = true;
    }
  }
  if (prompt_opening_) {
    ImGui::OpenPopup("Unsaved changes###prompt");
    prompt_opening_ = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes###prompt", nullptr,
                             ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::Text("%s has unsaved changes.", host_.doc.path().empty() ? "The scene" : host_.doc.path().c_str());
    record("Prompt/message", "unsaved changes");
    const Pending p = pending_;
    if (button("Save", "Prompt/Save")) {
      ImGui::CloseCurrentPopup();
      pending_ = Pending::None;
      save();
      if (!host_.doc.dirty()) {
        if (p == Pending::Quit) quit_confirmed_ = true;
        if (p == Pending::Open) openDialog(Dialog::Open);
      }
    }
    ImGui::SameLine();
    if (button("Discard", "Prompt/Discard")) {
      ImGui::CloseCurrentPopup();
      pending_ = Pending::None;
      host_.doc.discardAutosave();
      if (p == Pending::Quit) quit_confirmed_ = true;
      if (p == Pending::Open) openDialog(Dialog::Open);
    }
    ImGui::SameLine();
    if (button("Cancel", "Prompt/Cancel")) {
      ImGui::CloseCurrentPopup();
      pending_ = Pending::None;
    }
    ImGui::EndPopup();
  }

  // Recovery of an autosave newer than the file.
  if (recover_opening_) {
    ImGui::OpenPopup("Recover###recover");
    recover_opening_ = false;
  }
  if (ImGui::BeginPopupModal("Recover###recover", nullptr,
                             ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::Text("An autosave of %s is newer than the file\n(the editor stopped with unsaved changes).",
                host_.doc.path().c_str());
    record("Recover/message", "autosave found");
    if (button("Recover", "Recover/Recover")) {
      ImGui::CloseCurrentPopup();
      const std::string error = host_.doc.recoverAutosave();
      if (error.empty())
        setStatus("recovered the autosave: unsaved until you save");
      else
        setStatus(error, true);
    }
    ImGui::SameLine();
    if (button("Discard", "Recover/Discard")) {
      ImGui::CloseCurrentPopup();
      host_.doc.discardAutosave();
      setStatus("discarded the autosave");
    }
    ImGui::EndPopup();
  }
}

}  // namespace rs::app::editor
