#pragma once
// COM motion from the force plate over one step, after Cavagna (1975), with
// the paper's drift constraints ("Empirical measurements"): integrate a
// single step, hind-foot contact H1 to contralateral hind contact H2, then
// duplicate it to a stride assuming left-right symmetry.

#include <Eigen/Core>

#include <vector>

#include "stages/com/params.hpp"

namespace quadwalk {

struct ComInput {
  double force_rate_hz = 0.0;
  double force_t0_s = 0.0;
  Eigen::MatrixXd force_N;  // filtered GRF, rows = samples, Fx, Fy, Fz in lab axes
  int direction = +1;       // +1: the dog walks towards +x; -1: towards -x
  double H1_s = 0.0;        // step start (hind-foot contact)
  double H2_s = 0.0;        // step end (contralateral hind-foot contact)
  double V_mps = 0.0;       // mean horizontal speed from kinematics
  double mass_kg = 0.0;     // configured body mass
};

struct ComOutput {
  // Uniform grid over one stride (two copies of the step), starting at H1:
  // t_s[k] = k * dt_s, k = 0 .. 2n-1.
  double dt_s = 0.0;
  int step_samples = 0;
  std::vector<double> t_s;
  std::vector<double> ax_mps2, az_mps2;  // after the constraints
  std::vector<double> vx_mps, vz_mps;    // forward (direction of travel) and up
  std::vector<double> z_m;               // COM height relative to its mean
  std::vector<double> Fx_N, Fz_N;        // forward and vertical GRF on the grid
  double plate_mass_kg = 0.0;            // mean(Fz)/g over the step
  double mass_kg = 0.0;
  double dvx_resid_mps = 0.0;  // net horizontal impulse / m over the step
  double dvz_resid_mps = 0.0;  // net (Fz - m g) impulse / m over the step
  bool drift_flag = false;     // |dv| above ComParams::drift_limit_mps
};

ComOutput run_com(const ComInput& in, const ComParams& params);

}  // namespace quadwalk
