#pragma once
// Where the load tests find their real files: the c3d.org samples bundled with the project
// (tests/data/c3d-org, given out by c3d.org for testing) and the other labs' files under
// the real-data folder, when present, which may not be copied into the project. Tests on them name
// themselves as not run when that folder is absent (a user's clone) and run in CI.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace quadwalk::testing {

inline std::filesystem::path c3d_org(const std::string& name) {
  return std::filesystem::path(QUADWALK_SOURCE_DIR) / "tests" / "data" / "c3d-org" / name;
}

inline std::filesystem::path shared_data() {
  return std::filesystem::path(QUADWALK_SHARED_DIR) / "real_data";
}

}  // namespace quadwalk::testing

// At the top of a test on the real-data folder: reports it as not run when the folder is absent.
#define SKIP_WITHOUT_SHARED()                                                          \
  if (!std::filesystem::is_directory(quadwalk::testing::shared_data()))                \
  GTEST_SKIP() << "not run: " << quadwalk::testing::shared_data().string()             \
               << " is absent (the real files that may not be copied into the project)"
