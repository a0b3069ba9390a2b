// Shared by the tests that write their own input files: a fresh temporary directory per test.
#pragma once

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace rs::test {

/// A fresh directory of the running test's own under the system's temp directory, named
/// `prefix` + pid + the test's name (CTest may run one file's tests at the same time), removed
/// at the end.
/// n numbers uniform in [−scale, scale] from a 64-bit LCG (Knuth's MMIX constants) seeded by `state`.
inline Eigen::VectorXd randomVector(int n, std::uint64_t& state, double scale) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    v[i] = scale * (static_cast<double>(state >> 11) * 0x1.0p-53 * 2.0 - 1.0);
  }
  return v;
}

/// A path under the system's temp directory of the running test's own: `stem` + pid + the
/// test's name + `extension`. CTest runs one file's tests (and other checkouts' runs) at the same
/// time, so a fixed name would let one test read a file another is writing.
inline std::string tempPathOfThisTest(const std::string& stem, const std::string& extension) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info != nullptr ? std::string(info->test_suite_name()) + "." + info->name() : "";
  return (std::filesystem::temp_directory_path() /
          (stem + "_" + std::to_string(::getpid()) + "_" + test + extension))
      .string();
}

class TempDir {
 public:
  /// Makes (empty) the directory temp/<prefix><pid>_<test name>.
  explicit TempDir(const std::string& prefix) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() / (prefix + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  /// Removes the directory and all in it.
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// Writes `text` byte for byte to the file `name` in the directory; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return path(name);
  }
  /// The path of the file `name` in the directory.
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

}  // namespace rs::test
