// Fuzz target: a trial folder's trial.yaml (stages/load/trial_yaml.cpp).
#include <string>
#include <vector>

#include "stages/load/trial_yaml.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = quadwalk::fuzz::as_text(data, size);
  std::vector<std::string> warnings;
  quadwalk::fuzz::expect_clean_rejection(
      [&] { (void)quadwalk::parse_trial_yaml(text, "trial.yaml", warnings); });
  return 0;
}
