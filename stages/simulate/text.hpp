#pragma once
// A simulated trial as the plain-text trial format's three files
// (docs/spec/trial-format.md), as strings; the caller writes them.

#include <string>

#include "stages/simulate/simulate.hpp"

namespace quadwalk::simulate {

std::string format_grf_csv(const SimulatedTrial& t);      // time,Fx,Fy,Fz (N), 1 mN resolution
std::string format_markers_csv(const SimulatedTrial& t);  // time, <name>_x,_y,_z (m), 10 um
// dog, speed_label, notes and the truth: block. `provenance` goes into notes.
std::string format_trial_yaml(const SimulatedTrial& t, const std::string& provenance);

}  // namespace quadwalk::simulate
