#pragma once
// A small C3D writer, for tests and fuzzing seeds: writes exactly the
// parameters it is given (so tests can build files with the quirks readers
// must survive) in any of the three processor formats. Not a general export
// path of the pipeline.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "stages/load/formats/c3d/c3d.hpp"
#include "stages/load/raw.hpp"

namespace quadwalk::c3d {

struct WriteParam {
  std::string group;
  std::string name;
  ParamType type = ParamType::int16;
  std::vector<int> dims;       // empty = scalar
  std::vector<double> values;  // numeric types
  std::string chars;           // character type (already padded to dims)
  bool locked = false;
};

// Helpers building parameters.
WriteParam int_param(std::string group, std::string name, std::vector<double> values,
                     bool scalar = false);
WriteParam float_param(std::string group, std::string name, std::vector<double> values,
                       std::vector<int> dims = {});
WriteParam string_param(std::string group, std::string name, const std::string& value);
// A (len, n) character array, each string space-padded to the longest (or `len`).
WriteParam strings_param(std::string group, std::string name,
                         const std::vector<std::string>& values, int len = 0);

struct C3dWriteSpec {
  Processor processor = Processor::intel;
  bool float_storage = true;
  double point_scale = 0.1;  // magnitude; written negative for float storage
  double point_rate_hz = 100.0;
  int samples_per_frame = 1;
  long first_frame = 1;
  long frames = 0;
  // Header frame words; by default first_frame and first_frame + frames - 1
  // (saturated at 65535 as real writers do).
  long header_last_frame = -1;
  // Header word 3; by default channels x samples per frame (some writers store the channel
  // count alone).
  long header_analog_word = -1;
  std::vector<Eigen::MatrixXd> points;  // frames x 3 each, file units; NaN = invalid point
  Eigen::MatrixXd analog;               // (frames x samples_per_frame) x channels, stored numbers
  std::vector<WriteParam> params;       // POINT:DATA_START is added when absent
};

// Replaces the spec's parameter of p's group and name, or adds p when there is none.
void set_param(C3dWriteSpec& spec, const WriteParam& p);

// The usual POINT and ANALOG parameters for the spec's layout (labels,
// units "mm" and "N", ANALOG SCALE 1, OFFSET 0, GEN_SCALE 1).
std::vector<WriteParam> standard_parameters(const C3dWriteSpec& spec,
                                            const std::vector<std::string>& point_labels,
                                            const std::vector<std::string>& analog_labels);

std::string write_c3d(const C3dWriteSpec& spec);

// A trial (plain-text model) as a C3D file: markers in mm, float storage;
// the force on the animal as one TYPE-2 plate whose z axis points down
// (channels Fx, -Fy, -Fz and zero moments). The marker and force clocks must
// start together and the force rate must be an integer multiple of the
// marker rate; force samples beyond the last marker frame are dropped.
std::string write_raw_as_c3d(const Raw& raw, Processor processor = Processor::intel);

}  // namespace quadwalk::c3d
