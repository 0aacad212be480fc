#pragma once
// The matched run of the stiff-limbed passive 4-bar linkage model (Model construction,
// Collision calculations, Model powering strategies; docs/stages/model.md). Pure numerics.

#include <string>
#include <vector>

#include "stages/model/linkage.hpp"
#include "stages/model/params.hpp"
#include "stages/model/step_model.hpp"

namespace quadwalk::model {

struct ModelInput {
  Morphology morph;
  double V_mps = 0;      // mean horizontal speed to match
  double T_s = 0;        // stride period
  double phase_pct = 0;  // limb phase (Eq. 3 input; Eq. 1 with PhaseInput::timing)
  // Fill ModelOutput::series at params.sample_rate_hz. The pipeline samples the model on the
  // observed stride's time base instead (sample_stride) and turns this off: the series would be
  // computed for nothing.
  bool sample_own_series = true;
  // Fill Ek_amp_J and Erot_amp_J (each a scan and two golden-section refinements per
  // segment). Off when nothing reads them: the uncertainty draws, whose quantities do not
  // include them (StageContext::summary_only); they are then NaN.
  bool kinetic_amplitudes = true;
};

enum class Foot { hind, fore };

struct ContactEvent {
  double t_s = 0;  // from the first hind contact
  Foot foot = Foot::hind;
  double theta_hind_rad = 0;  // angle of the hind leg that is in stance after the contact
  double x_m = 0, z_m = 0;    // COM at the contact
  double gamma_rad = 0;       // deflection of the COM path (tangents either side, Fig. 2)
  double v_before_mps = 0;    // COM speed just before the contact, v
  double v_after_mps = 0;     // v' = v cos(gamma) (Eq. 4), before any energy is returned
  double dE_coll_J = 0;       // Eq. 6
  double E_before_J = 0;      // total mechanical energy just before the contact
  double E_after_J = 0;       // after the collision and any recovery at this contact
  // Velocity jump across the contact (collision and recovery), for the impulse in the forces.
  double dvx_mps = 0, dvz_mps = 0;
};

// The model's motion over one stride from hind contact, on a time base. The forces include the
// contact impulses, each put into the sample whose interval holds its instant (so the mean
// vertical force over a stride is the body weight, and the peaks depend on the sample rate, as
// the paper notes for its increments).
// hind_angle_rad: theta of the stance hind leg (-theta_hind .. +theta_hind in each step).
struct StrideSeries {
  std::vector<double> t_s, hind_angle_rad, x_m, z_m, vx_mps, vz_mps, ax_mps2, az_mps2;
  std::vector<double> Fx_N, Fz_N, Ep_J, Ek_J, Erot_J, body_angle_rad;
};

struct ModelOutput {
  Morphology morph;
  Strategy strategy = Strategy::immediate;
  Integrator integrator = Integrator::increments;
  double V_mps = 0, T_s = 0;
  double I_kgm2 = 0;
  StepGeometry geometry;
  double theta_hind_rad = 0;       // Eq. 2
  double theta_fore_rad = 0;       // fore sweep (L_fore sin = L_hind sin theta_hind)
  double theta_fore_star_rad = 0;  // paper's sign: > 0 while the fore foot is ahead (Eq. 3)
  double phase_geom_pct = 0;       // Eq. 3, in [0, 50)
  double phase_time_pct = 0;       // Eq. 1 from the model's own contact times
  double E_total_J = 0;            // total energy after the recovery point (all of it for
                                   // immediate, where it is constant)
  double V_model_mps = 0;          // mean horizontal speed reached
  double T_model_s = 0;            // the model's stride period (equals T_s)
  double Ep_amp_mod_J = 0, Ek_amp_J = 0, Erot_amp_J = 0;  // peak-to-peak over the stride
  double gamma_hind_rad = 0, gamma_fore_rad = 0;
  double v_hind_mps = 0, v_fore_mps = 0;               // speeds just before the contacts
  double dE_hind_J = 0, dE_fore_J = 0, dE_step_J = 0;  // per step, Eq. 6
  double az_min_mps2 = 0;  // lowest vertical acceleration between contacts
  double az_min_t_s = 0;   // when (first step)
  int energy_evaluations = 0;
  bool energy_kinsol = false;            // KINSOL's Newton answer (else the Brent fallback)
  std::vector<ContactEvent> contacts;    // the stride's four contacts, in time order
  std::array<SegmentTable, 2> segments;  // the first step; the second is it shifted
  StrideSeries series;                   // at params.sample_rate_hz (empty unless asked for)
};

ModelOutput run_model(const ModelInput& in, const ModelParams& params);

// t_k = k / rate_hz for k = 0 .. floor(T_s rate_hz) (includes T_s when it falls on a sample).
std::vector<double> uniform_time_base(double T_s, double rate_hz);

// The model series at times t_s (any times: the stride repeats, x advancing 2 S per stride).
StrideSeries sample_stride(const ModelOutput& out, const std::vector<double>& t_s);

// Eq. 9: CR = a_Ep,obs / a_Ep,mod.
double compression_ratio(double Ep_amp_obs_J, double Ep_amp_mod_J);
// Eq. 10: CR_biped = a_Ep,obs / (m g L (1 - cos theta)).
double compression_ratio_biped(double Ep_amp_obs_J, double mass_kg, double L_m, double theta_rad);

// Eq. 2: theta_hind = asin(V T / (4 L_hind)). Throws NumericsError when V T > 4 L_hind.
double theta_hind_from_kinematics(double V_mps, double T_s, double hindlimb_m);

}  // namespace quadwalk::model
