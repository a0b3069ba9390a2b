// A report folder written whole or not at all: everything is written into a temporary folder
// beside the target (".NAME.report-tmp-PID"), which replaces the target in one step at the end
// (renameat2 RENAME_EXCHANGE: at every instant the target is the old report or the new one).
// A run killed before that leaves the old report as it was; the next run into the same target
// removes the temporaries that killed runs left behind. Where the file system cannot exchange
// two names, the old report is first moved aside (".NAME.report-old-PID") and the next run
// puts it back if it was killed between the two renames.
//
// The target is replaced whole, so a folder holding files a report does not write (anything
// but index.md, index.html, *.png and *.csv, or a sub-folder) is refused: those files would
// be lost.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace rs::app {

/// The temporary folder a report is built in, and its swap into place (see the file comment).
class ReportFolder {
 public:
  /// Checks `target` (refused when it holds files a report does not write), removes stale
  /// temporaries beside it, and creates a fresh temporary folder. Throws std::runtime_error.
  explicit ReportFolder(const std::filesystem::path& target) {
    namespace fs = std::filesystem;
    target_ = fs::absolute(target).lexically_normal();
    if (target_.filename().empty()) target_ = target_.parent_path();  // "out/" -> "out"
    const fs::path parent = target_.parent_path();
    fs::create_directories(parent);
    std::error_code ec;
    if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
      throw std::runtime_error("report folder '" + target.string() + "' is a file, not a folder");
    if (fs::is_directory(target_, ec)) {
      for (const auto& e : fs::directory_iterator(target_)) {
        if (!isReportFile(e)) {
          throw std::runtime_error("report folder '" + target.string() + "' holds '" + e.path().filename().string() +
                                   "', which a report does not write; a report replaces its folder whole, so give "
                                   "-o a new folder or an earlier report's");
        }
      }
    }
    removeStale();
    staging_ = parent / (prefix("tmp") + std::to_string(::getpid()));
    fs::remove_all(staging_, ec);
    fs::create_directory(staging_);
  }
  /// Removes the temporary folder unless commit() moved it into place.
  ~ReportFolder() {
    std::error_code ec;
    if (!committed_) std::filesystem::remove_all(staging_, ec);
  }
  ReportFolder(const ReportFolder&) = delete;
  ReportFolder& operator=(const ReportFolder&) = delete;

  /// The folder to write the report's files into.
  const std::filesystem::path& path() const { return staging_; }
  /// The folder the report ends up in.
  const std::filesystem::path& target() const { return target_; }

  /// Puts the written report in place of the target (the old report, if any, is removed).
  /// Throws std::runtime_error naming the folder when it cannot.
  void commit() {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(target_, ec)) {
      rename(staging_, target_);
    } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      fs::remove_all(staging_, ec);  // it holds the old report now
    } else {
      // No exchange on this file system: the old report aside, the new one in, the old one away.
      const fs::path old = target_.parent_path() / (prefix("old") + std::to_string(::getpid()));
      fs::remove_all(old, ec);
      rename(target_, old);
      rename(staging_, target_);
      fs::remove_all(old, ec);
    }
    committed_ = true;
  }

 private:
  // ".NAME.report-KIND-": the temporaries of this target.
  std::string prefix(const std::string& kind) const {
    std::string p(1, '.');  // appended piece by piece: "." + string trips GCC 12's -Wrestrict
    p += target_.filename().string();
    p += ".report-";
    p += kind;
    p += '-';
    return p;
  }

  static bool isReportFile(const std::filesystem::directory_entry& e) {
    std::error_code ec;
    if (!e.is_regular_file(ec)) return false;
    const std::string name = e.path().filename().string();
    const std::string ext = e.path().extension().string();
    return name == "index.md" || name == "index.html" || ext == ".png" || ext == ".csv";
  }

  // Temporaries of runs that are no longer running: a temporary folder is removed; an old
  // report moved aside is put back when the target is missing (killed between the renames).
  void removeStale() const {
    namespace fs = std::filesystem;
    std::error_code ec;
    std::vector<fs::path> beside;  // listed first: the loop renames and removes entries
    for (const auto& e : fs::directory_iterator(target_.parent_path(), ec)) beside.push_back(e.path());
    for (const fs::path& entry : beside) {
      const std::string name = entry.filename().string();
      for (const std::string kind : {"tmp", "old"}) {
        const std::string p = prefix(kind);
        if (name.rfind(p, 0) != 0) continue;
        const std::string pid_text = name.substr(p.size());
        if (pid_text.empty() || pid_text.size() > 9 || pid_text.find_first_not_of("0123456789") != std::string::npos)
          continue;
        const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
        if (pid != ::getpid() && (::kill(pid, 0) == 0 || errno == EPERM)) continue;  // still running
        if (kind == "old" && !fs::exists(target_, ec))
          fs::rename(entry, target_, ec);
        else
          fs::remove_all(entry, ec);
      }
    }
  }

  static void rename(const std::filesystem::path& from, const std::filesystem::path& to) {
    std::error_code ec;
    std::filesystem::rename(from, to, ec);
    if (ec) throw std::runtime_error("cannot move the report into '" + to.string() + "': " + ec.message());
  }

  std::filesystem::path target_, staging_;
  bool committed_ = false;
};

}  // namespace rs::app
