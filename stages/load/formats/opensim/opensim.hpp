#pragma once
// OpenSim's two text formats, as stored: `.trc` (marker trajectories) and
// `.mot` / `.sto` (a table with a header ending in `endheader`, e.g. ground
// reaction forces). OpenSim's ground frame has y up; the axis change to
// quadwalk's z-up lab is made by the format's reader (reader.cpp).

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace quadwalk::opensim {

struct Trc {
  std::string path_file_type;  // line 1, second field (e.g. "4")
  // The line-2 keys with their line-3 values (DataRate, CameraRate, NumFrames,
  // NumMarkers, Units, OrigDataRate, OrigDataStartFrame, OrigNumFrames).
  std::vector<std::pair<std::string, std::string>> header;
  // The sampling rate of the rows: from the Time column when it is uniform (the truth when it
  // disagrees with DataRate, as in a decimated trial, with a warning), else DataRate.
  double rate_hz = 0.0;
  double data_rate_hz = 0.0;  // DataRate as written
  std::string units;          // Units ("mm" or "m")
  std::vector<std::string> names;
  std::vector<long> frame;
  std::vector<double> time_s;
  std::vector<Eigen::MatrixXd> positions;  // frames x 3 per marker, in `units`; NaN = missing
  std::vector<std::string> warnings;       // non-fatal findings (Time against DataRate)
  const std::string* find(std::string_view key) const;
};

struct Mot {
  std::vector<std::pair<std::string, std::string>> header;  // key=value lines before endheader
  std::string name;  // the first header line when not key=value
  bool in_degrees = false;
  std::vector<std::string> columns;
  Eigen::MatrixXd data;  // rows x columns, as stored (first column usually time)
  long column(std::string_view label) const;  // -1 if absent
};

bool looks_like_trc(std::string_view text);
bool looks_like_mot(std::string_view text);

Trc parse_trc(std::string_view text, const std::string& file);

// The rate of a time column: (n - 1) / span, each sample within a quarter period of the uniform
// grid (tolerates times rounded in the file). InputError naming `what` otherwise.
double uniform_rate(const std::vector<double>& t, const std::string& file, const char* what);
Mot parse_mot(std::string_view text, const std::string& file);

}  // namespace quadwalk::opensim
