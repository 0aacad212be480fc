#pragma once
// Force-plate physics from a C3D file's FORCE_PLATFORM group: the analog
// channels of each plate (TYPE 1, 2, 3, 4) turned into the force on the
// animal in lab axes, the centre of pressure and the free moment; plates
// summed into the total ground reaction force, each plate also kept.
// Conventions and choices are in docs/formats.md ("C3D force plates").

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "stages/load/force_plate.hpp"
#include "stages/load/formats/c3d/c3d.hpp"

namespace quadwalk::c3d {

using quadwalk::ForcePlateParams;  // stages/load/force_plate.hpp, shared by every format

// What a plate is, as the file declares it (for `inspect`).
struct PlateDescription {
  int type = 0;
  std::vector<int>
      channels;         // 1-based analog channels as in FORCE_PLATFORM:CHANNEL, padding dropped
  std::string problem;  // why the plate cannot be used (a channel out of range); empty: usable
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
  bool baseline_subtracted = false;  // the ZERO frames' mean was subtracted (policies)
  bool negated = false;              // the stored outputs were negated by the physics check
  std::string problem;               // why the plate is unusable (then no force); empty: usable
  bool usable() const { return problem.empty(); }
};

struct PlateForces {
  double rate_hz = 0.0;  // the analog rate
  double t0_s = 0.0;     // time of the first analog sample
  // The lab's vertical, resolved (ForcePlateParams::lab_up, automatic from the plates'
  // normals): forces and COPs below are in the file's lab axes; raw_from_c3d rotates them.
  LabUp lab_up = LabUp::pos_z;
  std::vector<PlateResult> plates;
  Eigen::MatrixXd total_N;  // samples x 3: sum over plates of force_N
  std::vector<std::string> warnings;
};

// The plates the file declares (FORCE_PLATFORM:USED, TYPE, CHANNEL). Throws InputError when
// TYPE or CHANNEL is missing; a plate whose type is unsupported or whose channels are not the
// file's has its `problem` set (so that `inspect` still shows the rest).
std::vector<PlateDescription> describe_plates(const C3dFile& f);

// The steps of compute_plate_forces, in order, for plate `ip` (0-based) of describe_plates(f);
// `who` ("plate 2 (TYPE 4)") starts their messages, warnings are appended to `warnings`.

// FORCE_PLATFORM:ZERO as analog rows [first, first + count): none when ZERO is [0, 0] or
// [n, 0] (the writers' "no baseline"), when params.zero_baseline is off, or when the range lies
// outside the data (with a warning).
struct BaselineRows {
  Eigen::Index first = 0;
  Eigen::Index count = 0;
};
std::optional<BaselineRows> zero_baseline(const C3dFile& f, const ForcePlateParams& params,
                                          std::vector<std::string>& warnings);
// Whether the ZERO window is a baseline for this plate: the plate unloaded and quiet there.
// On the force along the plate's normal (plate z, column 2 of `local_force_N`, no baseline
// removed), outside constant runs: with L the trial's largest departure from the window's mean,
// the window's mean must be within max(L / 2, cop_min_fz_N) of zero (unloaded) and its
// standard deviation within max(5% of L, cop_min_fz_N / 2) (quiet). Otherwise a warning says
// which test failed, with the numbers, and false.
bool baseline_usable(const Eigen::MatrixXd& local_force_N, const BaselineRows& window,
                     const ForcePlateParams& params, const std::string& who,
                     std::vector<std::string>& warnings);
// The plate's analog channels (samples x 6 or 8, the channels' units), baseline mean removed.
Eigen::MatrixXd plate_channels(const C3dFile& f, const PlateDescription& d,
                               const std::optional<BaselineRows>& baseline);
// mm per POINT:UNITS; InputError when the unit is not a length.
double mm_per_point_unit(const C3dFile& f);
// FORCE_PLATFORM:CORNERS of the plate in mm, lab axes (columns: corners 1..4).
Eigen::Matrix<double, 3, 4> plate_corners_mm(const C3dFile& f, std::size_t ip,
                                             const std::string& who);
// The plate's axes and surface centre (m) from its corners (force_plate.hpp), with a warning
// when its normal is not vertical; InputError for degenerate corners.
PlateFrame plate_frame(const C3dFile& f, const Eigen::Matrix<double, 3, 4>& corners_mm,
                       const std::string& who, std::vector<std::string>& warnings);
// FORCE_PLATFORM:ORIGIN (POINT:UNITS, plate axes) as used: a positive z flipped (TYPE 1/2/4:
// the whole vector; TYPE 3: z only), with a warning; (0, 0, 0) with a warning when missing.
Eigen::Vector3d plate_origin(const C3dFile& f, std::size_t ip, int type, const std::string& who,
                             std::vector<std::string>& warnings);
// TYPE 4: the 6 x 6 CAL_MATRIX ([F; M] = CAL x channels; MATRIX_STORE BYROW honoured; all
// zeros taken as the identity, with a warning). TYPE 2: none (a present CAL_MATRIX is ignored,
// with a warning). Other types: none.
std::optional<Eigen::Matrix<double, 6, 6>> plate_calibration(const C3dFile& f, std::size_t ip,
                                                             int type, const std::string& who,
                                                             std::vector<std::string>& warnings);
// The plate's outputs in plate axes: force (N) and moment about the plate origin (N.mm) per
// sample, and for TYPE 1 the stored COP (mm, plate axes, from the plate origin).
struct PlateWrench {
  Eigen::MatrixXd force_N;     // samples x 3
  Eigen::MatrixXd moment_Nmm;  // samples x 3
  Eigen::MatrixXd cop_mm;      // samples x 2 for TYPE 1, else empty
};
PlateWrench plate_wrench(const C3dFile& f, const PlateDescription& d, const Eigen::MatrixXd& ch,
                         const Eigen::Vector3d& origin_mm,
                         const std::optional<Eigen::Matrix<double, 6, 6>>& cal,
                         const std::string& who, std::vector<std::string>& warnings);
// The COP (lab axes, m; NaN where |Fz| < cop_min_fz_N) and the free moment on the animal
// (N.m, `sign` -1 when the plate's outputs were negated) into pr, whose plate_to_lab and
// centre_m are set. surface_offset_mm: plate origin -> surface centre, plate axes.
void plate_cop(PlateResult& pr, const PlateWrench& w, const Eigen::Vector3d& surface_offset_mm,
               double sign, const ForcePlateParams& params,
               const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

// The lab's vertical for the file (resolve_lab_up with the plates' normals and centres and the
// markers); the plates' whose corners cannot be used are left out.
LabUp file_lab_up(const C3dFile& f, const std::vector<PlateDescription>& descs,
                  const ForcePlateParams& params, std::vector<std::string>& warnings);

// The full computation. A plate whose parameters cannot be used is kept with its `problem`
// (the reader refuses the file then, `inspect` reports it).
PlateForces compute_plate_forces(const C3dFile& f, const ForcePlateParams& params = {});

}  // namespace quadwalk::c3d
