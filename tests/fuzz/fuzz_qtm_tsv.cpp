// Fuzz target: Qualisys QTM TSV exports (stages/load/formats/qtm_tsv/qtm_tsv.cpp), both the
// 3D marker export and the force export.
#include "stages/load/formats/qtm_tsv/qtm_tsv.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = quadwalk::fuzz::as_text(data, size);
  (void)quadwalk::qtm::looks_like_qtm_tsv(text);
  (void)quadwalk::qtm::is_force_export(text);
  quadwalk::fuzz::expect_clean_rejection(
      [&] { (void)quadwalk::qtm::parse_markers_3d(text, "fuzz.tsv"); });
  quadwalk::fuzz::expect_clean_rejection(
      [&] { (void)quadwalk::qtm::parse_force(text, "fuzz_f_1.tsv"); });
  return 0;
}
