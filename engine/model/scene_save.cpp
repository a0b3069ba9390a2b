// Saving a scene (scene_io.hpp): the plan of every file a save writes — where each module and
// edited motion goes, its state, and its content merged into the file's own text so that
// comments survive (patchYaml) — checked by loading the plan back, then the atomic write.
#include "engine/model/scene_edit.hpp"
#include "engine/model/scene_io.hpp"

#include "engine/model/scene_save_detail.hpp"
#include "engine/model/yaml_patch.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace rs {

namespace fs = std::filesystem;

namespace {

std::optional<std::string> readFile(const std::string& path) {
  std::error_code ec;
  if (path.empty() || !fs::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool sameFile(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return false;
  std::error_code ec;
  return detail::fileKey(a) == detail::fileKey(b) || fs::equivalent(a, b, ec);
}

// `to` as written from directory `dir`: `written` when that still reaches it, else relative.
std::string writtenFrom(const std::string& written, const std::string& to, const fs::path& dir) {
  const fs::path base = fs::absolute(dir.empty() ? fs::path(".") : dir).lexically_normal();
  const fs::path target = fs::absolute(to).lexically_normal();
  if (!written.empty() && (base / written).lexically_normal() == target) return written;
  return target.lexically_proximate(base).generic_string();
}

// A file-included module: its path, the module, its own file and where this save puts it.
struct ModuleFile {
  std::string path;
  const Module* module;
  std::string own, target;
};

// The file-included modules below `m`. A module's own file is the one it was read from
// (source_path), else where its entry resolves from its including module's own file; it is
// saved there unless redirected, copied (copy_modules) or not written yet.
void listModules(const Module& m, const std::string& prefix, const fs::path& own_dir, const fs::path& target_dir,
                 const SaveOptions& options, std::vector<ModuleFile>& out) {
  for (const Module& sub : m.modules) {
    const std::string path = prefix.empty() ? sub.name : prefix + "/" + sub.name;
    if (sub.file.empty()) {  // inline: in its including file
      listModules(sub, path, own_dir, target_dir, options, out);
      continue;
    }
    ModuleFile f{path, &sub, sub.source_path.empty() ? (own_dir / sub.file).lexically_normal().string() : sub.source_path, ""};
    // A module file not written yet follows its include entry from the including file's target.
    std::error_code ec;
    const bool written = fs::is_regular_file(f.own, ec);
    const auto redirect = options.module_files.find(path);
    f.target = redirect != options.module_files.end() ? redirect->second
               : options.copy_modules || !written     ? (target_dir / sub.file).lexically_normal().string()
                                                      : f.own;
    out.push_back(f);
    listModules(sub, path, fs::path(f.own).parent_path(), fs::path(f.target).parent_path(), options, out);
  }
}

// Writes every (target, content) to a temporary beside it, then renames them all; on any
// failure the temporaries are removed and the old files stay as they were.
void writeFiles(const std::vector<std::pair<std::string, std::string>>& files) {
  static std::atomic<unsigned> counter{0};
  std::vector<fs::path> temps;
  auto cleanup = [&](size_t from) {
    std::error_code ec;
    for (size_t i = from; i < temps.size(); ++i) fs::remove(temps[i], ec);
  };
  for (const auto& [target, content] : files) {
    fs::path tmp = target;
    tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      const std::string reason = std::strerror(errno);
      cleanup(0);
      throw std::runtime_error("cannot write scene file '" + target + "': " + reason);
    }
    temps.push_back(tmp);
    out << content;
    out.flush();
    out.close();
    if (!out) {
      cleanup(0);
      throw std::runtime_error("cannot write scene file '" + target + "': write failed");
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    fs::rename(temps[i], files[i].first, ec);
    if (ec) {
      cleanup(i);
      throw std::runtime_error("cannot write scene file '" + files[i].first + "': " + ec.message());
    }
  }
}

// Inline modules are read from the file of the module that holds them.
void adoptInline(Module& m) {
  for (Module& sub : m.modules) {
    if (sub.file.empty()) sub.source_path = m.source_path;
    adoptInline(sub);
  }
}

PlannedFile::State stateOf(const std::string& path, const std::string& content) {
  const std::optional<std::string> now = readFile(path);
  if (!now) return PlannedFile::State::New;
  return *now == content ? PlannedFile::State::Unchanged : PlannedFile::State::Changed;
}

}  // namespace

std::vector<std::string> SavePlan::undecided() const {
  std::vector<std::string> out;
  for (const PlannedFile& f : files)
    if (f.needs_decision)
      out.push_back((f.kind == PlannedFile::Kind::Motion ? "motion " : "module ") + f.owner + " (" + f.path + ")");
  return out;
}

SavePlan planSave(const Scene& scene, const std::string& path, const SaveOptions& options) {
  SavePlan plan;
  plan.top = path;
  const std::string own_top = !scene.top.source_path.empty() ? scene.top.source_path : scene.path;
  plan.save_as = own_top.empty() || !sameFile(own_top, path);
  const fs::path top_dir = fs::path(path).parent_path();
  std::vector<ModuleFile> modules;
  listModules(scene.top, "", fs::path(own_top.empty() ? path : own_top).parent_path(), top_dir, options, modules);
  std::map<std::string, std::string> module_targets, motion_targets;
  for (const ModuleFile& m : modules) module_targets[m.path] = m.target;
  for (const Scene::NamedMotion& nm : scene.motions) {
    const auto redirect = options.motion_files.find(nm.name);
    if (nm.edited_text && redirect != options.motion_files.end()) motion_targets[nm.name] = redirect->second;
  }

  // What the emitter writes for the edited scene, each file once.
  std::vector<detail::EmittedFile> emitted;
  for (detail::EmittedFile& e : detail::emitFiles(scene, scene.top, path, true, "", module_targets, motion_targets, true)) {
    bool seen = false;
    for (const detail::EmittedFile& g : emitted) {
      if (detail::fileKey(g.target) != detail::fileKey(e.target)) continue;
      if (g.content != e.content)
        throw std::runtime_error("cannot write scene file '" + e.target + "': modules '" + g.module + "' and '" +
                                 e.module + "' would both be written there with different contents");
      seen = true;
    }
    if (!e.path.empty()) plan.module_entries[e.path] = {e.written_as, e.target};
    if (!seen) emitted.push_back(std::move(e));
  }

  // Each file merged into its own text: the edit is the difference between the emission of
  // the file as it is on disk (where it is, naming the files it names) and the emission of the
  // edited module for its target, so re-based paths are edits too.
  std::vector<std::string> fresh;  // the emitter's text of each planned file
  for (size_t i = 0; i < emitted.size(); ++i) {
    const detail::EmittedFile& e = emitted[i];
    PlannedFile f;
    f.kind = i == 0 ? PlannedFile::Kind::Top : PlannedFile::Kind::Module;
    f.owner = e.path;
    f.path = e.target;
    f.written_as = e.written_as;
    const ModuleFile* mf = nullptr;
    for (const ModuleFile& m : modules)
      if (m.path == e.path) mf = &m;
    f.original = i == 0 ? own_top : mf ? mf->own : "";
    f.content = e.content;
    if (const std::optional<std::string> text = readFile(f.original)) {
      try {
        std::string old;
        const std::map<std::string, std::string> none;
        if (i == 0) {
          const Scene on_disk = detail::loadSceneFrom(f.original, none);
          old = detail::emitFiles(on_disk, on_disk.top, f.original, true, "", none, none, false)[0].content;
        } else {
          const Module on_disk = detail::loadModuleFrom(f.original, mf ? mf->module->name : "", none);
          old = detail::emitFiles(scene, on_disk, f.original, false, e.path, none, none, false)[0].content;
        }
        f.content = patchYaml(*text, old, e.content);
        f.comments_kept = true;
      } catch (const std::exception&) {
        // The original does not load or parse as it is: the file is written afresh.
      }
    }
    fresh.push_back(e.content);
    plan.files.push_back(std::move(f));
  }
  for (const Scene::NamedMotion& nm : scene.motions) {
    if (!nm.edited_text) continue;
    PlannedFile f;
    f.kind = PlannedFile::Kind::Motion;
    f.owner = nm.name;
    const auto to = motion_targets.find(nm.name);
    f.path = to != motion_targets.end() ? to->second : nm.resolved;
    f.original = nm.resolved;
    f.written_as = writtenFrom(nm.file, f.path, top_dir);
    f.content = *nm.edited_text;
    f.comments_kept = true;
    for (const PlannedFile& g : plan.files)
      if (sameFile(g.path, f.path) && g.content != f.content)
        throw std::runtime_error("cannot write '" + f.path + "': motion '" + nm.name + "' and " +
                                 (g.owner.empty() ? "the scene" : "'" + g.owner + "'") + " would both be written there");
    fresh.push_back(f.content);
    plan.files.push_back(std::move(f));
  }

  // The check: the planned files load back to what the emitter wrote for the edited scene. A
  // merged file that does not is written afresh (never a file that says something else).
  auto reemit = [&](const std::vector<std::string>& contents) {
    std::map<std::string, std::string> texts;
    for (size_t i = 0; i < plan.files.size(); ++i) texts[detail::fileKey(plan.files[i].path)] = contents[i];
    std::map<std::string, std::string> out;
    const Scene again = detail::loadSceneFrom(path, texts);
    for (detail::EmittedFile& e : detail::emitFiles(again, again.top, path, true, "", module_targets, motion_targets, true))
      out.emplace(detail::fileKey(e.target), std::move(e.content));
    return out;
  };
  std::vector<std::string> merged;
  for (const PlannedFile& f : plan.files) merged.push_back(f.content);
  if (merged != fresh) {
    std::optional<std::map<std::string, std::string>> got, want;
    try {
      got = reemit(merged);
    } catch (const std::exception&) {
    }
    for (size_t i = 0; i < plan.files.size(); ++i) {
      PlannedFile& f = plan.files[i];
      if (f.kind == PlannedFile::Kind::Motion || merged[i] == fresh[i]) continue;
      const std::string key = detail::fileKey(f.path);
      bool ok = got && got->count(key) && got->at(key) == fresh[i];
      if (!ok && got) {
        // The emitter may not reproduce its own text for this scene; then the merge is as good
        // as the fresh text when both load back alike.
        if (!want) {
          try {
            want = reemit(fresh);
          } catch (const std::exception&) {
            want.emplace();
          }
        }
        ok = got->count(key) && want->count(key) && got->at(key) == want->at(key);
      }
      if (!ok) {
        f.content = fresh[i];
        f.comments_kept = false;
      }
    }
  }

  for (PlannedFile& f : plan.files) {
    f.state = stateOf(f.path, f.content);
    if (plan.save_as && f.kind != PlannedFile::Kind::Top) {
      const std::string stem = fs::path(path).stem().string();
      std::string owner = f.owner;
      for (char& c : owner)
        if (c == '/') c = '_';
      f.suggested = (top_dir / (stem + "_" + owner + ".yaml")).string();
      if (sameFile(f.suggested, f.original)) f.suggested = (top_dir / (stem + "_" + owner + "_2.yaml")).string();
      const bool module = f.kind == PlannedFile::Kind::Module;
      const bool decided = module ? options.overwrite_modules.count(f.owner) || options.module_files.count(f.owner)
                                  : options.overwrite_motions.count(f.owner) || options.motion_files.count(f.owner);
      f.needs_decision = f.state == PlannedFile::State::Changed && sameFile(f.path, f.original) && !decided;
    }
  }
  return plan;
}

void writeSave(const SavePlan& plan) {
  const std::vector<std::string> undecided = plan.undecided();
  if (!undecided.empty()) {
    std::string list;
    for (const std::string& u : undecided) list += (list.empty() ? "" : ", ") + u;
    throw std::runtime_error("saving '" + plan.top + "' would overwrite the included file of " + list +
                             "; save it as a new file or allow overwriting it (nothing written)");
  }
  std::vector<std::pair<std::string, std::string>> files;
  for (const PlannedFile& f : plan.files)
    if (f.state != PlannedFile::State::Unchanged) files.emplace_back(f.path, f.content);
  writeFiles(files);
}

void adoptSave(Scene& scene, const SavePlan& plan) {
  scene.path = plan.top;
  scene.top.source_path = plan.top;
  for (const auto& [path, entry] : plan.module_entries)
    if (Module* m = moduleAt(scene, path)) {
      m->file = entry.first;
      m->source_path = entry.second;
    }
  adoptInline(scene.top);
  const fs::path dir = fs::path(plan.top).parent_path();
  for (Scene::NamedMotion& nm : scene.motions) {
    for (const PlannedFile& f : plan.files)
      if (f.kind == PlannedFile::Kind::Motion && f.owner == nm.name) nm.resolved = f.path;
    nm.file = writtenFrom(nm.file, nm.resolved, dir);
    nm.edited_text.reset();
  }
}

void saveScene(const Scene& scene, const std::string& path) { writeSave(planSave(scene, path)); }

}  // namespace rs
