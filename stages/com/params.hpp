#pragma once
// Parameters of the COM integration stage, with their defaults.

#include <string>
#include <vector>

namespace quadwalk {

struct ComParams {
  // The trial fails when the plate-derived mass mean(Fz)/g over the step
  // differs from the configured mass by more than this fraction: a mismatch
  // that large means a wrong dog file, a foot off the plate or a bad zero.
  double mass_tolerance = 0.10;
  // A trial is flagged (not failed) when the velocity change that the net
  // impulse over the step would have caused exceeds this (m/s). The paper's
  // example trials stayed below 0.06 (horizontal) and 0.07 (vertical).
  double drift_limit_mps = 0.1;
  // Integration grid: samples per step = round(step duration x force rate),
  // resampled so the grid starts exactly at H1 and spans exactly one step.

  std::vector<std::string> validate() const;
};

}  // namespace quadwalk
