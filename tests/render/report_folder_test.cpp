// A report folder is replaced whole or not at all (app/report_folder.hpp): a run that stops
// before the end leaves the earlier report exactly as it was, the next run removes what the
// stopped one left behind, and a folder holding files a report does not write is refused.
#include "app/report_folder.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

namespace rs::app {
namespace {

namespace fs = std::filesystem;

class ReportFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("rstation_report_folder_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  static void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  // Names in a folder.
  static std::set<std::string> names(const fs::path& dir) {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
    return out;
  }
  // An earlier complete report: index.html and one picture of its own.
  fs::path oldReport() const {
    const fs::path target = root_ / "report";
    fs::create_directories(target);
    write(target / "index.html", "old");
    write(target / "old_picture.png", "old");
    return target;
  }
  fs::path root_;
};

TEST_F(ReportFolderTest, ACommittedReportReplacesTheOldOneWhole) {
  const fs::path target = oldReport();
  {
    ReportFolder folder(target);
    write(folder.path() / "index.html", "new");
    write(folder.path() / "new_picture.png", "new");
    EXPECT_EQ(read(target / "index.html"), "old");  // untouched until the end
    folder.commit();
  }
  EXPECT_EQ(read(target / "index.html"), "new");
  EXPECT_EQ(names(target), (std::set<std::string>{"index.html", "new_picture.png"}));  // no old picture beside
  EXPECT_EQ(names(root_), std::set<std::string>{"report"});                          // no temporary left
}

TEST_F(ReportFolderTest, AReportThatStopsHalfwayLeavesTheOldOneAsItWas) {
  const fs::path target = oldReport();
  {
    ReportFolder folder(target);
    write(folder.path() / "index.html", "half");
    write(folder.path() / "new_picture.png", "half");
    // an error: no commit
  }
  EXPECT_EQ(read(target / "index.html"), "old");
  EXPECT_EQ(names(target), (std::set<std::string>{"index.html", "old_picture.png"}));
  EXPECT_EQ(names(root_), std::set<std::string>{"report"});
}

TEST_F(ReportFolderTest, TheNextRunRemovesWhatAKilledRunLeftBehind) {
  const fs::path target = oldReport();
  // What a run killed with SIGKILL leaves: its temporary folder, named after a process that
  // is gone (pid 999999999 cannot exist: Linux pids stop at 2^22).
  const fs::path stale = root_ / ".report.report-tmp-999999999";
  fs::create_directories(stale);
  write(stale / "index.html", "half");
  // One killed between its two renames (no exchange on its file system): the old report aside.
  fs::rename(target, root_ / ".report.report-old-999999998");
  {
    ReportFolder folder(target);
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_EQ(read(target / "index.html"), "old");  // put back
    write(folder.path() / "index.html", "new");
    folder.commit();
  }
  EXPECT_EQ(read(target / "index.html"), "new");
  EXPECT_EQ(names(root_), std::set<std::string>{"report"});
}

TEST_F(ReportFolderTest, AFolderWithFilesAReportDoesNotWriteIsRefused) {
  const fs::path target = oldReport();
  write(target / "notes.txt", "mine");
  try {
    ReportFolder folder(target);
    FAIL() << "a folder holding notes.txt would have been replaced";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'notes.txt'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(target / "notes.txt"), "mine");
  EXPECT_EQ(names(root_), std::set<std::string>{"report"});
}

TEST_F(ReportFolderTest, ANewFolderIsCreatedWithItsParents) {
  const fs::path target = root_ / "a" / "b" / "report";
  {
    ReportFolder folder(target.string() + "/");
    write(folder.path() / "index.md", "new");
    folder.commit();
  }
  EXPECT_EQ(read(target / "index.md"), "new");
  EXPECT_EQ(names(root_ / "a" / "b"), std::set<std::string>{"report"});
}

}  // namespace
}  // namespace rs::app
