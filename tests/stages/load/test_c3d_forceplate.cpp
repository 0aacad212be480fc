// Force-plate physics: the README's plate peaks (the calibration paths) on
// the real files, and closed-form cases on synthetic plates.

#include "stages/load/formats/c3d/c3d_forceplate.hpp"

#include <gtest/gtest.h>

#include "tests/stages/load/real_files.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>

#include "stages/common/errors.hpp"
#include "tests/support/c3d_writer.hpp"
#include "tests/support/warnings.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::c3d_org;
using quadwalk::testing::shared_data;
using namespace quadwalk::c3d;

namespace {

using quadwalk::testing::has_warning;

// Peak FZ of each plate in plate axes, (raw - OFFSET) x SCALE x GEN_SCALE
// and no ZERO baseline: the README's definition.
std::vector<double> plate_peaks(const C3dFile& f) {
  ForcePlateParams p;
  p.zero_baseline = false;
  const PlateForces r = compute_plate_forces(f, p);
  std::vector<double> out;
  for (const auto& pl : r.plates) out.push_back(pl.local_force_N.col(2).minCoeff());
  return out;
}

// A synthetic file with one plate of `type` whose plate axes are lab (x, -y,
// -z) (z down), centred at (cx, cy, 0) mm, 400 x 600 mm; channels stored as
// floats with SCALE 1 (so `channels` are the values).
C3dWriteSpec plate_file(int type, const Eigen::MatrixXd& channels, std::vector<double> origin,
                        double cx = 1000.0, double cy = 500.0) {
  C3dWriteSpec s;
  s.point_rate_hz = 100.0;
  s.samples_per_frame = 1;
  s.frames = channels.rows();
  s.points.push_back(Eigen::MatrixXd::Zero(s.frames, 3));
  s.analog = channels;
  std::vector<std::string> labels;
  for (Eigen::Index c = 0; c < channels.cols(); ++c) labels.push_back("ch" + std::to_string(c + 1));
  s.params = standard_parameters(s, {"M"}, labels);
  std::vector<std::string> units(static_cast<std::size_t>(channels.cols()), "N");
  if (type == 2 || type == 4) units[3] = units[4] = units[5] = "Nmm";
  if (type == 1) units[3] = units[4] = "mm", units[5] = "Nmm";
  for (auto& p : s.params) {
    if (p.group == "ANALOG" && p.name == "UNITS") p = strings_param("ANALOG", "UNITS", units);
  }
  const double hx = 200.0, hy = 300.0;
  // Plate +x+y is lab (+x, -y): corners 1..4 in lab axes.
  s.params.push_back(int_param("FORCE_PLATFORM", "USED", {1}, true));
  s.params.push_back(int_param("FORCE_PLATFORM", "TYPE", {static_cast<double>(type)}));
  s.params.push_back(int_param("FORCE_PLATFORM", "ZERO", {0, 0}));
  s.params.push_back(float_param(
      "FORCE_PLATFORM", "CORNERS",
      {cx + hx, cy - hy, 0, cx - hx, cy - hy, 0, cx - hx, cy + hy, 0, cx + hx, cy + hy, 0},
      {3, 4, 1}));
  s.params.push_back(float_param("FORCE_PLATFORM", "ORIGIN", origin, {3, 1}));
  std::vector<double> ch;
  for (Eigen::Index c = 0; c < channels.cols(); ++c) ch.push_back(static_cast<double>(c + 1));
  s.params.push_back(WriteParam{"FORCE_PLATFORM",
                                "CHANNEL",
                                ParamType::int16,
                                {static_cast<int>(channels.cols()), 1},
                                ch,
                                {}});
  return s;
}

}  // namespace

// --- README plate peaks ------------------------------------------------------

TEST(ForcePlateReal, Eb015PeaksAndIdenticalAcrossProcessors) {
  const C3dFile pi = read_c3d(c3d_org("Eb015pi.c3d"));
  const auto peaks = plate_peaks(pi);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0], -838.5, 0.05);
  EXPECT_NEAR(peaks[1], -836.2, 0.05);
  const PlateForces ref = compute_plate_forces(pi);
  for (const char* other : {"Eb015vr.c3d", "Eb015sr.c3d"}) {
    SCOPED_TRACE(other);
    const C3dFile o = read_c3d(c3d_org(other));
    const auto op = plate_peaks(o);
    EXPECT_NEAR(op[0], -838.5, 0.05);
    EXPECT_NEAR(op[1], -836.2, 0.05);
    const PlateForces r = compute_plate_forces(o);
    ASSERT_EQ(r.plates.size(), 2u);
    EXPECT_LT((r.total_N - ref.total_N).cwiseAbs().maxCoeff(), 1e-3);
    for (std::size_t p = 0; p < 2; ++p) {
      EXPECT_LT((r.plates[p].force_N - ref.plates[p].force_N).cwiseAbs().maxCoeff(), 1e-3);
    }
  }
  // Described plates: TYPE 2 on channels 1-6 and 9-14 (7-8 not connected).
  const auto d = describe_plates(pi);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].type, 2);
  EXPECT_EQ(d[0].channels, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(d[1].channels, (std::vector<int>{9, 10, 11, 12, 13, 14}));
}

TEST(ForcePlateReal, Eb015ForceOnTheAnimalInLabAxes) {
  const C3dFile f = read_c3d(c3d_org("Eb015pi.c3d"));
  ForcePlateParams p;
  p.zero_baseline = false;
  const PlateForces r = compute_plate_forces(f, p);
  EXPECT_DOUBLE_EQ(r.rate_hz, 200.0);
  EXPECT_DOUBLE_EQ(r.t0_s, 0.0);
  // Both plates have their z axis down in the lab: the stored FZ (negative
  // when loaded) is the ground pushing the subject up.
  for (const auto& pl : r.plates) {
    EXPECT_NEAR(pl.plate_to_lab(2, 2), -1.0, 1e-4);
    EXPECT_NEAR(pl.force_N.col(2).maxCoeff(), -pl.local_force_N.col(2).minCoeff(), 0.5);
  }
  EXPECT_NEAR(r.plates[0].force_N.col(2).maxCoeff(), 838.5, 0.2);
  EXPECT_LT((r.total_N - r.plates[0].force_N - r.plates[1].force_N).cwiseAbs().maxCoeff(), 1e-9);
  // Unloaded, the plate reads at least 18.6 N (FZ never above -18.6 N); the
  // ZERO baseline [1, 10] (the first 40 samples) takes that offset out.
  EXPECT_GE(r.plates[0].force_N.col(2).minCoeff(), 18.6 - 0.05);
  EXPECT_LT(r.plates[0].force_N.col(2).head(40).mean(), 25.0);
  const PlateForces z = compute_plate_forces(f);
  EXPECT_LT(std::fabs(z.plates[0].force_N.col(2).head(40).mean()), 1e-9);
  EXPECT_NEAR(z.plates[0].force_N.col(2).maxCoeff(),
              r.plates[0].force_N.col(2).maxCoeff() - r.plates[0].force_N.col(2).head(40).mean(),
              0.5);
}

TEST(ForcePlateReal, Type2AndType4Peaks) {
  const C3dFile t2 = read_c3d(c3d_org("TYPE-2.C3D"));
  const C3dFile t4 = read_c3d(c3d_org("TYPE-4.C3D"));
  EXPECT_NEAR(plate_peaks(t2)[0], -397.9, 0.05);
  // The calibration-matrix path: CAL_MATRIX element (r, j) at r + 6 j.
  EXPECT_NEAR(plate_peaks(t4)[0], -390.5, 0.05);
  const PlateForces r2 = compute_plate_forces(t2);
  const PlateForces r4 = compute_plate_forces(t4);
  // TYPE 2 ignores its CAL_MATRIX (SCALE holds the diagonal); both flip the
  // positive ORIGIN z.
  EXPECT_TRUE(has_warning(r2.warnings, "CAL_MATRIX present (non-zero) but ignored"));
  EXPECT_TRUE(has_warning(r2.warnings, "ORIGIN z is positive (37.5)"));
  EXPECT_TRUE(has_warning(r4.warnings, "ORIGIN z is positive (37.5)"));
  EXPECT_NEAR(r2.plates[0].origin.z(), -37.5, 1e-4);
  EXPECT_NEAR(r2.plates[0].origin.x(), 1.6, 1e-4);
  // Same plate, same data: the two calibrations agree within 2% at the peak.
  EXPECT_NEAR(r4.plates[0].force_N.col(2).maxCoeff() / r2.plates[0].force_N.col(2).maxCoeff(), 1.0,
              0.02);
}

TEST(ForcePlateReal, Type3FourPlatesFromPaddedTable) {
  const C3dFile f = read_c3d(c3d_org("TYPE-3.c3d"));
  const auto d = describe_plates(f);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].type, 3);
  EXPECT_EQ(d[1].type, 3);
  EXPECT_EQ(d[2].type, 2);
  EXPECT_EQ(d[3].type, 2);
  EXPECT_EQ(d[0].channels, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(d[1].channels, (std::vector<int>{9, 10, 11, 12, 13, 14, 15, 16}));
  EXPECT_EQ(d[2].channels, (std::vector<int>{23, 24, 25, 26, 27, 28}));
  EXPECT_EQ(d[3].channels, (std::vector<int>{17, 18, 19, 20, 21, 22}));
  const auto peaks = plate_peaks(f);
  EXPECT_NEAR(peaks[0], -726.6, 0.05);
  EXPECT_NEAR(peaks[1], -577.8, 0.05);
  EXPECT_NEAR(peaks[2], -515.3, 0.05);
  EXPECT_NEAR(peaks[3], -607.0, 0.05);
  // With the ZERO baseline [1, 20] every plate pushes up when loaded and its
  // centre of pressure lies on it.
  const PlateForces r = compute_plate_forces(f);
  EXPECT_FALSE(has_warning(r.warnings, "negated"));
  for (const auto& pl : r.plates) {
    Eigen::Index i;
    EXPECT_GT(pl.force_N.col(2).maxCoeff(&i), 500.0);
    const Eigen::Vector3d rel =
        pl.plate_to_lab.transpose() * (pl.cop_m.row(i).transpose() - pl.centre_m);
    EXPECT_LT(std::fabs(rel.x()), 0.3);
    EXPECT_LT(std::fabs(rel.y()), 0.3);
  }
}

TEST(ForcePlateReal, QualisysZeroCalMatrixAndChannels58To69) {
  SKIP_WITHOUT_SHARED();
  const C3dFile f = read_c3d(shared_data() / "ezc3d-testFiles" / "Qualisys.c3d");
  const auto d = describe_plates(f);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].channels, (std::vector<int>{58, 59, 60, 61, 62, 63}));
  EXPECT_EQ(d[1].channels, (std::vector<int>{64, 65, 66, 67, 68, 69}));
  const auto peaks = plate_peaks(f);
  EXPECT_NEAR(peaks[0], -808.4, 0.05);
  EXPECT_NEAR(peaks[1], -839.7, 0.05);
  const PlateForces r = compute_plate_forces(f);
  EXPECT_TRUE(has_warning(r.warnings, "CAL_MATRIX present (all zeros) but ignored"));
  EXPECT_TRUE(has_warning(r.warnings, "ORIGIN z is positive (34.036)"));
  EXPECT_DOUBLE_EQ(r.t0_s, 704.0 / 200.0);  // first frame 705
  EXPECT_EQ(r.total_N.rows(), 3400);
  EXPECT_NEAR(r.plates[1].force_N.col(2).maxCoeff(), 839.7, 0.05);
}

// --- Synthetic plates, closed form ----------------------------------------------

TEST(ForcePlateSynthetic, Type2CopAndFreeMoment) {
  // A load F (plate axes) at P = (60, -80) mm from the plate origin, on the
  // surface 40 mm above it (plate z down: z = -40), with free moment Tz.
  const Eigen::Vector3d F(30.0, -20.0, -500.0);  // the ground reaction, plate axes
  const Eigen::Vector3d P(60.0, -80.0, -40.0);
  const double Tz = 2500.0;  // N.mm
  const Eigen::Vector3d M = P.cross(F) + Eigen::Vector3d(0, 0, Tz);
  Eigen::MatrixXd ch(3, 6);
  for (int i = 0; i < 3; ++i) ch.row(i) << F.transpose(), M.transpose();
  ch.row(2).setZero();  // unloaded sample
  const PlateForces r =
      compute_plate_forces(parse_c3d(write_c3d(plate_file(2, ch, {5, 7, -40})), "t2"));
  ASSERT_EQ(r.plates.size(), 1u);
  const PlateResult& pl = r.plates[0];
  // Lab force = (Fx, -Fy, -Fz) for axes (x, -y, -z).
  EXPECT_NEAR(pl.force_N(0, 0), 30.0, 1e-4);
  EXPECT_NEAR(pl.force_N(0, 1), 20.0, 1e-4);
  EXPECT_NEAR(pl.force_N(0, 2), 500.0, 1e-4);
  // Surface centre = plate origin + ORIGIN; lab COP = centre + R (P - ORIGIN).
  EXPECT_NEAR(pl.centre_m.x(), 1.0, 1e-9);
  EXPECT_NEAR(pl.cop_m(0, 0), 1.0 + (60.0 - 5.0) * 1e-3, 1e-6);
  EXPECT_NEAR(pl.cop_m(0, 1), 0.5 - (-80.0 - 7.0) * 1e-3, 1e-6);
  EXPECT_NEAR(pl.cop_m(0, 2), 0.0, 1e-9);
  // Free moment about lab z: plate z is -lab z.
  EXPECT_NEAR(pl.free_moment_Nm(0), -Tz * 1e-3, 1e-6);
  // Below the threshold: COP undefined (NaN), the sums untouched.
  EXPECT_TRUE(std::isnan(pl.cop_m(2, 0)));
  EXPECT_TRUE(r.total_N.allFinite());
  EXPECT_DOUBLE_EQ(pl.free_moment_Nm(2), 0.0);
}

TEST(ForcePlateSynthetic, PositiveOriginZFlippedGivesTheSameCop) {
  const Eigen::Vector3d F(0.0, 0.0, -400.0), P(20.0, 30.0, -40.0);
  const Eigen::Vector3d M = P.cross(F);
  Eigen::MatrixXd ch(1, 6);
  ch.row(0) << F.transpose(), M.transpose();
  const PlateForces good =
      compute_plate_forces(parse_c3d(write_c3d(plate_file(2, ch, {-5, -7, -40})), "a"));
  const PlateForces vicon =
      compute_plate_forces(parse_c3d(write_c3d(plate_file(2, ch, {5, 7, 40})), "b"));
  EXPECT_TRUE(good.warnings.empty());
  EXPECT_TRUE(has_warning(vicon.warnings, "ORIGIN z is positive"));
  EXPECT_LT((good.plates[0].cop_m - vicon.plates[0].cop_m).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ForcePlateSynthetic, Type3KistlerLoadOnOneSensor) {
  // All of the load on sensor 1, which sits at (+a, +b) in plate axes: the
  // centre of pressure must be there.
  const double a = 120.0, b = 200.0;
  Eigen::MatrixXd ch = Eigen::MatrixXd::Zero(2, 8);
  ch(0, 4) = -300.0;                                   // fz1
  ch(1, 4) = ch(1, 5) = ch(1, 6) = ch(1, 7) = -100.0;  // even load: the centre
  const PlateForces r =
      compute_plate_forces(parse_c3d(write_c3d(plate_file(3, ch, {a, b, -50})), "k"));
  const PlateResult& pl = r.plates[0];
  EXPECT_NEAR(pl.force_N(0, 2), 300.0, 1e-9);
  EXPECT_NEAR(pl.cop_m(0, 0), 1.0 + a * 1e-3, 1e-9);
  EXPECT_NEAR(pl.cop_m(0, 1), 0.5 - b * 1e-3, 1e-9);
  EXPECT_NEAR(pl.cop_m(1, 0), 1.0, 1e-9);
  EXPECT_NEAR(pl.cop_m(1, 1), 0.5, 1e-9);
  EXPECT_NEAR(pl.force_N(1, 2), 400.0, 1e-9);
}

TEST(ForcePlateSynthetic, Type4CalibrationMatrixOrder) {
  Eigen::Matrix<double, 6, 6> cal = Eigen::Matrix<double, 6, 6>::Identity() * 2.0;
  cal(0, 2) = 0.1;  // Fx picks up a little of input 3
  cal(2, 0) = -0.3;
  Eigen::MatrixXd v(1, 6);
  v << 10, 20, -100, 0, 0, 0;
  std::vector<double> by_column, by_row;
  for (int j = 0; j < 6; ++j)
    for (int r = 0; r < 6; ++r) by_column.push_back(cal(r, j));
  for (int r = 0; r < 6; ++r)
    for (int j = 0; j < 6; ++j) by_row.push_back(cal(r, j));
  C3dWriteSpec s = plate_file(4, v, {0, 0, -40});
  set_param(s, float_param("FORCE_PLATFORM", "CAL_MATRIX", by_column, {6, 6, 1}));
  const PlateForces r = compute_plate_forces(parse_c3d(write_c3d(s), "t4"));
  const Eigen::VectorXd expect = cal * v.row(0).transpose();
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.plates[0].local_force_N(0, a), expect(a), 1e-4);
  EXPECT_NEAR(r.plates[0].local_force_N(0, 0), 20.0 - 10.0, 1e-4);
  // MATRIX_STORE BYROW: the same matrix stored the other way round.
  set_param(s, float_param("FORCE_PLATFORM", "CAL_MATRIX", by_row, {6, 6, 1}));
  set_param(s, string_param("FORCE_PLATFORM", "MATRIX_STORE", "BYROW"));
  const PlateForces rr = compute_plate_forces(parse_c3d(write_c3d(s), "t4r"));
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(rr.plates[0].local_force_N(0, a), expect(a), 1e-4);
  // An all-zero CAL_MATRIX on a TYPE-4 plate: taken as the identity, said so.
  set_param(s,
            float_param("FORCE_PLATFORM", "CAL_MATRIX", std::vector<double>(36, 0.0), {6, 6, 1}));
  const PlateForces rz = compute_plate_forces(parse_c3d(write_c3d(s), "t4z"));
  EXPECT_TRUE(has_warning(rz.warnings, "all zeros; taken as the identity"));
  EXPECT_NEAR(rz.plates[0].local_force_N(0, 2), -100.0, 1e-4);
}

TEST(ForcePlateSynthetic, Type1CopFromChannels) {
  Eigen::MatrixXd ch(1, 6);
  ch << 0, 0, -200, 15, -25, 1000;  // FX FY FZ PX PY (mm) MZ (N.mm)
  const PlateForces r =
      compute_plate_forces(parse_c3d(write_c3d(plate_file(1, ch, {0, 0, 0})), "t1"));
  EXPECT_NEAR(r.plates[0].cop_m(0, 0), 1.0 + 0.015, 1e-9);
  EXPECT_NEAR(r.plates[0].cop_m(0, 1), 0.5 + 0.025, 1e-9);
  EXPECT_NEAR(r.plates[0].force_N(0, 2), 200.0, 1e-9);
}

TEST(ForcePlateSynthetic, UsedStoredAsByteAndZeroBaseline) {
  Eigen::MatrixXd ch = Eigen::MatrixXd::Zero(20, 6);
  ch.col(2).setConstant(-15.0);                                        // unloaded offset
  ch.col(2).tail(10) -= Eigen::VectorXd::LinSpaced(10, 291.0, 300.0);  // loaded half, varying
  C3dWriteSpec s = plate_file(2, ch, {0, 0, -40});
  WriteParam used = int_param("FORCE_PLATFORM", "USED", {1}, true);
  used.type = ParamType::byte;
  set_param(s, used);
  set_param(s, int_param("FORCE_PLATFORM", "ZERO", {0, 5}));  // 0 read as frame 1
  const C3dFile f = parse_c3d(write_c3d(s), "byte.c3d");
  EXPECT_EQ(f.find("FORCE_PLATFORM", "USED")->type, ParamType::byte);
  const PlateForces r = compute_plate_forces(f);
  ASSERT_EQ(r.plates.size(), 1u);
  EXPECT_NEAR(r.plates[0].force_N(0, 2), 0.0, 1e-9);
  EXPECT_NEAR(r.plates[0].force_N(19, 2), 300.0, 1e-9);
  ForcePlateParams raw;
  raw.zero_baseline = false;
  EXPECT_NEAR(compute_plate_forces(f, raw).plates[0].force_N(19, 2), 315.0, 1e-9);
}

TEST(ForcePlateSynthetic, PlateStoringTheActionIsNegatedWithWarning) {
  Eigen::MatrixXd ch = Eigen::MatrixXd::Zero(20, 6);
  // +z (down) when loaded: force on the plate. Varying, as a measurement is (a constant run
  // does not vote).
  ch.col(2).tail(10) = Eigen::VectorXd::LinSpaced(10, 291.0, 300.0);
  C3dWriteSpec s = plate_file(2, ch, {0, 0, -40});
  set_param(s, int_param("FORCE_PLATFORM", "ZERO", {1, 5}));
  const PlateForces r = compute_plate_forces(parse_c3d(write_c3d(s), "action.c3d"));
  EXPECT_TRUE(has_warning(r.warnings, "negated"));
  EXPECT_NEAR(r.plates[0].force_N(19, 2), 300.0, 1e-9);
}

TEST(ForcePlateSynthetic, BadChannelNamed) {
  Eigen::MatrixXd ch = Eigen::MatrixXd::Zero(2, 6);
  C3dWriteSpec s = plate_file(2, ch, {0, 0, -40});
  set_param(
      s, WriteParam{"FORCE_PLATFORM", "CHANNEL", ParamType::int16, {6, 1}, {1, 2, 3, 4, 5, 9}, {}});
  // The plate is described, with its problem (inspect shows it); compute keeps it unusable.
  const C3dFile f = parse_c3d(write_c3d(s), "bad.c3d");
  const auto d = describe_plates(f);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].problem.find("CHANNEL(6,1) = 9 is not an analog channel (1..6)"),
            std::string::npos)
      << d[0].problem;
  EXPECT_FALSE(compute_plate_forces(f).plates.at(0).usable());
}
