// Fuzz target: the C3D reader on bytes (stages/load/formats/c3d/c3d.cpp) and, when a
// file parses, the force-plate physics and the C3D -> Raw conversion the
// trial loader applies to it.
#include "stages/load/formats/c3d/c3d.hpp"
#include "stages/load/formats/c3d/c3d_forceplate.hpp"
#include "stages/load/formats/c3d/c3d_raw.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  quadwalk::fuzz::expect_clean_rejection([&] {
    const auto f = quadwalk::c3d::parse_c3d(std::span<const std::uint8_t>(data, size), "fuzz.c3d");
    const auto plates = quadwalk::c3d::compute_plate_forces(f);
    (void)quadwalk::raw_from_c3d(f, plates);
  });
  return 0;
}
