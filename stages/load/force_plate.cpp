#include "stages/load/force_plate.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

namespace quadwalk {

std::optional<PlateFrame> plate_frame_from_corners(const Eigen::Matrix<double, 3, 4>& c) {
  Eigen::Vector3d ex = (c.col(0) - c.col(1)) + (c.col(3) - c.col(2));
  Eigen::Vector3d ey = (c.col(0) - c.col(3)) + (c.col(1) - c.col(2));
  if (ex.norm() < 1e-9 || ey.norm() < 1e-9) return std::nullopt;
  ex.normalize();
  ey -= ey.dot(ex) * ex;
  ey.normalize();
  PlateFrame f;
  f.plate_to_lab.col(0) = ex;
  f.plate_to_lab.col(1) = ey;
  f.plate_to_lab.col(2) = ex.cross(ey);
  f.centre = c.rowwise().mean();
  return f;
}

void mask_cop(Eigen::MatrixXd& cop, const Eigen::MatrixXd& force_N,
              const ForcePlateParams& params) {
  for (Eigen::Index i = 0; i < cop.rows(); ++i) {
    if (!cop_defined(force_N(i, 2), params)) {
      cop.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  }
}

bool points_down_when_loaded(const Eigen::MatrixXd& force_N, const ForcePlateParams& params) {
  double up = 0.0, down = 0.0;
  for (Eigen::Index i = 0; i < force_N.rows(); ++i) {
    const double fz = force_N(i, 2);
    if (fz > params.cop_min_fz_N) up += fz;
    if (fz < -params.cop_min_fz_N) down -= fz;
  }
  return down > up;
}

}  // namespace quadwalk
