#pragma once
// Qualisys Track Manager's TSV exports, as stored: the 3D marker export
// (`<name>.tsv` or `<name>_3d.tsv`) and the force export (`<name>_f_<N>.tsv`,
// one file per plate). Pure parsers of the text; units are QTM's (mm, N,
// N.m, local plate axes for forces) and are converted only by the trial
// format's reader (reader.cpp) with the shared plate module (stages/load/force_plate.hpp).

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace quadwalk::qtm {

// Header lines "KEY<TAB>value<TAB>value...", in file order.
struct TsvHeader {
  std::vector<std::pair<std::string, std::vector<std::string>>> entries;
  std::vector<long> line_numbers;  // 1-based line of each entry in the file (for messages)
  // First value of KEY, or nullptr.
  const std::string* find(std::string_view key) const;
  const std::vector<std::string>* values(std::string_view key) const;
  // The line KEY is on, or 0 when absent.
  long line(std::string_view key) const;
};

struct Markers3d {
  TsvHeader header;
  double rate_hz = 0.0;            // FREQUENCY
  long frames = 0;                 // NO_OF_FRAMES
  std::vector<std::string> names;  // MARKER_NAMES as written (e.g. "1 - Head")
  std::vector<long> frame;         // the Frame column
  std::vector<double> time_s;      // the Time column
  // One frames x 3 matrix per marker, mm, lab axes. NaN where missing: an
  // empty field, or the triple (0, 0, 0) that QTM writes for a gap.
  std::vector<Eigen::MatrixXd> positions_mm;
};

struct PlateForce {
  TsvHeader header;
  double rate_hz = 0.0;   // FREQUENCY
  long first_sample = 0;  // FIRST_SAMPLE
  std::string plate_name;
  std::string plate_type;
  bool local_coordinates = true;  // DESCRIPTION says "local (force plate) coordinates"
  // Corners in lab axes (mm), columns in the order +x+y, -x+y, -x-y, +x-y of
  // the plate's own axes (FORCE_PLATE_CORNER_POSX_POSY_X ...).
  Eigen::Matrix<double, 3, 4> corners_mm;
  double length_mm = 0.0, width_mm = 0.0;
  std::vector<long> sample;
  std::vector<double> time_s;
  Eigen::MatrixXd force_N;    // samples x 3, as stored (the force on the plate, plate axes)
  Eigen::MatrixXd moment_Nm;  // samples x 3, as stored
  Eigen::MatrixXd cop_mm;     // samples x 3, as stored (plate axes, from the surface centre)
};

// True when the text starts with a QTM TSV header key.
bool looks_like_qtm_tsv(std::string_view text);
// True for the force export (DATA_INCLUDED Force or a FORCE_PLATE_ key).
bool is_force_export(std::string_view text);

Markers3d parse_markers_3d(std::string_view text, const std::string& file);
PlateForce parse_force(std::string_view text, const std::string& file);

}  // namespace quadwalk::qtm
