#pragma once
// Force-plate physics from a C3D file's FORCE_PLATFORM group: the analog
// channels of each plate (TYPE 1, 2, 3, 4) turned into the force on the
// animal in lab axes, the centre of pressure and the free moment; plates
// summed into the total ground reaction force, each plate also kept.
// Conventions and choices are in docs/formats.md ("C3D force plates").

#include <Eigen/Core>

#include <string>
#include <vector>

#include "stages/load/c3d.hpp"

namespace quadwalk::c3d {

struct ForcePlateParams {
  // The centre of pressure is undefined where the plate's vertical force is
  // below this magnitude (N): there it is NaN, and it is never summed.
  double cop_min_fz_N = 10.0;
  // Subtract each channel's mean over the FORCE_PLATFORM:ZERO frames (the
  // unloaded baseline) before calibration; ZERO = [0, 0] means no baseline.
  bool zero_baseline = true;
};

// What a plate is, as the file declares it (for `inspect`).
struct PlateDescription {
  int type = 0;
  std::vector<int>
      channels;  // 1-based analog channels as in FORCE_PLATFORM:CHANNEL, padding dropped
};

struct PlateResult {
  PlateDescription desc;
  Eigen::Matrix3d plate_to_lab;      // columns: the plate's x, y, z axes in lab axes (from CORNERS)
  Eigen::Vector3d centre_m;          // centre of the working surface, lab axes
  Eigen::Vector3d origin;            // ORIGIN as used (after any sign fix), POINT:UNITS
  Eigen::MatrixXd local_force_N;     // samples x 3: the plate's outputs in plate axes, as stored
  Eigen::MatrixXd local_moment_Nmm;  // samples x 3: about the plate origin, plate axes
  Eigen::MatrixXd force_N;           // samples x 3: force on the animal, lab axes
  Eigen::MatrixXd cop_m;             // samples x 3: lab axes; NaN where |Fz| < cop_min_fz_N
  Eigen::VectorXd free_moment_Nm;    // about the plate normal at the COP; 0 where COP undefined
};

struct PlateForces {
  double rate_hz = 0.0;  // the analog rate
  double t0_s = 0.0;     // time of the first analog sample
  std::vector<PlateResult> plates;
  Eigen::MatrixXd total_N;  // samples x 3: sum over plates of force_N
  std::vector<std::string> warnings;
};

// The plates the file declares (FORCE_PLATFORM:USED, TYPE, CHANNEL). Throws
// InputError when CHANNEL is inconsistent with the types or the channels.
std::vector<PlateDescription> describe_plates(const C3dFile& f);

// The full computation; InputError for a plate whose parameters cannot be used.
PlateForces compute_plate_forces(const C3dFile& f, const ForcePlateParams& params = {});

}  // namespace quadwalk::c3d
