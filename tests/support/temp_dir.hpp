#pragma once
// A fresh, unique temporary folder per test, removed when the test ends: no test sees another
// test's (or an earlier run's) files, and nothing is left behind in /tmp. Set
// QUADWALK_KEEP_TEST_DIRS=1 to keep the folders for debugging.

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace quadwalk::testing {

class TempDir {
 public:
  // `tag` goes into the folder's name, to tell which test left it when kept.
  explicit TempDir(const std::string& tag = "test") {
    std::string pattern =
        (std::filesystem::temp_directory_path() / ("quadwalk_" + sanitize(tag) + "_XXXXXX"))
            .string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot create a temporary folder from " + pattern);
    }
    path_ = pattern;
    owner_ = ::getpid();
  }
  // The current test's full name as the tag.
  static TempDir for_current_test() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return TempDir(info ? std::string(info->test_suite_name()) + "_" + info->name() : "test");
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  TempDir(TempDir&& other) noexcept : path_(std::move(other.path_)), owner_(other.owner_) {
    other.path_.clear();
  }
  ~TempDir() {
    // Only the process that made the folder removes it: a forked child (a batch worker) that
    // ends normally must not take its parent's folder with it.
    if (path_.empty() || ::getpid() != owner_) return;
    const char* keep = std::getenv("QUADWALK_KEEP_TEST_DIRS");
    if (keep && std::string(keep) == "1") return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  static std::string sanitize(std::string s) {
    for (char& c : s) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
      if (!ok) c = '_';
    }
    return s.substr(0, 60);
  }
  std::filesystem::path path_;
  pid_t owner_ = 0;
};

}  // namespace quadwalk::testing
