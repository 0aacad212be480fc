// Fuzz target: OpenSim TRC (markers) and MOT (ground reaction) files
// (stages/load/formats/opensim/opensim.cpp).
#include "stages/load/formats/opensim/opensim.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = quadwalk::fuzz::as_text(data, size);
  (void)quadwalk::opensim::looks_like_trc(text);
  (void)quadwalk::opensim::looks_like_mot(text);
  quadwalk::fuzz::expect_clean_rejection(
      [&] { (void)quadwalk::opensim::parse_trc(text, "fuzz.trc"); });
  quadwalk::fuzz::expect_clean_rejection(
      [&] { (void)quadwalk::opensim::parse_mot(text, "fuzz.mot"); });
  return 0;
}
