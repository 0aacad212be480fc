#pragma once
// The plain-text trial format (docs/spec/trial-format.md): pure parsers
// of the files' text. The folder adapter (trial_folder.hpp) reads the bytes.

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

#include "stages/load/raw.hpp"

namespace quadwalk {

struct ForceRecord {
  double rate_hz = 0.0;
  double t0_s = 0.0;
  Eigen::MatrixXd force_N;  // rows = samples; Fx, Fy, Fz
};

struct MarkerRecord {
  double rate_hz = 0.0;
  double t0_s = 0.0;
  std::vector<std::string> names;
  std::vector<Eigen::MatrixXd> positions_m;  // one M x 3 per marker
};

// grf.csv: columns time, Fx, Fy, Fz (any order, extra columns ignored).
ForceRecord parse_grf_csv(std::string_view text, const std::string& file);

// markers.csv: time plus <name>_x, <name>_y, <name>_z for each marker.
MarkerRecord parse_markers_csv(std::string_view text, const std::string& file);

// trial.yaml: dog, speed_label, notes, truth (ignored). Unknown keys are
// reported as warnings, not errors: the file is free-form metadata. The truth block is not
// parsed (see without_truth_block) unless the rest of the file fails to parse without it.
// The text with the lines of a top-level block mapping `truth:` emptied ("truth:" stays, with
// a null value), every line kept so that line numbers do not change. A `truth:` with a value
// on its own line (flow, anchor, tag, scalar) is kept as it is. The synthetic trials' truth
// block is most of the file and most of yaml-cpp's time (docs/performance.md).
std::string without_truth_block(std::string_view text);

TrialMeta parse_trial_yaml(std::string_view text, const std::string& file,
                           std::vector<std::string>& warnings);

}  // namespace quadwalk
