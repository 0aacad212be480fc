#pragma once
// Force-plate geometry and physics shared by every reader with force plates (C3D, QTM force
// exports, OpenSim .mot force sets): the plate's axes from its corners, the COP threshold and
// the physics check that the ground pushes the animal up. Conventions: docs/formats.md.

#include <Eigen/Core>

#include <cmath>
#include <optional>

namespace quadwalk {

struct ForcePlateParams {
  // The centre of pressure is undefined where the plate's vertical force is
  // below this magnitude (N): there it is NaN, and it is never summed.
  double cop_min_fz_N = 10.0;
  // Subtract each channel's mean over the FORCE_PLATFORM:ZERO frames (the
  // unloaded baseline) before calibration; ZERO = [0, 0] means no baseline (C3D).
  bool zero_baseline = true;
};

// A plate's axes and working surface in lab axes.
struct PlateFrame {
  Eigen::Matrix3d plate_to_lab;  // columns: the plate's x, y, z axes in lab axes
  Eigen::Vector3d centre;        // centre of the working surface (mean of the corners), lab axes
};

// From the four corners (columns, lab axes, any length unit) numbered as C3D and QTM do: in
// the plate's +x+y, -x+y, -x-y, +x-y quadrants. x along (c1 - c2) + (c4 - c3), y along
// (c1 - c4) + (c2 - c3) made orthogonal to x (corners are measured with small errors),
// z = x cross y. Empty when the corners are degenerate (an axis shorter than 1e-9).
std::optional<PlateFrame> plate_frame_from_corners(const Eigen::Matrix<double, 3, 4>& corners);

// True where the centre of pressure is defined: |Fz| at least the threshold (NaN: not).
inline bool cop_defined(double fz_N, const ForcePlateParams& params) {
  return std::abs(fz_N) >= params.cop_min_fz_N;
}

// NaN in every row of `cop` (samples x 3) whose force (samples x 3) has no defined COP.
void mask_cop(Eigen::MatrixXd& cop, const Eigen::MatrixXd& force_N, const ForcePlateParams& params);

// The physics check: the ground pushes the animal up. True when, over the samples whose
// vertical force (column 2, lab axes) exceeds the COP threshold in magnitude, the downward
// total is larger than the upward one: the record holds the force on the plate, not on the
// animal. The caller negates and says so in its own words.
bool points_down_when_loaded(const Eigen::MatrixXd& force_N, const ForcePlateParams& params);

}  // namespace quadwalk
