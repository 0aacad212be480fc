#pragma once
// The plain-text trial format (docs/stages/load.md): pure parsers of grf.csv and markers.csv
// text. The format's reader (reader.cpp) reads the bytes through the FileCache.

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

}  // namespace quadwalk
