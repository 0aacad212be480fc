#include "stages/load/raw.hpp"

namespace quadwalk {

std::optional<std::size_t> Raw::marker_index(const std::string& name) const {
  for (std::size_t i = 0; i < marker_names.size(); ++i) {
    if (marker_names[i] == name) return i;
  }
  return std::nullopt;
}

}  // namespace quadwalk
