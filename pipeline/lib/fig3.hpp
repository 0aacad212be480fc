#pragma once
// Fig. 3 for one trial file: observed (red) against model (blue) Ep, Ek,
// horizontal and vertical acceleration and COM power over a stride starting
// at hind contact, with foot-contact bars showing double and triple support.

#include <filesystem>
#include <string>
#include <vector>

namespace quadwalk {

// Writes stem.gp (+ .png/.svg with gnuplot). The model traces appear when
// the file has a /model group. Throws h5::Error for an unreadable file.
std::vector<std::filesystem::path> plot_trial(const std::filesystem::path& h5_file,
                                              const std::filesystem::path& stem, std::string& note);

}  // namespace quadwalk
