#pragma once
// Whether any of a result's warnings contains `part`: the readers' and stages' warnings are
// sentences, and a test checks that the one it expects is among them.

#include <string>
#include <vector>

namespace quadwalk::testing {

inline bool has_warning(const std::vector<std::string>& warnings, const std::string& part) {
  for (const auto& w : warnings) {
    if (w.find(part) != std::string::npos) return true;
  }
  return false;
}

}  // namespace quadwalk::testing
