// The force-plate module every format shares (stages/load/force_plate.hpp): plate axes from
// corners, COP masking and the upward check, against hand-computed values.

#include "stages/load/force_plate.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <limits>

using namespace quadwalk;

namespace {

Eigen::Matrix<double, 3, 4> corners(const Eigen::Vector3d& c1, const Eigen::Vector3d& c2,
                                    const Eigen::Vector3d& c3, const Eigen::Vector3d& c4) {
  Eigen::Matrix<double, 3, 4> c;
  c << c1, c2, c3, c4;
  return c;
}

}  // namespace

// A 600 x 400 plate whose x runs along the lab's x and whose y runs along the lab's -y (a
// z-down plate, as C3D and QTM store them): corners 1..4 in its +x+y, -x+y, -x-y, +x-y
// quadrants. Its axes are lab (1,0,0), (0,-1,0), (0,0,-1); its centre the corners' mean.
TEST(PlateFrame, AxesAndCentreOfAZDownPlate) {
  const auto f = plate_frame_from_corners(
      corners({700, -100, 0}, {100, -100, 0}, {100, 300, 0}, {700, 300, 0}));
  ASSERT_TRUE(f.has_value());
  const Eigen::Matrix3d expected = (Eigen::Matrix3d() << 1, 0, 0, 0, -1, 0, 0, 0, -1).finished();
  EXPECT_LT((f->plate_to_lab - expected).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((f->centre - Eigen::Vector3d(400, 100, 0)).cwiseAbs().maxCoeff(), 1e-12);
}

// Rotated 30 degrees about the vertical, with corner 1 measured 2 mm off: x is the mean of the
// two long edges' directions, y is made orthogonal to it, z = x cross y.
TEST(PlateFrame, RotatedAndSlightlySkewedCornersGiveAnOrthonormalFrame) {
  const double a = M_PI / 6.0;
  const Eigen::Vector3d ux(std::cos(a), std::sin(a), 0.0), uy(-std::sin(a), std::cos(a), 0.0);
  const auto f = plate_frame_from_corners(corners(300 * ux + 200 * uy + Eigen::Vector3d(0, 2, 0),
                                                  -300 * ux + 200 * uy, -300 * ux - 200 * uy,
                                                  300 * ux - 200 * uy));
  ASSERT_TRUE(f.has_value());
  const Eigen::Matrix3d R = f->plate_to_lab;
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  EXPECT_NEAR(R(2, 2), 1.0, 1e-14);  // corners counter-clockwise from above: z up
  // x: (c1 - c2) + (c4 - c3) = 1200 ux + (0, 2, 0), normalised.
  const Eigen::Vector3d x = (1200.0 * ux + Eigen::Vector3d(0, 2, 0)).normalized();
  EXPECT_LT((R.col(0) - x).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(R.col(0).dot(R.col(1)), 0.0, 1e-15);
  EXPECT_LT((f->centre - Eigen::Vector3d(0, 0.5, 0)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(PlateFrame, DegenerateCornersGiveNoFrame) {
  const Eigen::Vector3d p(1, 2, 3);
  EXPECT_FALSE(plate_frame_from_corners(corners(p, p, p, p)).has_value());
  // All four on one line along x: no y axis.
  EXPECT_FALSE(
      plate_frame_from_corners(corners({2, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0})).has_value());
}

TEST(PlateCop, MaskedBelowTheThresholdAndWhereTheForceIsMissing) {
  ForcePlateParams p;  // 10 N
  Eigen::MatrixXd force(5, 3), cop(5, 3);
  force.col(2) << 5.0, -10.0, 20.0, std::numeric_limits<double>::quiet_NaN(), 9.999;
  force.col(0).setZero();
  force.col(1).setZero();
  for (int i = 0; i < 5; ++i) cop.row(i) << i, 2 * i, 0;
  mask_cop(cop, force, p);
  EXPECT_TRUE(cop.row(0).array().isNaN().all());
  EXPECT_EQ(cop.row(1), Eigen::RowVector3d(1, 2, 0));  // |Fz| = 10 N: defined (inclusive)
  EXPECT_EQ(cop.row(2), Eigen::RowVector3d(2, 4, 0));
  EXPECT_TRUE(cop.row(3).array().isNaN().all());
  EXPECT_TRUE(cop.row(4).array().isNaN().all());
  p.cop_min_fz_N = 1.0;
  EXPECT_TRUE(cop_defined(5.0, p));
  EXPECT_FALSE(cop_defined(0.5, p));
}

// Only samples beyond the threshold count; the larger total decides.
TEST(PlateUpward, DownwardTotalAgainstUpwardTotal) {
  ForcePlateParams p;  // 10 N
  auto fz = [](std::initializer_list<double> v) {
    Eigen::MatrixXd f = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(v.size()), 3);
    Eigen::Index i = 0;
    for (double x : v) f(i++, 2) = x;
    return f;
  };
  EXPECT_TRUE(points_down_when_loaded(fz({-100, -100, 5, 50}), p));  // 200 down, 50 up
  EXPECT_FALSE(points_down_when_loaded(fz({100, -20, -30}), p));     // 50 down, 100 up
  EXPECT_FALSE(points_down_when_loaded(fz({-9, -9, -9, 11}), p));    // 0 down counted
  EXPECT_FALSE(points_down_when_loaded(fz({-50, 50}), p));           // a tie is not "down"
}
