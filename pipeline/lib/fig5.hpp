#pragma once
// Fig. 5: model collision losses per step against limb phase, one panel per
// morphology (A symmetric, B leg-length bias, C mass bias, D both), dotted
// = hind contact, dashed = fore contact, solid = the step's total, colour
// by powering strategy as in the paper (black immediate, red after fore,
// blue after hind).

#include <filesystem>
#include <string>
#include <vector>

#include "stages/model/sweep.hpp"

namespace quadwalk {

struct Fig5Panel {
  char panel = 'A';
  std::vector<model::SweepPoint> points;
};

std::vector<std::filesystem::path> plot_fig5(const std::vector<Fig5Panel>& panels,
                                             const std::filesystem::path& stem, std::string& note);

}  // namespace quadwalk
