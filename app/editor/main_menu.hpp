// The editor's main menu: the menu bar (File, Edit, View, Analyse, Export, and the document's
// name with " *" while it has unsaved changes), its keyboard shortcuts (Ctrl+Z / Ctrl+Shift+Z /
// Ctrl+Y, Ctrl+S / Ctrl+Shift+S, Ctrl+O) and the dialogs its items open: the path dialog (open,
// save as, export), the save dialog (the files a save writes and, for Save As, where each
// changed included module or motion file goes: a new file, or its own file overwritten), the
// unsaved-changes prompt before opening another file or quitting, and the offer to recover an
// autosave newer than the file.
//
// Widget names: "Menu/<menu>" and "Menu/<menu>/<item>" (Menu/File/Open, Menu/Edit/Undo,
// Menu/View/Iso, Menu/Analyse/Dynamics, Menu/Export/CSV, ... as in main_menu.cpp), "Title",
// "Dialog/path", "Dialog/OK", "Dialog/Cancel", "Dialog/SaveFiles/list", ".../error",
// ".../OK", ".../Cancel", "Dialog/SaveFiles/<module|motion>/<owner>/saveas|file|overwrite",
// "Prompt/message", "Prompt/Save", "Prompt/Discard", "Prompt/Cancel", "Recover/message",
// "Recover/Recover", "Recover/Discard". ImGui stays inside main_menu.cpp.
#pragma once

#include "engine/model/scene_io.hpp"

#include <functional>
#include <string>
#include <vector>

namespace rs::app::editor {

class AnalysisPanel;
class Document;
class DynamicsPanel;
class SceneView;
class Viewport;

/// What the menu needs from the editor around it.
struct MainMenuHost {
  Document& doc;            ///< the document opened, saved, undone
  SceneView& view;          ///< View options, the IK target, the pose (Analyse items)
  Viewport& viewport;       ///< camera presets, frame selection, the view's PNG
  DynamicsPanel& dynamics;  ///< Analyse › Run dynamics, its exports
  AnalysisPanel& analysis;  ///< the other Analyse items, the report
  bool& show_plots;         ///< View › Plots
  std::function<void(const std::string& name, std::string text)> record;  ///< registers the last ImGui item
  /// Registers a rectangle [px] that is not an ImGui item (a menu's header).
  std::function<void(const std::string& name, float x0, float y0, float x1, float y1, std::string text)> record_rect;
  std::function<void(std::string text, bool error)> status;  ///< the status bar
  std::function<std::string()> selected_link;                ///< full name of the selected link ("" none)
  std::function<void()> start_ik;                            ///< shows the IK target on the selection
  std::function<void()> opened;                              ///< another file was opened: forget the selection and results
};

/// The main menu and its dialogs (see the header comment).
class MainMenu {
 public:
  /// A menu over the host's document.
  explicit MainMenu(MainMenuHost host);

  /// Draws the menu bar (first in the frame).
  void draw();
  /// Draws the open dialog or prompt; call once per frame outside any window.
  void dialogs();
  /// Takes the frame's keyboard shortcuts (last in the frame; none while a field takes text).
  void shortcuts();

  /// Asks to quit: at once when there is nothing unsaved, else after the unsaved-changes prompt.
  void requestQuit() { quit_requested_ = true; }
  /// True once quitting was asked for and confirmed.
  bool quitConfirmed() const { return quit_confirmed_; }
  /// Offers to recover the document's autosave (it is newer than the file).
  void offerRecovery() { recover_opening_ = true; }

 private:
  enum class Dialog { None, Open, SaveAs, ExportPng, ExportPlots, ExportCsv, ExportReport };
  enum class Pending { None, Open, Quit };
  /// A changed included module or motion file in the save dialog: saved as a new file, or its own overwritten.
  struct SaveChoice {
    std::string owner;     ///< module path or motion name
    bool motion = false;
    bool overwrite = false;
    std::string file;      ///< the new file when not overwriting
    std::string original;  ///< its own file
  };

  void record(const std::string& name, std::string text = {}) { host_.record(name, std::move(text)); }
  void setStatus(std::string text, bool error = false) { host_.status(std::move(text), error); }
  bool beginMenu(const char* label, const std::string& name, bool enabled = true);
  bool menuItem(const char* label, const std::string& name, const char* shortcut = nullptr, bool selected = false,
                bool enabled = true);
  bool button(const char* label, const std::string& name);
  void undo();
  void redo();
  void save();
  void requestOpen();
  void openDialog(Dialog d);
  void openFile(const std::string& path);
  void planSaveFiles(const std::string& path, bool ask);
  SaveOptions saveChoices() const;
  void replanSaveFiles();
  void finishSave(const std::string& path, const SaveOptions& options);
  void saveFilesDialog();

  MainMenuHost host_;
  Dialog dialog_ = Dialog::None;
  bool dialog_opening_ = false;
  std::string dialog_path_;
  Pending pending_ = Pending::None;
  bool prompt_opening_ = false, recover_opening_ = false;
  bool quit_requested_ = false, quit_confirmed_ = false;
  bool save_files_opening_ = false;
  std::string save_files_path_, save_files_error_;
  SavePlan save_plan_;
  std::vector<SaveChoice> save_choices_;
};

}  // namespace rs::app::editor
