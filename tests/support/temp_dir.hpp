// ScopedTempDir: a fresh directory for one test, removed afterwards. The name includes the
// process id and the running test's suite and name, so tests that ctest runs in parallel (and
// two checkouts testing at once) never share a directory.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace smoothbench::testing {

class ScopedTempDir {
 public:
  explicit ScopedTempDir(const std::string& label = "files") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "smoothbench-" + std::to_string(getpid()) + "-" + label;
    if (info) name += std::string("-") + info->test_suite_name() + "-" + info->name();
    for (char& c : name) {
      if (c == '/') c = '_';  // parameterized test names contain '/'
    }
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScopedTempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& child) const { return path_ / child; }

  /// Writes `text` to path()/name (creating parent directories) and returns the file's path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace smoothbench::testing
