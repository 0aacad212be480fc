// Fuzz target: the plain-text trial files grf.csv and markers.csv
// (stages/load/formats/plain_text/). The same bytes go through
// both readers.
#include "stages/load/formats/plain_text/plain_text.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = quadwalk::fuzz::as_text(data, size);
  quadwalk::fuzz::expect_clean_rejection([&] { (void)quadwalk::parse_grf_csv(text, "grf.csv"); });
  quadwalk::fuzz::expect_clean_rejection(
      [&] { (void)quadwalk::parse_markers_csv(text, "markers.csv"); });
  return 0;
}
