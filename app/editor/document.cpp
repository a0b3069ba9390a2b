// The editor's document (see document.hpp).
#include "app/editor/document.hpp"

#include "engine/model/scene_io.hpp"

#include <filesystem>
#include <sstream>

namespace rs::app::editor {

namespace fs = std::filesystem;

namespace {

/// A diagnostic for a failure that carries no file position.
Diagnostic plainDiagnostic(const std::string& file, const std::string& message) {
  Diagnostic d;
  d.mark.file = file;
  d.message = message;
  return d;
}

std::string_view nextSegment(std::string_view& rest) {
  const auto slash = rest.find('/');
  const std::string_view head = rest.substr(0, slash);
  rest = slash == std::string_view::npos ? std::string_view{} : rest.substr(slash + 1);
  return head;
}

/// Sets the source_path of the modules below `m` as if read from directory `dir` (inline
/// ones: `file`, the file holding them).
void rebaseSources(Module& m, const fs::path& dir, const std::string& file) {
  for (Module& sub : m.modules) {
    if (sub.file.empty()) {
      sub.source_path = file;
      rebaseSources(sub, dir, file);
      continue;
    }
    sub.source_path = (dir / sub.file).lexically_normal().string();
    rebaseSources(sub, fs::path(sub.source_path).parent_path(), sub.source_path);
  }
}

}  // namespace

Module* findModule(Scene& scene, const std::string& path) {
  return const_cast<Module*>(findModule(static_cast<const Scene&>(scene), path));
}

const Module* findModule(const Scene& scene, const std::string& path) {
  const Module* m = &scene.top;
  std::string_view rest = path;
  while (!rest.empty()) {
    const std::string_view name = nextSegment(rest);
    const Module* next = nullptr;
    for (const Module& sub : m->modules)
      if (sub.name == name) next = &sub;
    if (!next) return nullptr;
    m = next;
  }
  return m;
}

bool Document::open(const std::string& path) {
  try {
    Scene loaded = loadScene(path);
    scene_ = std::move(loaded);
    path_ = path;
    undo_.clear();
    redo_.clear();
    load_errors_.clear();
    compiled_.reset();
    revision_ = saved_revision_ = autosaved_revision_ = next_revision_++;
    recompile();
    return true;
  } catch (const SceneError& e) {
    load_errors_ = e.diagnostics();
  } catch (const std::exception& e) {
    load_errors_ = {plainDiagnostic(path, e.what())};
  }
  if (!scene_) path_ = path;
  return false;
}

SavePlan Document::planSave(const std::string& path, const SaveOptions& options) const {
  if (!scene_) throw std::runtime_error("there is no scene to save");
  return rs::planSave(*scene_, path, options);
}

std::string Document::save() {
  if (path_.empty()) return "the document has no file name yet: use Save As";
  return saveAs(path_);
}

std::string Document::saveAs(const std::string& path, const SaveOptions& options) {
  if (!scene_) return "there is no scene to save";
  SavePlan plan;
  try {
    plan = rs::planSave(*scene_, path, options);
    if (!plan.undecided().empty()) {
      // The default for a changed included file: save it as a new file beside the scene.
      SaveOptions decided = options;
      for (const PlannedFile& f : plan.files) {
        if (!f.needs_decision) continue;
        (f.kind == PlannedFile::Kind::Motion ? decided.motion_files : decided.module_files)[f.owner] = f.suggested;
      }
      plan = rs::planSave(*scene_, path, decided);
    }
    writeSave(plan);
  } catch (const std::exception& e) {
    return e.what();
  }
  if (path != path_) discardAutosave();
  path_ = path;
  adoptSave(*scene_, plan);
  // Undo and redo go back to other contents, not to other files.
  for (std::vector<Snapshot>* history : {&undo_, &redo_})
    for (Snapshot& s : *history) {
      std::vector<std::optional<std::string>> edited;
      for (const Scene::NamedMotion& nm : s.scene.motions) edited.push_back(nm.edited_text);
      adoptSave(s.scene, plan);
      for (size_t i = 0; i < edited.size() && i < s.scene.motions.size(); ++i) s.scene.motions[i].edited_text = edited[i];
    }
  saved_revision_ = revision_;
  discardAutosave();
  return "";
}

std::string Document::edit(const std::string& what, const std::function<void(Scene&)>& change) {
  if (!scene_) return "there is no scene to edit";
  Scene changed = *scene_;
  try {
    change(changed);
  } catch (const std::exception& e) {
    return e.what();
  }
  undo_.push_back({std::move(*scene_), revision_, what});
  redo_.clear();
  scene_ = std::move(changed);
  revision_ = next_revision_++;
  recompile();
  return "";
}

bool Document::undo() {
  if (undo_.empty()) return false;
  Snapshot s = std::move(undo_.back());
  undo_.pop_back();
  redo_.push_back({std::move(*scene_), revision_, s.what});
  scene_ = std::move(s.scene);
  revision_ = s.revision;
  recompile();
  return true;
}

bool Document::redo() {
  if (redo_.empty()) return false;
  Snapshot s = std::move(redo_.back());
  redo_.pop_back();
  undo_.push_back({std::move(*scene_), revision_, s.what});
  scene_ = std::move(s.scene);
  revision_ = s.revision;
  recompile();
  return true;
}

void Document::recompile() {
  compile_errors_.clear();
  try {
    auto c = std::make_shared<CompiledScene>();
    c->graph = flatten(*scene_);
    c->model = compile(c->graph);
    compiled_ = std::move(c);
  } catch (const SceneError& e) {
    compile_errors_ = e.diagnostics();
  } catch (const std::exception& e) {
    compile_errors_ = {plainDiagnostic(path_, e.what())};
  }
}

std::string Document::autosavePath(const std::string& path) {
  const fs::path p(path);
  return (p.parent_path() / ".rstation-autosave" / p.filename() / p.filename()).string();
}

std::string Document::autosave() {
  if (!scene_ || path_.empty() || !dirty() || autosaved_revision_ == revision_) return "";
  try {
    const fs::path target = autosavePath(path_);
    fs::create_directories(target.parent_path());
    SaveOptions copy;  // the module files too, beside the autosave (never over their own files)
    copy.copy_modules = true;
    writeSave(rs::planSave(*scene_, target.string(), copy));
  } catch (const std::exception& e) {
    return e.what();
  }
  autosaved_revision_ = revision_;
  return "";
}

bool Document::hasRecoverableAutosave() const {
  if (path_.empty()) return false;
  std::error_code ec;
  const fs::path a = autosavePath(path_);
  if (!fs::is_regular_file(a, ec)) return false;
  if (!fs::is_regular_file(path_, ec)) return true;
  return fs::last_write_time(a, ec) > fs::last_write_time(path_, ec);
}

std::string Document::recoverAutosave() {
  const std::string from = autosavePath(path_);
  try {
    Scene recovered = loadScene(from);
    // The autosave copied the module files as their include entries name them: the recovered
    // scene's own files are the ones beside the document's path.
    recovered.path = path_;
    recovered.top.source_path = path_;
    rebaseSources(recovered.top, fs::path(path_).parent_path(), path_);
    if (!scene_) {
      scene_ = std::move(recovered);
      revision_ = next_revision_++;
      load_errors_.clear();
      recompile();
      return "";
    }
    return edit("recover the autosave", [&](Scene& s) { s = std::move(recovered); });
  } catch (const SceneError& e) {
    std::ostringstream s;
    s << "the autosave " << from << " does not load:";
    for (const Diagnostic& d : e.diagnostics()) s << "\n" << d.str();
    return s.str();
  } catch (const std::exception& e) {
    return e.what();
  }
}

void Document::discardAutosave() const {
  if (path_.empty()) return;
  std::error_code ec;
  const fs::path a = autosavePath(path_);
  // The autosave copies the included module files next to its top file, all in the scene's
  // own directory: remove it; then the shared parent when it is left empty.
  if (fs::is_regular_file(a, ec)) fs::remove_all(a.parent_path(), ec);
  fs::remove(a.parent_path().parent_path(), ec);  // only succeeds when empty
}

}  // namespace rs::app::editor
