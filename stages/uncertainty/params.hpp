#pragma once
// Settings of the uncertainty analysis (config section `uncertainty:`, docs/stages/uncertainty.md):
// the Monte Carlo draws of the measurement model, and the ranges over which each processing
// choice is varied one at a time. The analysis runs only when a configuration file has the
// section (or `quadwalk run --uncertainty DRAWS` asks for it), so a run without it costs what
// it did before.

#include <array>
#include <string>
#include <vector>

namespace quadwalk {

struct UncertaintyParams {
  // Set when a dog or study file has an `uncertainty:` section (not a key of its own).
  bool requested = false;
  // Monte Carlo draws per trial (0 turns the analysis off).
  long draws = 200;
  // Base of every draw's random stream; each draw's stream is derived from it, the dog and the
  // trial, so the numbers are the same on rerun and for any -j.
  long seed = 1;

  // The measurement model. When estimate_noise is set, the force-plate and marker noise are
  // estimated from the trial itself (the high-frequency residual of its own low-pass); the
  // fixed values below are used otherwise.
  bool estimate_noise = true;
  double force_noise_N = 2.0;     // white noise on each force channel, RMS
  double marker_noise_m = 0.001;  // white noise on each marker coordinate, RMS
  // A linear drift of each force channel's zero over the record, its end-to-end change drawn
  // with this s.d. (a constant offset is removed by the COM stage's constraints).
  double plate_drift_N = 0.5;
  double mass_rel = 0.01;   // relative s.d. of the dog's mass
  double length_m = 0.005;  // s.d. of each morphology length (hindlimb, back, forelimb)

  // Processing sensitivity: each choice varied one at a time (docs/stages/uncertainty.md).
  bool processing = true;
  double grf_cutoff_lo_hz = 15.0, grf_cutoff_hi_hz = 35.0;
  double marker_cutoff_lo_hz = 6.0, marker_cutoff_hi_hz = 14.0;
  double contact_speed_lo_mps = 0.15, contact_speed_hi_mps = 0.3;
  double contact_height_lo_m = 0.015, contact_height_hi_m = 0.03;

  bool enabled() const { return requested && draws > 0; }
  std::vector<std::string> validate() const;
};

// A processing choice's numeric range, its two ends declared once for every use: the YAML keys
// `<name>_lo_<suffix>` and `<name>_hi_<suffix>` (pipeline/lib/uncertainty_stage.cpp) and the
// rule lo < hi (validate).
struct ProcessingRange {
  const char* name;    // "grf_cutoff"
  const char* suffix;  // the keys' unit suffix: "hz"
  const char* unit;    // "Hz"
  const char* what;    // for the keys' docs: "GRF cutoff"
  double UncertaintyParams::*lo;
  double UncertaintyParams::*hi;
};
inline constexpr std::array<ProcessingRange, 4> kProcessingRanges = {{
    {"grf_cutoff", "hz", "Hz", "GRF cutoff", &UncertaintyParams::grf_cutoff_lo_hz,
     &UncertaintyParams::grf_cutoff_hi_hz},
    {"marker_cutoff", "hz", "Hz", "marker cutoff", &UncertaintyParams::marker_cutoff_lo_hz,
     &UncertaintyParams::marker_cutoff_hi_hz},
    {"contact_speed", "mps", "m/s", "contact speed threshold",
     &UncertaintyParams::contact_speed_lo_mps, &UncertaintyParams::contact_speed_hi_mps},
    {"contact_height", "m", "m", "contact height band", &UncertaintyParams::contact_height_lo_m,
     &UncertaintyParams::contact_height_hi_m},
}};

}  // namespace quadwalk
