#pragma once
// One step of the 4-bar model for a given morphology, theta_hind and phase: the geometry that
// does not depend on speed, the collision geometry, the energy levels of the powering
// strategies, and the step time for a total energy by either integrator. run_model, the sweep
// and the walking limit are built on it.

#include <array>
#include <span>
#include <vector>

#include "stages/model/linkage.hpp"
#include "stages/model/params.hpp"
#include "stages/model/root_find.hpp"

namespace quadwalk::model {

// Energy bookkeeping of one step for a strategy (Model powering strategies, Eqs 4-6).
struct StepLevels {
  std::array<double, 2> E_seg{0, 0};      // total energy on segment 0 (hind->fore), 1 (fore->hind)
  double v_hind_mps = 0, v_fore_mps = 0;  // COM speed just before each contact
  double dE_hind_J = 0, dE_fore_J = 0;    // Eq. 6
  double E_before_hind_J = 0, E_before_fore_J = 0;
  bool feasible = true;  // false when some energy level cannot reach a contact
};

// The (theta, t) table of one segment once the energy is known.
struct SegmentTable {
  double hind_foot_m = 0, fore_foot_m = 0;
  double E_J = 0;
  double theta_begin_rad = 0, theta_end_rad = 0;
  double duration_s = 0;
  std::vector<double> t_s, theta_rad, thetadot_rad_s;
};

class StepModel {
 public:
  StepModel(const Morphology& m, double theta_hind_rad, double phase_pct, const ModelParams& p);

  const Morphology& morph() const { return m_; }
  const StepGeometry& geometry() const { return g_; }
  const ModelParams& params() const { return p_; }
  double inertia_kgm2() const { return I_; }
  bool segment_empty(int k) const { return empty_[k]; }

  LinkageState state(int k, double theta_rad) const;
  // The same at every angle of theta_rad, into out (eval_linkage's four-at-a-time form).
  void states(int k, std::span<const double> theta_rad, std::vector<LinkageState>& out) const;
  // Generalised inertia M = m |r'|^2 + I beta'^2 and its derivative along theta.
  double M(const LinkageState& s) const;
  double dM(const LinkageState& s) const;
  // theta_dot^2 = 2 (E - m g z) / M (negative when E is below the potential energy).
  double thetadot2(const LinkageState& s, double E_J) const;
  // Vertical and horizontal COM accelerations between contacts at energy E.
  double az(const LinkageState& s, double E_J) const;
  double ax(const LinkageState& s, double E_J) const;

  // Contact geometry: the states on either side of the hind contact (end of segment 1 of the
  // previous step, start of segment 0) and of the fore contact (end of 0, start of 1).
  const LinkageState& hind_before() const { return hb_; }
  const LinkageState& hind_after() const { return ha_; }
  const LinkageState& fore_before() const { return fb_; }
  const LinkageState& fore_after() const { return fa_; }
  // Deflection of the COM path at each contact, from the tangents either side (Fig. 2).
  double gamma_hind_rad() const { return gamma_h_; }
  double gamma_fore_rad() const { return gamma_f_; }

  StepLevels levels(double E0_J, Strategy s) const;
  // Time of segment k at energy E (+inf when E cannot carry the body over the segment).
  double segment_time(int k, double E_J) const;
  double step_time(double E0_J, Strategy s) const;
  // Solves E0 so the step lasts T_step_s (mean horizontal speed step_m / T_step_s).
  double solve_energy(double T_step_s, Strategy s, RootResult* info = nullptr) const;
  SegmentTable segment_table(int k, double E_J) const;

  // Highest COM point of the step (continuous path), and of each segment.
  double z_max_m() const { return std::max(zmax_[0], zmax_[1]); }
  double z_min_m() const { return std::min(zmin_[0], zmin_[1]); }

  // Extremes of a function of theta over segment k: scan, then golden-section refinement.
  // Returns {min, theta at min, max, theta at max}.
  template <class F>
  std::array<double, 4> extremes(int k, F&& f) const {
    return search(k, f, true);
  }
  // The minimum alone, {min, theta at min}: the same scan, the maximum left unrefined.
  template <class F>
  std::array<double, 2> minimum(int k, F&& f) const {
    const auto r = search(k, f, false);
    return {r[0], r[1]};
  }

  // Scan nodes of segment k (theta values, states).
  const std::vector<LinkageState>& scan(int k) const { return scan_[k]; }

 private:
  // The increments scheme's duration of each increment of segment k at energy E, in order,
  // passed to f (E must clear the segment's top).
  template <class F>
  void for_increment_durations(int k, double E, F&& f) const;
  // extremes(): the maximum refined only when refine_max (else r[2], r[3] are the scan's).
  template <class F>
  std::array<double, 4> search(int k, F&& f, bool refine_max) const;

  Morphology m_;
  ModelParams p_;
  StepGeometry g_;
  double I_ = 0;
  std::array<bool, 2> empty_{false, false};
  LinkageState hb_, ha_, fb_, fa_;
  double gamma_h_ = 0, gamma_f_ = 0;
  std::array<double, 2> zmax_{0, 0}, zmin_{0, 0};
  std::array<std::vector<LinkageState>, 2> scan_;
  // Increments scheme: per segment node angles, and per increment m|dr|^2 + I dbeta^2 and the
  // mean node height; per node its COM height and M (segment_table's rates at the nodes, from
  // the states the constructor evaluated, not a second evaluation of each).
  std::array<std::vector<double>, 2> node_theta_, inc_num_, inc_zmid_, node_z_, node_M_;
  std::array<double, 2> inc_zmid_max_{0, 0};
};

template <class F>
std::array<double, 4> StepModel::search(int k, F&& f, bool refine_max) const {
  const auto& nodes = scan_[k];
  std::array<double, 4> r{0, 0, 0, 0};
  if (nodes.empty()) return r;
  std::size_t imin = 0, imax = 0;
  std::vector<double> v(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    v[i] = f(nodes[i]);
    if (v[i] < v[imin]) imin = i;
    if (v[i] > v[imax]) imax = i;
  }
  r = {v[imin], nodes[imin].theta_rad, v[imax], nodes[imax].theta_rad};
  const double tol = 1e-10;
  auto refine = [&](std::size_t i, double sign, double& val, double& th) {
    if (i == 0 || i + 1 == nodes.size()) return;  // an end point: a contact, exact already
    const double a = nodes[i - 1].theta_rad, b = nodes[i + 1].theta_rad;
    const double x = golden_min([&](double t) { return sign * f(state(k, t)); }, a, b, tol);
    const double fx = f(state(k, x));
    if (sign * fx < sign * val) {
      val = fx;
      th = x;
    }
  };
  refine(imin, 1.0, r[0], r[1]);
  if (refine_max) refine(imax, -1.0, r[2], r[3]);
  return r;
}

}  // namespace quadwalk::model
