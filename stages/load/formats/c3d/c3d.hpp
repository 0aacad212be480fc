#pragma once
// A C3D file as stored: header, parameter section (groups and parameters of
// any type and dimensions) and data section (3D points, analog samples),
// written from c3d.org's "The C3D File Format User Guide". This module models
// the file faithfully and derives nothing physical; force-plate physics is in
// c3d_forceplate.hpp.
//
// Parsing is pure (a byte buffer in, a model out) so it can be fuzzed: every
// read is bounds-checked, and a truncated or inconsistent file gives an
// InputError whose message names the section and the byte offset.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "stages/load/file_cache.hpp"

namespace quadwalk::c3d {

// Byte 4 of the parameter section: 84 Intel, 85 DEC (VAX floats), 86 MIPS (big-endian).
enum class Processor { intel, dec, mips };
const char* processor_name(Processor p);  // "intel", "dec", "mips"

// Parameter data types as coded in the file.
enum class ParamType : int { character = -1, byte = 1, int16 = 2, float32 = 4 };

struct Parameter {
  std::string group;  // owning group's name (upper case as stored)
  std::string name;
  std::string description;
  ParamType type = ParamType::character;
  bool locked = false;
  std::vector<int> dims;       // as stored; the first dimension varies fastest
  std::vector<double> values;  // numeric types, in storage order (int16 signed, byte unsigned)
  std::string chars;           // character type: the raw bytes, in storage order
  std::size_t offset = 0;      // byte offset of the parameter's record in the file

  // Number of stored elements (product of dims, 1 for a scalar).
  std::size_t count() const;
  // Character data split along the first dimension, NUL and space padding trimmed.
  std::vector<std::string> strings() const;
  // The i-th numeric value as an integer; int16 values are reinterpreted as
  // unsigned 16-bit when `as_uint16` (counts that may exceed 32767).
  long integer(std::size_t i = 0, bool as_uint16 = false) const;
};

struct Group {
  int id = 0;  // positive group number
  std::string name;
  std::string description;
  bool locked = false;
};

// The 512-byte header block, as stored.
struct Header {
  int parameter_block = 0;           // byte 1
  int points = 0;                    // word 2
  int analog_per_frame = 0;          // word 3: analog channels x samples per frame
  long first_frame = 0;              // word 4 (unsigned 16-bit)
  long last_frame = 0;               // word 5 (unsigned 16-bit)
  int max_interpolation_gap = 0;     // word 6
  double scale = 0.0;                // words 7-8 (float); negative = float storage
  long data_block = 0;               // word 9 (unsigned 16-bit)
  int analog_samples_per_frame = 0;  // word 10
  double frame_rate_hz = 0.0;        // words 11-12 (float)
};

struct C3dFile {
  std::string file;
  std::size_t file_bytes = 0;  // the file's size: it settles header/parameter conflicts
  Processor processor = Processor::intel;
  Header header;
  int parameter_blocks = 0;  // byte 3 of the parameter section
  std::vector<Group> groups;
  std::vector<Parameter> parameters;

  // What the data section holds, resolved from header and parameters.
  bool float_storage = false;  // POINT:SCALE (or header scale) negative
  double point_scale = 0.0;    // |POINT:SCALE|: integer coordinates x scale; residual unit
  double point_rate_hz = 0.0;
  double analog_rate_hz = 0.0;
  int samples_per_frame = 0;         // analog samples per point frame
  long analog_values_per_frame = 0;  // channels x samples per frame (header word 3, resolved)
  long first_frame = 0;              // 1-based frame numbers as the lab software numbered them
  long last_frame = 0;
  // POINT:UNITS trimmed ("mm" when missing); an unambiguous prefix of a unit's name ("mete")
  // is replaced by the unit ("m"), with a warning.
  std::string point_units;

  std::vector<std::string> point_labels;
  std::vector<std::string> point_descriptions;
  // One frames x 3 matrix per point, in POINT:UNITS, as stored (integer data
  // multiplied by the point scale). NaN where the residual word marks the
  // point invalid (negative).
  std::vector<Eigen::MatrixXd> points;
  // frames x points: the residual (low byte x point scale), -1 where invalid,
  // 0 where interpolated/computed.
  Eigen::MatrixXd residuals;
  Eigen::MatrixXi camera_masks;  // frames x points: high byte of the residual word

  std::vector<std::string> analog_labels;
  std::vector<std::string> analog_descriptions;
  std::vector<std::string> analog_units;
  std::vector<double> analog_offset;  // ANALOG:OFFSET per channel (0 when missing)
  std::vector<double> analog_scale;   // ANALOG:SCALE per channel (1 when missing)
  double analog_gen_scale = 1.0;      // ANALOG:GEN_SCALE (0 is read as 1, with a warning)
  bool analog_unsigned = false;       // ANALOG:FORMAT "UNSIGNED" (integer storage)
  // samples x channels, in the channels' units: (stored - OFFSET) x SCALE x
  // GEN_SCALE, for integer and float storage alike.
  Eigen::MatrixXd analog;

  std::vector<std::string> warnings;

  long frames() const { return last_frame - first_frame + 1; }
  // nullptr when the group or parameter is absent (names compared case-insensitively).
  const Parameter* find(std::string_view group, std::string_view name) const;
  // Labels of a character parameter and its continuations NAME2, NAME3, ...
  // (used when more than 255 points or channels), concatenated.
  std::vector<std::string> strings_with_continuations(std::string_view group,
                                                      std::string_view name) const;
  // Numbers of NAME, NAME2, NAME3, ... concatenated.
  std::vector<double> values_with_continuations(std::string_view group,
                                                std::string_view name) const;
};

// Parses a whole C3D file held in memory. `file` names it in errors.
C3dFile parse_c3d(std::span<const std::uint8_t> bytes, const std::string& file);
inline C3dFile parse_c3d(std::string_view bytes, const std::string& file) {
  return parse_c3d(std::span<const std::uint8_t>(
                       reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
                   file);
}

// The steps of parse_c3d, in order (as ezc3d splits its reader: header, parameters, data, with
// the resolution of the parameters that shape the data a step of its own). Each fills its part
// of `f` from the whole file's `bytes` (f.file names the file in errors) and relies on the
// steps before it.
//   header: the 512-byte header block, the processor (byte 4 of the parameter section) and
//   the parameter section's block count.
void parse_header(std::span<const std::uint8_t> bytes, C3dFile& f);
//   parameters: the groups and parameters (any type, up to 7 dimensions); parameters of an
//   undefined group are kept under GROUPn with a warning.
void parse_parameter_section(std::span<const std::uint8_t> bytes, C3dFile& f);
//   resolution of the points: POINT:SCALE (storage and scale), POINT:RATE, the frame range
//   (header, TRIAL:ACTUAL_*_FIELD, POINT:LONG_FRAMES), POINT:UNITS, labels and descriptions.
void resolve_points(C3dFile& f);
//   resolution of the analog channels: their count, ANALOG:RATE, labels, units, SCALE, OFFSET,
//   GEN_SCALE and FORMAT.
void resolve_analog(C3dFile& f);
//   data: the points, residuals, camera masks and the scaled analog samples of every frame.
void read_data_section(std::span<const std::uint8_t> bytes, C3dFile& f);

// Reads a C3D file through the trial's FileCache (a private one when null): the file is read
// once and its bytes serve the hash and the parse.
C3dFile read_c3d(const std::filesystem::path& path, FileCache* files = nullptr);

// True when the bytes look like a C3D file (header byte 2 is 0x50 and the
// parameter section it points to starts with the 0x50 key).
bool looks_like_c3d(std::span<const std::uint8_t> bytes);

// Converts a length in `units` ("mm", "m", "cm", or their names "millimeters", "metres", ...,
// in any case) to metres; 0 if unknown.
double metres_per_unit(std::string_view units);
// The unit ("mm", "cm", "m") whose name `units` is an unambiguous prefix of ("mete": "m",
// "milli": "mm"); empty when none or several.
std::string length_unit_from_prefix(std::string_view units);

}  // namespace quadwalk::c3d
