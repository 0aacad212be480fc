// The named steps of the C3D reader (parse_c3d: header, parameters, resolution, data) and of
// the plate physics (compute_plate_forces: baseline, corners, frame, origin, calibration,
// wrench, COP), each on its own, against values set by hand.

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <string>

#include "stages/common/errors.hpp"
#include "stages/load/formats/c3d/c3d.hpp"
#include "stages/load/formats/c3d/c3d_forceplate.hpp"
#include "tests/support/c3d_writer.hpp"
#include "tests/support/warnings.hpp"

using namespace quadwalk;
using namespace quadwalk::c3d;

namespace {

std::span<const std::uint8_t> span_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// 2 points, 3 channels at 2 samples per frame, 5 frames from frame 11, 100 Hz.
C3dWriteSpec spec(Processor proc = Processor::intel, bool float_storage = true) {
  C3dWriteSpec s;
  s.processor = proc;
  s.float_storage = float_storage;
  s.point_rate_hz = 100.0;
  s.samples_per_frame = 2;
  s.first_frame = 11;
  s.frames = 5;
  for (int p = 0; p < 2; ++p) s.points.push_back(Eigen::MatrixXd::Constant(5, 3, 10.0 + p));
  s.analog = Eigen::MatrixXd::Constant(10, 3, 4.0);
  s.params = standard_parameters(s, {"A", "B"}, {"c1", "c2", "c3"});
  return s;
}

void add(C3dFile& f, const std::string& group, const std::string& name, ParamType type,
         std::vector<double> values, std::vector<int> dims = {}) {
  Parameter p;
  p.group = group;
  p.name = name;
  p.type = type;
  p.values = std::move(values);
  p.dims = dims.empty() ? std::vector<int>{static_cast<int>(p.values.size())} : dims;
  f.parameters.push_back(std::move(p));
}

void add_text(C3dFile& f, const std::string& group, const std::string& name,
              const std::string& text) {
  Parameter p;
  p.group = group;
  p.name = name;
  p.type = ParamType::character;
  p.chars = text;
  p.dims = {static_cast<int>(text.size())};
  f.parameters.push_back(std::move(p));
}

using quadwalk::testing::has_warning;

}  // namespace

// --- parse_c3d's steps ---------------------------------------------------------

TEST(C3dHeaderStep, WordsAndProcessorAsWritten) {
  for (Processor proc : {Processor::intel, Processor::dec, Processor::mips}) {
    SCOPED_TRACE(processor_name(proc));
    const std::string bytes = write_c3d(spec(proc));
    C3dFile f;
    f.file = "h.c3d";
    parse_header(span_of(bytes), f);
    EXPECT_EQ(f.processor, proc);
    EXPECT_EQ(f.header.parameter_block, 2);
    EXPECT_EQ(f.header.points, 2);
    EXPECT_EQ(f.header.analog_per_frame, 6);  // 3 channels x 2 samples
    EXPECT_EQ(f.header.analog_samples_per_frame, 2);
    EXPECT_EQ(f.header.first_frame, 11);
    EXPECT_EQ(f.header.last_frame, 15);
    EXPECT_DOUBLE_EQ(f.header.scale, static_cast<double>(-0.1f));  // float storage: negative
    EXPECT_DOUBLE_EQ(f.header.frame_rate_hz, 100.0);
    EXPECT_TRUE(f.parameters.empty());  // the next step's
  }
}

TEST(C3dHeaderStep, NotAC3dNamesByteAndOffset) {
  std::string bytes = write_c3d(spec());
  bytes[1] = 0x51;
  C3dFile f;
  f.file = "x.c3d";
  try {
    parse_header(span_of(bytes), f);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "x.c3d");
    EXPECT_EQ(e.message(), "header at byte offset 1: byte 2 is not 0x50: not a C3D file");
  }
}

TEST(C3dParameterStep, GroupsAndParametersAsWritten) {
  const std::string bytes = write_c3d(spec(Processor::mips));
  C3dFile f;
  f.file = "p.c3d";
  parse_header(span_of(bytes), f);
  parse_parameter_section(span_of(bytes), f);
  const Parameter* rate = f.find("point", "rate");  // names compared case-insensitively
  ASSERT_NE(rate, nullptr);
  EXPECT_EQ(rate->type, ParamType::float32);
  EXPECT_EQ(rate->values, std::vector<double>{100.0});
  const Parameter* labels = f.find("ANALOG", "LABELS");
  ASSERT_NE(labels, nullptr);
  EXPECT_EQ(labels->strings(), (std::vector<std::string>{"c1", "c2", "c3"}));
  EXPECT_EQ(labels->dims, (std::vector<int>{2, 3}));
  EXPECT_EQ(f.point_labels.size(), 0u);  // resolution comes next
}

// POINT:SCALE decides the storage; a missing POINT:RATE and missing labels come from the
// header, each said in a warning.
TEST(C3dResolveStep, PointsFromParametersAndHeader) {
  C3dFile f;
  f.file = "r.c3d";
  f.header.points = 2;
  f.header.first_frame = 1;
  f.header.last_frame = 10;
  f.header.scale = -0.1;
  f.header.frame_rate_hz = 50.0;
  add(f, "POINT", "SCALE", ParamType::float32, {0.25});
  add_text(f, "POINT", "UNITS", "m");
  add(f, "POINT", "LABELS", ParamType::character, {});
  f.parameters.back().chars = "trunk";
  f.parameters.back().dims = {5, 1};
  resolve_points(f);
  EXPECT_FALSE(f.float_storage);  // POINT:SCALE > 0: int16, whatever the header says
  EXPECT_DOUBLE_EQ(f.point_scale, 0.25);
  EXPECT_DOUBLE_EQ(f.point_rate_hz, 50.0);
  EXPECT_EQ(f.point_units, "m");
  EXPECT_EQ(f.point_labels, (std::vector<std::string>{"trunk", "point_2"}));
  EXPECT_EQ(f.frames(), 10);
  EXPECT_TRUE(has_warning(f.warnings, "POINT:RATE missing"));
  EXPECT_TRUE(has_warning(f.warnings, "differ in sign"));
  EXPECT_TRUE(has_warning(f.warnings, "POINT:LABELS names 1 of 2"));
}

// Channels = header words / samples per frame; SCALE and OFFSET padded (1, 0) with warnings;
// GEN_SCALE 0 read as 1; FORMAT UNSIGNED turns a negative int16 OFFSET into offset + 65536.
TEST(C3dResolveStep, AnalogScalesOffsetsAndFormat) {
  C3dFile f;
  f.file = "a.c3d";
  f.point_rate_hz = 100.0;
  f.header.analog_per_frame = 6;
  f.header.analog_samples_per_frame = 2;
  add(f, "ANALOG", "RATE", ParamType::float32, {200.0});
  add(f, "ANALOG", "SCALE", ParamType::float32, {2.0, 3.0});
  add(f, "ANALOG", "OFFSET", ParamType::int16, {-1.0});
  add(f, "ANALOG", "GEN_SCALE", ParamType::float32, {0.0});
  add_text(f, "ANALOG", "FORMAT", "UNSIGNED");
  resolve_analog(f);
  EXPECT_EQ(f.samples_per_frame, 2);
  EXPECT_DOUBLE_EQ(f.analog_rate_hz, 200.0);
  EXPECT_EQ(f.analog_labels, (std::vector<std::string>{"channel_1", "channel_2", "channel_3"}));
  EXPECT_EQ(f.analog_scale, (std::vector<double>{2.0, 3.0, 1.0}));
  EXPECT_EQ(f.analog_offset, (std::vector<double>{65535.0, 0.0, 0.0}));
  EXPECT_TRUE(f.analog_unsigned);
  EXPECT_DOUBLE_EQ(f.analog_gen_scale, 1.0);
  EXPECT_TRUE(has_warning(f.warnings, "ANALOG:SCALE has 2 values for 3 channels"));
  EXPECT_TRUE(has_warning(f.warnings, "ANALOG:OFFSET has 1 values for 3 channels"));
  EXPECT_TRUE(has_warning(f.warnings, "ANALOG:GEN_SCALE is 0; taken as 1"));
  // 300 Hz over 100 Hz is 3 samples per frame, but the header stores 2.
  f.parameters.front().values = {300.0};
  EXPECT_THROW(resolve_analog(f), InputError);
}

// The data step reads what the steps before it resolved: (stored - OFFSET) x SCALE x GEN_SCALE.
TEST(C3dDataStep, AnalogValuesFromTheResolvedScales) {
  C3dWriteSpec s = spec(Processor::intel, false);  // int16 storage
  s.analog = Eigen::MatrixXd::Constant(10, 3, 40.0);
  const std::string bytes = write_c3d(s);
  C3dFile f;
  f.file = "d.c3d";
  parse_header(span_of(bytes), f);
  parse_parameter_section(span_of(bytes), f);
  resolve_points(f);
  resolve_analog(f);
  f.analog_offset = {0.0, 10.0, 40.0};  // as if the file said so
  f.analog_scale = {0.5, 2.0, 1.0};
  f.analog_gen_scale = 3.0;
  read_data_section(span_of(bytes), f);
  ASSERT_EQ(f.analog.rows(), 10);
  EXPECT_DOUBLE_EQ(f.analog(7, 0), 40.0 * 0.5 * 3.0);
  EXPECT_DOUBLE_EQ(f.analog(7, 1), 30.0 * 2.0 * 3.0);
  EXPECT_DOUBLE_EQ(f.analog(7, 2), 0.0);
  ASSERT_EQ(f.points.size(), 2u);
  EXPECT_NEAR(f.points[1](4, 2), 11.0, 0.05);  // int16 x 0.1 mm
  // One byte short of the last frame (5 frames of 4 x 2 + 6 int16 words, 28 bytes each, from
  // the data block): named by section, offset and frame.
  const std::size_t dstart = static_cast<std::size_t>(f.header.data_block - 1) * 512;
  C3dFile g = f;
  try {
    read_data_section(span_of(bytes.substr(0, dstart + 5 * 28 - 1)), g);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("data section at byte offset " + std::to_string(dstart + 4 * 28)),
              std::string::npos)
        << e.what();
    EXPECT_NE(e.message().find("frame 5 of 5"), std::string::npos) << e.what();
  }
}

// --- compute_plate_forces's steps ----------------------------------------------

TEST(PlateSteps, ZeroBaselineRows) {
  C3dFile f;
  f.first_frame = 1;
  f.last_frame = 5;
  f.samples_per_frame = 2;
  add(f, "FORCE_PLATFORM", "ZERO", ParamType::int16, {2, 3});
  std::vector<std::string> w;
  const auto rows = zero_baseline(f, {}, w);
  ASSERT_TRUE(rows.has_value());
  EXPECT_EQ(rows->first, 2);  // frame 2 starts at analog row 2
  EXPECT_EQ(rows->count, 4);  // frames 2..3, 2 samples each
  ForcePlateParams off;
  off.zero_baseline = false;
  EXPECT_FALSE(zero_baseline(f, off, w).has_value());
  f.parameters.back().values = {0, 0};
  EXPECT_FALSE(zero_baseline(f, {}, w).has_value());
  EXPECT_TRUE(w.empty());
  f.parameters.back().values = {50, 60};
  EXPECT_FALSE(zero_baseline(f, {}, w).has_value());
  EXPECT_TRUE(has_warning(w, "does not lie within the 5 stored frames"));
}

TEST(PlateSteps, CornersInMillimetresWhateverThePointUnits) {
  C3dFile f;
  f.point_units = "m";
  std::vector<double> v;
  for (int i = 0; i < 24; ++i) v.push_back(0.001 * i);
  add(f, "FORCE_PLATFORM", "CORNERS", ParamType::float32, v, {3, 4, 2});
  const auto c = plate_corners_mm(f, 1, "plate 2");
  EXPECT_DOUBLE_EQ(c(0, 0), 12.0);  // plate 2, corner 1, x: value 12 x 1000 mm/m
  EXPECT_DOUBLE_EQ(c(2, 3), 23.0);  // corner 4, z
  EXPECT_THROW(plate_corners_mm(f, 2, "plate 3"), InputError);
}

TEST(PlateSteps, FrameInMetresAndTheTiltWarning) {
  C3dFile f;
  Eigen::Matrix<double, 3, 4> c;
  c << 300, -300, -300, 300,  // x
      -200, -200, 200, 200,   // y
      0, 0, 0, 0;
  std::vector<std::string> w;
  const PlateFrame fr = plate_frame(f, c, "plate 1", w);
  EXPECT_DOUBLE_EQ(fr.plate_to_lab(2, 2), -1.0);  // z down
  EXPECT_EQ(fr.centre, Eigen::Vector3d::Zero());
  EXPECT_TRUE(w.empty());
  // A plate in the x-z plane: a y-up laboratory (resolve_lab_up says so), not a tilt.
  Eigen::Matrix<double, 3, 4> wall;
  wall << 300, -300, -300, 300, 0, 0, 0, 0, 200, 200, -200, -200;
  plate_frame(f, wall, "plate 1", w);
  EXPECT_TRUE(w.empty());
  // Tilted by 45 degrees about x: along no lab axis.
  Eigen::Matrix<double, 3, 4> tilted;
  tilted << 300, -300, -300, 300, -200, -200, 200, 200, 200, 200, -200, -200;
  plate_frame(f, tilted, "plate 1", w);
  EXPECT_TRUE(has_warning(w, "plate 1: its normal")) << (w.empty() ? "" : w[0]);
  EXPECT_TRUE(has_warning(w, "is along no lab axis (a tilted plate)"));
}

TEST(PlateSteps, OriginSignFixAsTheTypeRequires) {
  C3dFile f;
  add(f, "FORCE_PLATFORM", "ORIGIN", ParamType::float32, {5, 7, 40, 5, 7, -40}, {3, 2});
  std::vector<std::string> w;
  EXPECT_EQ(plate_origin(f, 0, 2, "p", w), Eigen::Vector3d(-5, -7, -40));  // whole vector
  EXPECT_EQ(plate_origin(f, 0, 3, "p", w), Eigen::Vector3d(5, 7, -40));    // Kistler: z only
  EXPECT_EQ(w.size(), 2u);
  EXPECT_EQ(plate_origin(f, 1, 2, "p", w), Eigen::Vector3d(5, 7, -40));  // already negative
  EXPECT_EQ(w.size(), 2u);
  EXPECT_EQ(plate_origin(f, 2, 2, "p", w), Eigen::Vector3d::Zero());  // missing
  EXPECT_TRUE(has_warning(w, "ORIGIN missing"));
}

TEST(PlateSteps, CalibrationMatrixOrderAndZeros) {
  C3dFile f;
  std::vector<double> v(36);
  for (int i = 0; i < 36; ++i) v[static_cast<std::size_t>(i)] = i;
  add(f, "FORCE_PLATFORM", "CAL_MATRIX", ParamType::float32, v, {6, 6, 1});
  std::vector<std::string> w;
  const auto cal = plate_calibration(f, 0, 4, "p", w);
  ASSERT_TRUE(cal.has_value());
  EXPECT_DOUBLE_EQ((*cal)(1, 2), 1 + 6 * 2);  // first dimension fastest: r + 6 j
  add_text(f, "FORCE_PLATFORM", "MATRIX_STORE", "BYROW");
  EXPECT_DOUBLE_EQ((*plate_calibration(f, 0, 4, "p", w))(1, 2), 6 * 1 + 2);
  EXPECT_FALSE(plate_calibration(f, 0, 2, "p", w).has_value());  // TYPE 2: ignored
  EXPECT_TRUE(has_warning(w, "present (non-zero) but ignored"));
  f.parameters.front().values.assign(36, 0.0);
  EXPECT_EQ(*plate_calibration(f, 0, 4, "p", w), (Eigen::Matrix<double, 6, 6>::Identity()));
  EXPECT_TRUE(has_warning(w, "all zeros; taken as the identity"));
  EXPECT_THROW(plate_calibration(f, 1, 4, "p", w), InputError);  // too short for plate 2
}

// TYPE 3 (Kistler): eight sensor channels into F and M about the plate origin, a and b the
// sensor spacings. One sensor loaded (fz1 = 100 N) at a = 120, b = 200 mm.
TEST(PlateSteps, KistlerWrenchFromOneSensor) {
  C3dFile f;
  PlateDescription d;
  d.type = 3;
  Eigen::MatrixXd ch = Eigen::MatrixXd::Zero(1, 8);
  ch(0, 4) = 100.0;
  ch(0, 0) = 3.0;  // fx12
  ch(0, 2) = 5.0;  // fy14
  std::vector<std::string> w;
  const PlateWrench r =
      plate_wrench(f, d, ch, Eigen::Vector3d(120, 200, -50), std::nullopt, "p", w);
  EXPECT_EQ(r.force_N.row(0), Eigen::RowVector3d(3, 5, 100));
  EXPECT_DOUBLE_EQ(r.moment_Nmm(0, 0), 200.0 * 100.0);               // b (fz1)
  EXPECT_DOUBLE_EQ(r.moment_Nmm(0, 1), -120.0 * 100.0);              // a (-fz1)
  EXPECT_DOUBLE_EQ(r.moment_Nmm(0, 2), 200.0 * -3.0 + 120.0 * 5.0);  // b (-fx12) + a fy14
  EXPECT_EQ(r.cop_mm.size(), 0);
}

// TYPE 2 COP on the surface 40 mm above the plate origin: F = (10, 0, -200) N,
// M = (Mx, My, Mz) from a point P = (px, py, oz) = (30, -20, -40) mm and Tz = 500 N.mm:
// M = P x F + (0, 0, Tz).
TEST(PlateSteps, CopAndFreeMomentFromTheWrench) {
  const Eigen::Vector3d P(30, -20, -40), F(10, 0, -200);
  const Eigen::Vector3d M = P.cross(F) + Eigen::Vector3d(0, 0, 500);
  PlateWrench w;
  w.force_N = F.transpose();
  w.moment_Nmm = M.transpose();
  PlateResult pr;
  pr.plate_to_lab = (Eigen::Matrix3d() << 1, 0, 0, 0, -1, 0, 0, 0, -1).finished();
  pr.centre_m = Eigen::Vector3d(1.0, 0.5, 0.0);
  plate_cop(pr, w, Eigen::Vector3d(0, 0, -40), 1.0, {});
  // Lab COP = centre + R (px, py, 0) mm.
  EXPECT_NEAR(pr.cop_m(0, 0), 1.0 + 0.030, 1e-12);
  EXPECT_NEAR(pr.cop_m(0, 1), 0.5 + 0.020, 1e-12);
  EXPECT_NEAR(pr.cop_m(0, 2), 0.0, 1e-12);
  // The free moment on the animal about the lab vertical: Tz in N.m x R(2, 2).
  EXPECT_NEAR(pr.free_moment_Nm(0), -0.5, 1e-12);
  // Below the threshold: no COP, no free moment.
  w.force_N(0, 2) = -5.0;
  plate_cop(pr, w, Eigen::Vector3d(0, 0, -40), 1.0, {});
  EXPECT_TRUE(pr.cop_m.row(0).array().isNaN().all());
  EXPECT_EQ(pr.free_moment_Nm(0), 0.0);
}
