#include "stages/load/force_plate.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

namespace quadwalk {
namespace {

struct LabUpName {
  LabUp up;
  const char* name;
  int axis;     // 0, 1, 2
  double sign;  // +1, -1
};
constexpr std::array<LabUpName, 7> kLabUp = {{{LabUp::automatic, "auto", 2, 1.0},
                                              {LabUp::pos_x, "+x", 0, 1.0},
                                              {LabUp::neg_x, "-x", 0, -1.0},
                                              {LabUp::pos_y, "+y", 1, 1.0},
                                              {LabUp::neg_y, "-y", 1, -1.0},
                                              {LabUp::pos_z, "+z", 2, 1.0},
                                              {LabUp::neg_z, "-z", 2, -1.0}}};

const LabUpName& entry(LabUp up) {
  for (const auto& e : kLabUp) {
    if (e.up == up) return e;
  }
  return kLabUp.front();
}

LabUp lab_up_of(int axis, double sign) {
  for (const auto& e : kLabUp) {
    if (e.up != LabUp::automatic && e.axis == axis && e.sign == sign) return e.up;
  }
  return LabUp::pos_z;
}

std::string fmt3(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3g, %.3g, %.3g)", v.x(), v.y(), v.z());
  return buf;
}

}  // namespace

std::string_view to_string(LabUp up) {
  return entry(up).name;
}

std::vector<std::string> lab_up_names() {
  std::vector<std::string> out;
  for (const auto& e : kLabUp) out.emplace_back(e.name);
  return out;
}

std::optional<LabUp> parse_lab_up(std::string_view text) {
  for (const auto& e : kLabUp) {
    if (text == e.name) return e.up;
  }
  return std::nullopt;
}

Eigen::Vector3d up_vector(LabUp up) {
  const LabUpName& e = entry(up);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v(e.axis) = e.sign;
  return v;
}

Eigen::Matrix3d to_z_up(LabUp up) {
  // Rows: quadwalk's x, y, z in the file's axes. z is the up vector; x stays the file's x
  // unless x is the vertical, where y stays y; the remaining row makes the frame right-handed.
  const Eigen::Vector3d z = up_vector(up);
  Eigen::Matrix3d r;
  if (entry(up).axis == 0) {
    const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
    r.row(0) = y.cross(z).transpose();
    r.row(1) = y.transpose();
  } else {
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
    r.row(0) = x.transpose();
    r.row(1) = z.cross(x).transpose();
  }
  r.row(2) = z.transpose();
  return r;
}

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

std::vector<bool> constant_runs(const Eigen::MatrixXd& force_N) {
  const Eigen::Index n = force_N.rows();
  std::vector<bool> out(static_cast<std::size_t>(n), false);
  Eigen::Index start = 0;
  for (Eigen::Index i = 1; i <= n; ++i) {
    if (i < n && force_N.row(i) == force_N.row(start)) continue;
    if (i - start >= kConstantRun) {
      std::fill(out.begin() + start, out.begin() + i, true);
    }
    start = i;
  }
  return out;
}

bool points_down_when_loaded(const Eigen::MatrixXd& force_N, const ForcePlateParams& params,
                             const Eigen::Vector3d& up) {
  const std::vector<bool> filler = constant_runs(force_N);
  double upward = 0.0, downward = 0.0;
  for (Eigen::Index i = 0; i < force_N.rows(); ++i) {
    if (filler[static_cast<std::size_t>(i)]) continue;
    const double fv = force_N.row(i).dot(up.transpose());
    if (fv > params.cop_min_fz_N) upward += fv;
    if (fv < -params.cop_min_fz_N) downward -= fv;
  }
  return downward > upward;
}

LabUp resolve_lab_up(const ForcePlateParams& params, const std::vector<Eigen::Vector3d>& normals,
                     const std::vector<Eigen::Vector3d>& plate_centres,
                     const std::vector<Eigen::MatrixXd>& markers,
                     std::vector<std::string>& warnings) {
  if (params.lab_up != LabUp::automatic) return params.lab_up;
  if (normals.empty()) return LabUp::pos_z;
  // The axis every plate's normal lies along (within about 25 degrees).
  int axis = -1;
  double down_sum = 0.0;  // normals point down into the plate: their sum along the axis
  for (const Eigen::Vector3d& n : normals) {
    Eigen::Index a = 0;
    n.cwiseAbs().maxCoeff(&a);
    if (std::fabs(n(a)) < 0.9 || (axis >= 0 && a != axis)) {
      std::string all;
      for (const auto& m : normals) all += (all.empty() ? "" : ", ") + fmt3(m);
      warnings.push_back("lab_up auto: the force plates' normals " + all +
                         " do not share one lab axis; z is taken as up (set raw.lab_up to "
                         "say which lab axis points up)");
      return LabUp::pos_z;
    }
    axis = static_cast<int>(a);
    down_sum += n(a);
  }
  if (axis == 2)
    return LabUp::pos_z;  // the pipeline's own frame: the plates' sign is
                          // judged by the physics check, not the corner order
  // The subject is above the plates: the markers' median along the axis against the plates'.
  std::vector<double> heights;
  double plate_level = 0.0;
  for (const auto& c : plate_centres)
    plate_level += c(axis) / static_cast<double>(plate_centres.size());
  for (const auto& m : markers) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (std::isfinite(m(i, axis))) heights.push_back(m(i, axis) - plate_level);
    }
  }
  double sign = down_sum < 0.0 ? 1.0 : -1.0;
  std::string why = "the plates' normals, which point down into the plates";
  if (heights.size() >= 10) {
    auto mid = heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / 2);
    std::nth_element(heights.begin(), mid, heights.end());
    if (*mid != 0.0) {
      sign = *mid > 0.0 ? 1.0 : -1.0;
      why = "the markers, which lie on that side of the plates";
    }
  }
  const LabUp up = lab_up_of(axis, sign);
  const char axis_name[] = {'x', 'y', 'z'};
  warnings.push_back(std::string("lab_up auto: the force plates' normals lie along the lab ") +
                     axis_name[axis] + " axis: a " + axis_name[axis] + "-up laboratory; " +
                     std::string(to_string(up)) + " is taken as up (its sign from " + why +
                     ") and force and markers are rotated into quadwalk's z-up frame (set "
                     "raw.lab_up to say otherwise)");
  return up;
}

}  // namespace quadwalk
