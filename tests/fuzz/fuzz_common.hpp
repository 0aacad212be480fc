#pragma once
// Shared by the libFuzzer targets: a reader may reject its input only with
// one of quadwalk's own errors (each names the file and, where it can, the
// line and field). Anything else escaping -- std::out_of_range,
// std::bad_alloc, a YAML::Exception, a crash, a hang -- is a finding.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "stages/common/errors.hpp"

namespace quadwalk::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

template <class F>
void expect_clean_rejection(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const ConfigError&) {
  } catch (const NumericsError&) {
  }
}

}  // namespace quadwalk::fuzz
