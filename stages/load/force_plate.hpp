#pragma once
// Force-plate geometry and physics shared by every reader with force plates (C3D, QTM force
// exports, OpenSim .mot force sets): the plate's axes from its corners, the COP threshold and
// the physics check that the ground pushes the animal up. Conventions: docs/formats.md.

#include <Eigen/Core>

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace quadwalk {

// The laboratory's vertical (config key load.lab_up): which lab axis points up in the files.
// quadwalk's pipeline works in a z-up frame; readers rotate force and markers into it on load.
// `automatic` takes the axis the force plates' normals share (docs/formats.md, "policies").
enum class LabUp { automatic, pos_x, neg_x, pos_y, neg_y, pos_z, neg_z };
// "auto", "+x", "-x", "+y", "-y", "+z", "-z".
std::string_view to_string(LabUp up);
// Every spelling to_string gives, in that order (the setting's allowed values).
std::vector<std::string> lab_up_names();
// Inverse of to_string; nullopt for any other text (the caller names the file and key).
std::optional<LabUp> parse_lab_up(std::string_view text);
// The unit vector of a fixed choice, in the file's lab axes (automatic: +z).
Eigen::Vector3d up_vector(LabUp up);
// The rotation taking the file's lab axes to quadwalk's z-up frame (v_quadwalk = R v_file):
// the up axis becomes +z and, for a horizontal-axis-up lab, x stays x (+y up: (x, -z, y), the
// OpenSim convention; -y: (x, z, -y); +x: (-z, y, x); -x: (z, y, -x); -z: (x, -y, -z)).
Eigen::Matrix3d to_z_up(LabUp up);

struct ForcePlateParams {
  // The centre of pressure is undefined where the plate's vertical force is
  // below this magnitude (N): there it is NaN, and it is never summed.
  double cop_min_fz_N = 10.0;
  // Subtract each channel's mean over the FORCE_PLATFORM:ZERO frames (the
  // unloaded baseline) before calibration; ZERO = [0, 0] means no baseline (C3D).
  bool zero_baseline = true;
  // The laboratory's vertical; automatic: from the plates' normals (and the markers).
  LabUp lab_up = LabUp::automatic;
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

// Samples (rows of samples x 3) that lie in a run of at least kConstantRun consecutive rows
// with bit-identical values: filler (a writer's zero-filled tail decodes to a constant) or a
// saturated amplifier, never a measurement, whose noise changes every sample.
inline constexpr Eigen::Index kConstantRun = 10;
std::vector<bool> constant_runs(const Eigen::MatrixXd& force_N);

// The physics check: the ground pushes the animal up. True when, over the loaded and varying
// samples (the force along `up`, the lab's vertical in the record's axes, beyond the COP
// threshold in magnitude, outside constant runs), the downward total is larger than the upward
// one: the record holds the force on the plate, not on the animal. The caller negates and
// says so in its own words.
bool points_down_when_loaded(const Eigen::MatrixXd& force_N, const ForcePlateParams& params,
                             const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

// The lab's vertical for `params.lab_up`: fixed choices as they are; automatic from the plate
// normals (each plate's z axis in lab axes, which C3D and QTM point down into the plate): the
// lab axis they share, its sign from the markers (the subject is above the plates; `markers`
// frames x 3 each, lab axes, any unit, NaN = missing; `plate_centres` the plates' surface
// centres, same unit) or else from the normals. +z when the plates do not agree on an axis or
// there are none. A detected non-z axis, or a disagreement, is said in `warnings` (the y-up
// laboratory hint).
LabUp resolve_lab_up(const ForcePlateParams& params, const std::vector<Eigen::Vector3d>& normals,
                     const std::vector<Eigen::Vector3d>& plate_centres,
                     const std::vector<Eigen::MatrixXd>& markers,
                     std::vector<std::string>& warnings);

}  // namespace quadwalk
