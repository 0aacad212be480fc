// Fuzz target: a dog file (pipeline/lib/config.cpp parse_dog). YAML syntax
// errors are turned into a ConfigError by load_yaml(), as here; everything
// after that must be a ConfigError naming the key.
#include <yaml-cpp/yaml.h>

#include <string>

#include "pipeline/lib/config.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(quadwalk::fuzz::as_text(data, size)));
  } catch (const YAML::Exception&) {
    return 0;
  }
  // A relative trials glob is resolved against the file's folder; the file
  // need not exist for parsing.
  quadwalk::fuzz::expect_clean_rejection(
      [&] { (void)quadwalk::parse_dog(root, "/nonexistent/fuzz/dog.yaml", quadwalk::ParamSet()); });
  return 0;
}
