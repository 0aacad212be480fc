#pragma once
// The synthetic walking dog (docs/stages/simulate.md): limb-by-limb ground
// reaction forces summed as a force plate sees them, the true COM motion
// integrated from them, foot and trunk markers, measurement effects, and the
// truth the pipeline is checked against. Pure numerics: no I/O, no YAML.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "stages/simulate/params.hpp"

namespace quadwalk::simulate {

struct Morph {
  double mass_kg = 0.0, hindlimb_m = 0.0, forelimb_m = 0.0, back_m = 0.0;
  double p = 0.6;  // mass bias towards the shoulders (the paper's p)
};

// Feet in marker order of the files: LH, RH, LF, RF.
inline constexpr std::array<const char*, 4> kFeet = {"LH", "RH", "LF", "RF"};

// Everything that fixes one trial; the planner derives it from the dog's laws.
struct TrialSpec {
  std::string dog, name, speed_label;
  Morph morph;
  double V_mps = 0.0, T_s = 0.0, phase_pct = 0.0;
  double duty_hind = 0.65, duty_fore = 0.67;
  double shape_q = 0.0;  // Alexander and Jayes's vertical force shape factor, every limb
  double kx = 0.0;       // fore-aft force as a fraction of the force along the leg
  double hind_propulsion_frac = 0.02;
  int direction = +1;      // +1 towards +x
  double froude = 0.0;     // V^2 / (g L_hind)
  double cr_target = 0.0;  // the compliance law's CR (what shape_q was solved for)
  std::uint64_t seed = 1;
  MeasurementParams measurement;
  FeetParams feet;
};

// The periodic true COM motion over one step (it repeats every T/2 by
// left-right symmetry), relative to H1, on a fine uniform grid.
struct ComPath {
  double step_s = 0.0, dt_s = 0.0;
  std::vector<double> x_osc_m, z_m, vx_mps, vz_mps;  // x = V t + x_osc; z about its mean
};

// One stance of one foot (s, on the trial's clock).
struct TrueContact {
  double on_s = 0.0, off_s = 0.0;
};

struct Truth {
  int direction = +1;
  double V_mps = 0, T_s = 0, phase_pct = 0, theta_hind_deg = 0, froude = 0, mass_kg = 0;
  double duty_hind = 0, duty_fore = 0;
  double H1_s = 0, H2_s = 0, F1_s = 0;
  std::array<std::vector<TrueContact>, 4>
      contacts;                               // LH, RH, LF, RF, every one overlapping the record
  double ER = 0, Ep_amp_J = 0, Ek_amp_J = 0;  // noise-free COM over the stride (Eq. 8)
  double Ep_amp_mod_J = 0, CR = 0, cr_target = 0;  // stiff-limbed model, Eq. 9
  double shape_q = 0, kx = 0;
  double Fx_offset_N = 0, Fz_offset_N = 0, hum_N = 0;
  int marker_gaps = 0;
};

struct SimulatedTrial {
  TrialSpec spec;
  double force_rate_hz = 0, marker_rate_hz = 0;
  Eigen::MatrixXd force_N;  // rows = samples at i / rate; Fx, Fy, Fz (lab axes, force on the dog)
  std::vector<std::string> marker_names;   // trunk, LH, RH, LF, RF
  std::vector<Eigen::MatrixXd> markers_m;  // M x 3 each, NaN = occluded
  Truth truth;
};

// Vertical force of one limb at stance fraction s in [0, 1] with unit
// amplitude (Alexander and Jayes 1978): cos(pi u) - q cos(3 pi u), u = s - 1/2.
double vertical_shape(double s, double q);
// Integral of vertical_shape over s in [0, 1]: (2 / pi) (1 + q / 3).
double vertical_shape_integral(double q);

// Total ground reaction force (Fx forward, Fy, Fz; noise-free, walking
// towards +x) at time t measured from H1 (the LH contact of the step).
Eigen::Vector3d limb_forces(const TrialSpec& s, double t_from_H1);

// The periodic COM solution over one step: mean vz 0, mean vx V (integration
// constants of a steady walk).
ComPath com_path(const TrialSpec& s, int samples_per_step = 8000);

struct PathEnergetics {
  double ER = 0, Ep_amp_J = 0, Ek_amp_J = 0;
};
PathEnergetics path_energetics(const ComPath& c, double mass_kg);

// Ep amplitude of the stiff-limbed 4-bar model for the trial's V, T, phase
// (the pipeline's matched model run with default settings).
double model_Ep_amp(const TrialSpec& s);

// The shape factor q for which the true Ep amplitude is `ep_amp_J`, on the
// vaulting branch (q above the amplitude's minimum) or the bouncing branch
// (below it). Throws NumericsError("simulate", ...) when out of reach.
double solve_shape_factor(const TrialSpec& s, double ep_amp_J, bool vaulting);

// Writes the records and the truth of one trial, deterministically from
// spec.seed.
SimulatedTrial synthesize_trial(const TrialSpec& spec);

// The trials of one dog from its laws (names trial_01.. in speed order),
// deterministic from `seed`.
std::vector<TrialSpec> plan_dog(const std::string& dog_id, const Morph& morph,
                                const DogSimParams& dog, const StudySimParams& study,
                                std::uint64_t seed);

// A deterministic generator (splitmix64 seeding a 64-bit xorshift*), the same
// numbers on every platform, unlike the standard distributions.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  double uniform();  // [0, 1)
  double normal();   // standard normal (Box-Muller)

 private:
  std::uint64_t state_;
};
std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b);

}  // namespace quadwalk::simulate
