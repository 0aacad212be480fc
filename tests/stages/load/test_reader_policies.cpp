// The readers' policies (docs/formats.md, "Policies") on small synthetic files that reproduce
// what real lab files do: a loaded ZERO window, a zero-filled tail, y-normal plates, a header
// whose frames or analog word disagree with the file's size, a truncated unit, a malformed
// plate, a TRC whose line 3 has double tabs or whose Time column disagrees with DataRate.

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <algorithm>
#include <any>
#include <cmath>
#include <fstream>
#include <numbers>

#include "stages/common/errors.hpp"
#include "stages/common/param_field.hpp"
#include "stages/common/stage.hpp"
#include "stages/load/force_plate.hpp"
#include "stages/load/formats/c3d/c3d.hpp"
#include "stages/load/formats/c3d/c3d_forceplate.hpp"
#include "stages/load/formats/opensim/opensim.hpp"
#include "stages/load/lab_files.hpp"
#include "stages/load/load_stage.hpp"
#include "tests/support/c3d_writer.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/warnings.hpp"

using namespace quadwalk;
using namespace quadwalk::c3d;
using quadwalk::testing::TempDir;

namespace {

using quadwalk::testing::has_warning;

// Amplifier noise: deterministic, a fraction of a newton, never constant.
double noise(Eigen::Index i) {
  const auto x = static_cast<double>(i);
  return 0.4 * std::sin(1.3 * x) + 0.25 * std::cos(2.9 * x);
}

// A 400 x 600 mm plate centred at `c` (mm) whose plate z axis points down along -up: in a z-up
// lab the plate axes are lab (x, -y, -z); in a y-up lab (x, z, -y).
Eigen::Matrix<double, 3, 4> corners(const Eigen::Vector3d& c, bool y_up) {
  const double hx = 200.0, hy = 300.0;
  const Eigen::Vector3d ex(1, 0, 0);
  const Eigen::Vector3d ey = y_up ? Eigen::Vector3d(0, 0, 1) : Eigen::Vector3d(0, -1, 0);
  Eigen::Matrix<double, 3, 4> k;
  k.col(0) = c + hx * ex + hy * ey;
  k.col(1) = c - hx * ex + hy * ey;
  k.col(2) = c - hx * ex - hy * ey;
  k.col(3) = c + hx * ex - hy * ey;
  return k;
}

struct Plate {
  Eigen::Matrix<double, 3, 4> corners_mm;
  Eigen::MatrixXd ch;  // samples x 6: Fx, Fy, Fz (N), Mx, My, Mz (N.mm), plate axes as stored
};

// TYPE-2 plates (float storage, SCALE 1), one marker fixed at `marker_mm`, 100 Hz, one analog
// sample per frame.
C3dWriteSpec plates_file(const std::vector<Plate>& plates, std::vector<double> zero,
                         const Eigen::Vector3d& marker_mm) {
  C3dWriteSpec s;
  s.point_rate_hz = 100.0;
  s.samples_per_frame = 1;
  s.frames = plates.front().ch.rows();
  s.points.push_back(marker_mm.transpose().replicate(s.frames, 1));
  s.analog.resize(s.frames, static_cast<Eigen::Index>(6 * plates.size()));
  std::vector<std::string> labels, units;
  std::vector<double> channel, corner, origin;
  for (std::size_t p = 0; p < plates.size(); ++p) {
    s.analog.middleCols(static_cast<Eigen::Index>(6 * p), 6) = plates[p].ch;
    for (int k = 0; k < 6; ++k) {
      // Appended, not "p" + to_string(...): GCC 12's -Wrestrict misfires on that at -O3.
      std::string label = "p";
      label += std::to_string(p + 1);
      label += '_';
      label += std::to_string(k + 1);
      labels.push_back(label);
      units.push_back(k < 3 ? "N" : "Nmm");
      channel.push_back(static_cast<double>(6 * p + static_cast<std::size_t>(k) + 1));
    }
    for (int c = 0; c < 4; ++c) {
      for (int a = 0; a < 3; ++a) corner.push_back(plates[p].corners_mm(a, c));
    }
    origin.insert(origin.end(), {0.0, 0.0, -40.0});
  }
  s.params = standard_parameters(s, {"M"}, labels);
  for (auto& q : s.params) {
    if (q.group == "ANALOG" && q.name == "UNITS") q = strings_param("ANALOG", "UNITS", units);
  }
  const auto np = static_cast<int>(plates.size());
  s.params.push_back(int_param("FORCE_PLATFORM", "USED", {static_cast<double>(np)}, true));
  s.params.push_back(int_param("FORCE_PLATFORM", "TYPE", std::vector<double>(plates.size(), 2)));
  s.params.push_back(int_param("FORCE_PLATFORM", "ZERO", zero));
  s.params.push_back(float_param("FORCE_PLATFORM", "CORNERS", corner, {3, 4, np}));
  s.params.push_back(float_param("FORCE_PLATFORM", "ORIGIN", origin, {3, np}));
  s.params.push_back(
      WriteParam{"FORCE_PLATFORM", "CHANNEL", ParamType::int16, {6, np}, channel, {}});
  return s;
}

// A plate's channels: vertical output `fz` per sample (plate axes, stored sign: a loaded
// z-down plate reads negative), shear `fy`, no moments.
Eigen::MatrixXd channels(const Eigen::VectorXd& fz, double fy = 0.0) {
  Eigen::MatrixXd ch = Eigen::MatrixXd::Zero(fz.size(), 6);
  ch.col(2) = fz;
  for (Eigen::Index i = 0; i < fz.size(); ++i) ch(i, 1) = fy + noise(i + 7);
  return ch;
}

// A stance: 0 before `from`, a half sine of `peak_N` (as a load: stored negative) for `n`
// samples, 0 after; plus noise everywhere and an amplifier offset.
Eigen::VectorXd stance(Eigen::Index total, Eigen::Index from, Eigen::Index n, double peak_N,
                       double offset_N = 0.0) {
  Eigen::VectorXd fz(total);
  for (Eigen::Index i = 0; i < total; ++i) {
    double load = 0.0;
    if (i >= from && i < from + n) {
      load = peak_N * std::sin(std::numbers::pi * static_cast<double>(i - from) /
                               static_cast<double>(n - 1));
    }
    fz(i) = -load + offset_N + noise(i);
  }
  return fz;
}

PlateForces forces_of(const C3dWriteSpec& s, const ForcePlateParams& p = {}) {
  return compute_plate_forces(parse_c3d(write_c3d(s), "policy.c3d"), p);
}

const Eigen::Vector3d kZCentre(1000, 500, 0);

}  // namespace

// --- ZERO ----------------------------------------------------------------------

// A subject standing on the plate through the ZERO frames (FunctionalStatic.c3d): subtracting
// them would wipe the 300 N out. The window is skipped, saying why, and the load stays.
TEST(ZeroPolicy, LoadedWindowIsNoBaseline) {
  Eigen::VectorXd fz(200);
  for (Eigen::Index i = 0; i < 200; ++i)
    fz(i) = -300.0 + 3.0 * std::sin(0.05 * static_cast<double>(i)) + noise(i);
  const PlateForces r = forces_of(plates_file({{corners(kZCentre, false), channels(fz)}}, {1, 10},
                                              Eigen::Vector3d(1000, 500, 900)));
  ASSERT_EQ(r.plates.size(), 1u);
  EXPECT_FALSE(r.plates[0].baseline_subtracted);
  EXPECT_FALSE(r.plates[0].negated);
  EXPECT_TRUE(has_warning(r.warnings, "ZERO frames are no baseline: the plate is loaded there"));
  EXPECT_NEAR(r.total_N.col(2).mean(), 300.0, 2.0);
}

// An unloaded, quiet window with a 25 N amplifier offset: it is a baseline; the stance's peak
// then reads 600 N (not 575 N) and the unloaded plate 0.
TEST(ZeroPolicy, UnloadedQuietWindowIsSubtracted) {
  const Eigen::VectorXd fz = stance(200, 40, 80, 600.0, 25.0);
  const PlateForces r = forces_of(plates_file({{corners(kZCentre, false), channels(fz)}}, {1, 20},
                                              Eigen::Vector3d(1000, 500, 900)));
  EXPECT_TRUE(r.plates[0].baseline_subtracted);
  EXPECT_FALSE(has_warning(r.warnings, "no baseline"));
  EXPECT_NEAR(r.total_N.col(2).maxCoeff(), 600.0, 1.5);
  EXPECT_NEAR(r.total_N(150, 2), 0.0, 1.5);
}

// A foot already on the plate in the ZERO frames: the window is not quiet (and loaded), so it
// is no baseline; the stored (offset-free) force is kept.
TEST(ZeroPolicy, WindowDuringStanceIsNoBaseline) {
  const Eigen::VectorXd fz = stance(200, 0, 60, 500.0);
  const PlateForces r = forces_of(plates_file({{corners(kZCentre, false), channels(fz)}}, {1, 20},
                                              Eigen::Vector3d(1000, 500, 900)));
  EXPECT_FALSE(r.plates[0].baseline_subtracted);
  EXPECT_TRUE(has_warning(r.warnings, "ZERO frames are no baseline"));
  EXPECT_NEAR(r.total_N.col(2).maxCoeff(), 500.0, 1.0);
  EXPECT_NEAR(r.total_N(150, 2), 0.0, 1.0);
}

// ZERO = [1, 0] is the writers' "no baseline": none, and nothing to warn about.
TEST(ZeroPolicy, OneZeroMeansNone) {
  C3dFile f;
  f.first_frame = 1;
  f.last_frame = 5;
  f.samples_per_frame = 1;
  Parameter z;
  z.group = "FORCE_PLATFORM";
  z.name = "ZERO";
  z.type = ParamType::int16;
  z.dims = {2};
  z.values = {1, 0};
  f.parameters.push_back(z);
  std::vector<std::string> w;
  EXPECT_FALSE(zero_baseline(f, {}, w).has_value());
  EXPECT_TRUE(w.empty());
}

// --- sign ----------------------------------------------------------------------

// A stance, then a zero-filled tail that decodes to a large constant on the plate's vertical
// output (sample21.c3d): averaging all samples, the tail outvotes the stance. Constant runs do
// not vote and are set missing; the stance keeps its (correct, upward) sign.
TEST(SignPolicy, ConstantFillerDoesNotVote) {
  const Eigen::MatrixXd ch = channels(stance(400, 10, 90, 800.0));
  // Stored = value + OFFSET; the tail is stored as raw 0 on every channel, which decodes to
  // -OFFSET: 2883 N along the plate's z (down), the writer's filler.
  const std::vector<double> offset = {10, -20, -2883, 5, 5, 5};
  C3dWriteSpec s =
      plates_file({{corners(kZCentre, false), ch}}, {0, 0}, Eigen::Vector3d(1000, 500, 900));
  for (Eigen::Index c = 0; c < 6; ++c)
    s.analog.col(c).array() += offset[static_cast<std::size_t>(c)];
  s.analog.bottomRows(300).setZero();
  for (auto& p : s.params) {
    if (p.group == "ANALOG" && p.name == "OFFSET") p = int_param("ANALOG", "OFFSET", offset);
  }
  // The old rule's arithmetic: the tail's "downward" total exceeds the stance's upward total.
  ASSERT_GT(2883.0 * 300, 800.0 * 2.0 / std::numbers::pi * 90);
  const PlateForces r = forces_of(s);
  EXPECT_FALSE(r.plates[0].negated);
  EXPECT_NEAR(r.total_N.col(2).head(100).maxCoeff(), 800.0, 1.0);
  EXPECT_TRUE(std::isnan(r.total_N(200, 2)));
  EXPECT_TRUE(std::isnan(r.plates[0].cop_m(399, 0)));
  EXPECT_TRUE(
      has_warning(r.warnings, "300 analog samples from frame 101 on hold every channel's raw 0"));
  EXPECT_TRUE(has_warning(r.warnings, "(-2883 N along the vertical)"));
}

// Loaded, varying samples pointing down in the lab: the plate stores the force on the plate,
// and is negated, saying so.
TEST(SignPolicy, ForceOnThePlateIsNegated) {
  const Eigen::VectorXd fz = -stance(200, 40, 80, 600.0);
  const PlateForces r = forces_of(
      plates_file({{corners(kZCentre, false), channels(fz)}}, {0, 0}, Eigen::Vector3d(0, 0, 900)));
  EXPECT_TRUE(r.plates[0].negated);
  EXPECT_TRUE(has_warning(r.warnings, "negated"));
  EXPECT_NEAR(r.total_N.col(2).maxCoeff(), 600.0, 1.0);
}

TEST(SignPolicy, ConstantRunsAndTheVerticalOfTheCheck) {
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(30, 3);
  for (Eigen::Index i = 0; i < 30; ++i) f(i, 0) = noise(i);
  f.middleRows(5, kConstantRun).setConstant(7.0);       // a run of exactly kConstantRun
  f.middleRows(20, kConstantRun - 1).setConstant(3.0);  // one short of it
  const std::vector<bool> c = constant_runs(f);
  for (Eigen::Index i = 0; i < 30; ++i) {
    EXPECT_EQ(c[static_cast<std::size_t>(i)], i >= 5 && i < 5 + kConstantRun) << i;
  }
  // Along y: 100 N up in two varying samples against a 40 N constant run pointing down.
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(14, 3);
  g(0, 1) = 100.0;
  g(1, 1) = 101.0;
  g.bottomRows(12).col(1).setConstant(-40.0);
  EXPECT_FALSE(points_down_when_loaded(g, {}, Eigen::Vector3d::UnitY()));
  g.bottomRows(12).col(1) = Eigen::VectorXd::LinSpaced(12, -40.0, -41.0);  // varying: it votes
  EXPECT_TRUE(points_down_when_loaded(g, {}, Eigen::Vector3d::UnitY()));
}

// --- lab axes ------------------------------------------------------------------

// Each rotation is proper (det +1), takes the lab's up to z and, when the vertical is not x,
// keeps x: the hand calculation of each row (force_plate.hpp).
TEST(LabUp, RotationsIntoZUp) {
  for (const std::string& name : lab_up_names()) {
    const LabUp up = *parse_lab_up(name);
    EXPECT_EQ(std::string(to_string(up)), name);
    const Eigen::Matrix3d r = to_z_up(up);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12) << name;
    EXPECT_TRUE((r * up_vector(up)).isApprox(Eigen::Vector3d::UnitZ())) << name;
  }
  EXPECT_TRUE(
      to_z_up(LabUp::pos_y)
          .isApprox((Eigen::Matrix3d() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished()));  // (x, -z, y)
  EXPECT_TRUE(
      to_z_up(LabUp::pos_x)
          .isApprox((Eigen::Matrix3d() << 0, 0, -1, 0, 1, 0, 1, 0, 0).finished()));  // (-z, y, x)
  EXPECT_FALSE(parse_lab_up("y").has_value());
}

// The setting is the load stage's (section raw, key lab_up): declared once, bound from YAML
// text with the file, line and key in an error, its default "auto".
TEST(LabUp, SettingOfTheLoadStage) {
  const StageDecl& d = load_stage();
  const auto it = std::find_if(d.params.begin(), d.params.end(),
                               [](const ParamField& p) { return p.key == "lab_up"; });
  ASSERT_NE(it, d.params.end());
  std::any p = d.default_params();
  EXPECT_EQ(it->get(p), "auto");
  it->set(p, ParamValue{"+y", "dog.yaml", "raw.lab_up", 7, 11});
  EXPECT_EQ(std::any_cast<const LoadOptions&>(p).plates.lab_up, LabUp::pos_y);
  EXPECT_EQ(it->get(p), "+y");
  try {
    it->set(p, ParamValue{"up", "dog.yaml", "raw.lab_up", 7, 11});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("dog.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("expected one of auto, +x, -x, +y, -y, +z, -z, got 'up'"), std::string::npos)
        << m;
  }
}

// Two plates in a y-up lab (BTS): their normals lie along y. The lab is detected, said, and
// force and markers are rotated into z-up; both plates get the same treatment although their
// shear (along lab z) has opposite signs, which fooled the check along lab z.
TEST(LabUp, YUpLabDetectedAndRotated) {
  const Eigen::VectorXd fz1 = stance(200, 20, 80, 500.0);
  const Eigen::VectorXd fz2 = stance(200, 90, 80, 450.0);
  const C3dWriteSpec s = plates_file({{corners({1000, 0, 500}, true), channels(fz1, 60.0)},
                                      {corners({1500, 0, 500}, true), channels(fz2, -60.0)}},
                                     {0, 0}, Eigen::Vector3d(1200, 900, 400));
  const C3dFile f = parse_c3d(write_c3d(s), "yup.c3d");
  const PlateForces r = compute_plate_forces(f);
  EXPECT_EQ(r.lab_up, LabUp::pos_y);
  EXPECT_TRUE(has_warning(r.warnings, "a y-up laboratory"));
  EXPECT_FALSE(r.plates[0].negated);
  EXPECT_FALSE(r.plates[1].negated);
  // File axes: up is +y.
  EXPECT_NEAR(r.plates[0].force_N.col(1).maxCoeff(), 500.0, 1.0);

  TempDir dir = TempDir::for_current_test();
  const auto path = dir.path() / "yup.c3d";
  std::ofstream(path, std::ios::binary) << write_c3d(s);
  const Raw raw = load_lab_files(std::vector<std::filesystem::path>{path});
  EXPECT_NEAR(raw.plate_force_N[0].col(2).maxCoeff(), 500.0, 1.0);
  EXPECT_NEAR(raw.plate_force_N[1].col(2).maxCoeff(), 450.0, 1.0);
  EXPECT_GT(raw.force_N.col(2).minCoeff(), -2.0);  // never pulls down
  // The marker (1200, 900, 400) mm of the y-up lab is (x, -z, y) = (1.2, -0.4, 0.9) m.
  EXPECT_TRUE(raw.markers_m[0].row(0).isApprox(Eigen::RowVector3d(1.2, -0.4, 0.9), 1e-6));
  // Setting the lab's vertical by hand gives the same; +z keeps the file's axes.
  LoadOptions o;
  o.plates.lab_up = LabUp::pos_y;
  EXPECT_TRUE(
      load_lab_files(std::vector<std::filesystem::path>{path}, o).force_N.isApprox(raw.force_N));
  o.plates.lab_up = LabUp::pos_z;
  EXPECT_NEAR(load_lab_files(std::vector<std::filesystem::path>{path}, o).markers_m[0](0, 2), 0.4,
              1e-9);
}

// --- header and parameter conflicts ----------------------------------------------

// The header's last frame beyond the data (Optotrak.c3d: 1149 for 29 stored frames), the data
// section ending on a frame boundary: the file's size decides, with a warning.
TEST(HeaderPolicy, LastFrameBeyondTheDataSection) {
  C3dWriteSpec s = plates_file({{corners(kZCentre, false), channels(stance(29, 5, 10, 300.0))}},
                               {0, 0}, Eigen::Vector3d(0, 0, 900));
  s.header_last_frame = 1149;
  const C3dFile f = parse_c3d(write_c3d(s), "opto.c3d");
  EXPECT_EQ(f.first_frame, 1);
  EXPECT_EQ(f.last_frame, 29);
  EXPECT_EQ(f.points[0].rows(), 29);
  EXPECT_TRUE(has_warning(f.warnings, "29 frames are read"));
  EXPECT_FALSE(has_warning(f.warnings, "the header is used"));
}

// Header word 3 holding the channel count (16) instead of channels x samples (16 x 7), with 8
// points: the data section is exactly the 16 x 7 layout.
TEST(HeaderPolicy, ChannelCountInWordThree) {
  C3dWriteSpec s;
  s.point_rate_hz = 100.0;
  s.samples_per_frame = 7;
  s.frames = 6;
  for (int p = 0; p < 8; ++p) {
    s.points.push_back(Eigen::MatrixXd::Constant(s.frames, 3, 10.0 * (p + 1)));
  }
  s.analog.resize(s.frames * 7, 16);
  for (Eigen::Index r = 0; r < s.analog.rows(); ++r) {
    for (Eigen::Index c = 0; c < 16; ++c) s.analog(r, c) = static_cast<double>(100 * c + r);
  }
  std::vector<std::string> pl, al;
  for (int p = 0; p < 8; ++p) pl.push_back(std::string("P").append(std::to_string(p)));
  for (int c = 0; c < 16; ++c) al.push_back(std::string("A").append(std::to_string(c)));
  s.params = standard_parameters(s, pl, al);
  s.header_analog_word = 16;
  const C3dFile f = parse_c3d(write_c3d(s), "w3.c3d");
  EXPECT_TRUE(has_warning(f.warnings, "read as the analog channel count"));
  ASSERT_EQ(f.analog.cols(), 16);
  ASSERT_EQ(f.analog.rows(), 42);
  EXPECT_DOUBLE_EQ(f.analog(41, 15), 1541.0);
  EXPECT_DOUBLE_EQ(f.points[7](5, 2), 80.0);
}

// POINT:UNITS cut short ("mete", FP1.C3D): the unit whose name it starts, with a warning.
TEST(HeaderPolicy, TruncatedUnitName) {
  EXPECT_EQ(length_unit_from_prefix("mete"), "m");
  EXPECT_EQ(length_unit_from_prefix("Milli"), "mm");
  EXPECT_EQ(length_unit_from_prefix("centim"), "cm");
  EXPECT_EQ(length_unit_from_prefix("mi"), "mm");
  EXPECT_EQ(length_unit_from_prefix("metx"), "");  // no unit's name
  EXPECT_EQ(length_unit_from_prefix(""), "");
  C3dWriteSpec s = plates_file({{corners(kZCentre, false), channels(stance(20, 5, 11, 300.0))}},
                               {0, 0}, Eigen::Vector3d(1.5, 0.25, 0.75));
  for (auto& p : s.params) {
    if (p.group == "POINT" && p.name == "UNITS") p = string_param("POINT", "UNITS", "mete");
    if (p.name == "CORNERS") {
      for (double& v : p.values) v *= 1e-3;  // metres, as the unit says
    }
  }
  const C3dFile f = parse_c3d(write_c3d(s), "fp1.c3d");
  EXPECT_EQ(f.point_units, "m");
  EXPECT_TRUE(has_warning(f.warnings, "POINT:UNITS 'mete' is read as 'm'"));
  EXPECT_DOUBLE_EQ(metres_per_unit(f.point_units), 1.0);
  const PlateForces r = compute_plate_forces(f);
  EXPECT_NEAR(r.plates[0].centre_m.x(), 1.0, 1e-6);  // the corners read in metres
  EXPECT_NEAR(r.total_N.col(2).maxCoeff(), 300.0, 1.0);
}

// A header first frame of 0 (C3D counts from 1), and ANALOG:RATE present but 0.
TEST(HeaderPolicy, FirstFrameZeroAndAnalogRateZero) {
  C3dWriteSpec s = plates_file({{corners(kZCentre, false), channels(stance(20, 5, 10, 300.0))}},
                               {0, 0}, Eigen::Vector3d(0, 0, 900));
  s.first_frame = 0;
  for (auto& p : s.params) {
    if (p.group == "ANALOG" && p.name == "RATE") p.values = {0.0};
  }
  const C3dFile f = parse_c3d(write_c3d(s), "zero.c3d");
  EXPECT_EQ(f.first_frame, 1);
  EXPECT_EQ(f.last_frame, 20);
  EXPECT_TRUE(has_warning(f.warnings, "first frame is 0"));
  EXPECT_TRUE(has_warning(f.warnings, "ANALOG:RATE is 0; derived from the header"));
  EXPECT_FALSE(has_warning(f.warnings, "ANALOG:RATE missing"));
  EXPECT_DOUBLE_EQ(f.analog_rate_hz, 100.0);
}

// One plate whose channel is out of range: the file is still described, the plate reported
// unusable; loading it refuses the file naming the plate's parameter.
TEST(HeaderPolicy, MalformedPlateIsReportedNotFatalToInspection) {
  C3dWriteSpec s =
      plates_file({{corners(kZCentre, false), channels(stance(40, 5, 20, 300.0))},
                   {corners({1500, 500, 0}, false), channels(stance(40, 15, 20, 200.0))}},
                  {0, 0}, Eigen::Vector3d(0, 0, 900));
  s.params.back().values[6] = 99;  // CHANNEL(1, 2)
  const std::string bytes = write_c3d(s);
  const PlateForces r = compute_plate_forces(parse_c3d(bytes, "bad.c3d"));
  ASSERT_EQ(r.plates.size(), 2u);
  EXPECT_TRUE(r.plates[0].usable());
  EXPECT_NEAR(r.plates[0].force_N.col(2).maxCoeff(), 300.0, 1.0);
  EXPECT_FALSE(r.plates[1].usable());
  EXPECT_NE(r.plates[1].problem.find("CHANNEL(1,2) = 99 is not an analog channel (1..12)"),
            std::string::npos)
      << r.plates[1].problem;
  TempDir dir = TempDir::for_current_test();
  const auto path = dir.path() / "bad.c3d";
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    load_lab_files(std::vector<std::filesystem::path>{path});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("CHANNEL(1,2) = 99"), std::string::npos) << e.what();
  }
}

// --- TRC -------------------------------------------------------------------------

namespace {

std::string trc(const std::string& line3, double dt_s, int frames) {
  std::string t = "PathFileType\t4\t(X/Y/Z)\tm.trc\n";
  t += "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n" + line3 + "\n";
  t += "Frame#\tTime\tA\t\t\tB\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n";
  for (int i = 0; i < frames; ++i) {
    char row[200];
    std::snprintf(row, sizeof row, "%d\t%.4f\t%d\t2\t3\t4\t5\t6\n", i + 1, i * dt_s, i);
    t += row;
  }
  return t;
}

}  // namespace

// Line 3 with runs of tabs and spaces (OpenSim's markers_walk.trc): one separator each.
TEST(TrcPolicy, RunsOfTabsInTheValuesLine) {
  const opensim::Trc t =
      opensim::parse_trc(trc("100.0\t\t 100.0\t\t 5\t\t 2\t\t mm", 0.01, 5), "w.trc");
  EXPECT_EQ(t.names.size(), 2u);
  EXPECT_DOUBLE_EQ(t.rate_hz, 100.0);
  EXPECT_EQ(t.units, "mm");
  EXPECT_TRUE(t.warnings.empty());
}

// A count that is no count is quoted as written, never as an overflowed number.
TEST(TrcPolicy, OverflowingCountIsQuoted) {
  try {
    opensim::parse_trc(trc("100\t100\t5\t1e300\tmm", 0.01, 5), "o.trc");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("NumMarkers '1e300' is not a count"), std::string::npos) << m;
    EXPECT_EQ(m.find("9223372036854775808"), std::string::npos) << m;
  }
}

// DataRate 250 with rows 0.04 s apart (std_walking5_markers.trc): the Time column is used.
TEST(TrcPolicy, TimeColumnAgainstDataRate) {
  const opensim::Trc t = opensim::parse_trc(trc("250\t250\t12\t2\tmm", 0.04, 12), "d.trc");
  EXPECT_NEAR(t.rate_hz, 25.0, 1e-9);
  EXPECT_DOUBLE_EQ(t.data_rate_hz, 250.0);
  EXPECT_TRUE(has_warning(t.warnings, "DataRate is 250 Hz but the Time column steps by 0.04 s"));
  EXPECT_TRUE(has_warning(t.warnings, "the Time column is used"));
}

// A row off the Time column's grid: the last is dropped (said), any other is refused.
TEST(TrcPolicy, RowOffTheTimeGrid) {
  std::string text = trc("25\t25\t6\t2\tmm", 0.04, 5);
  text += "6\t0.168\t1\t2\t3\t4\t5\t6\n";  // 0.008 s after the row before
  const opensim::Trc t = opensim::parse_trc(text, "end.trc");
  EXPECT_EQ(t.time_s.size(), 5u);
  EXPECT_EQ(t.positions[0].rows(), 5);
  EXPECT_TRUE(has_warning(t.warnings, "row 6 at t = 0.168 s is off the 0.04 s grid"));
  std::string mid = trc("25\t25\t5\t2\tmm", 0.04, 5);
  mid.replace(mid.find("0.0800"), 6, "0.1000");
  EXPECT_THROW(opensim::parse_trc(mid, "mid.trc"), InputError);
}
