#pragma once
// Settings of the synthetic walking-dog generator (`quadwalk simulate`,
// docs/stages/simulate.md), with their defaults. Config keys are the member
// names (config/simulate.yaml): study-wide measurement and foot settings, and
// per-dog gait laws.

#include <cstdint>
#include <string>
#include <vector>

namespace quadwalk::simulate {

// What the lab adds to the true mechanics. Each effect can be switched off
// by setting it to 0.
struct MeasurementParams {
  double force_rate_hz = 1000.0;  // Kistler plate rate of the paper
  double marker_rate_hz = 240.0;  // Qualisys rate of the paper
  // White Gaussian noise on each force channel (N RMS): a few N, what a
  // plate amplifier shows at rest.
  double force_noise_N = 2.0;
  // Plate zero offsets (N, lab axes), drawn per trial with a magnitude in
  // [max/2, max] and either sign. The Fz bound stays below the pipeline's
  // 0.05 kg plate-mass resolution (0.49 N).
  double plate_offset_Fx_max_N = 2.0;
  double plate_offset_Fz_max_N = 0.3;
  // Mains hum (N amplitude on every channel) at mains_hz, in a fraction of
  // the trials (drawn per trial).
  double mains_hum_N = 1.5;
  double mains_hz = 50.0;
  double mains_hum_fraction = 0.3;
  // White Gaussian noise on every marker coordinate (m).
  double marker_noise_m = 0.001;
  // Short marker occlusions per trial (NaN runs) of gap_min..gap_max frames:
  // on a foot marker in mid-swing, or on the trunk marker outside the
  // analysed step (docs/stages/simulate.md says why there).
  int gaps_per_trial = 2;
  int gap_min_frames = 2;
  int gap_max_frames = 6;
  // Trials walking towards -x: every second trial (trial_02, trial_04, ...).
  bool alternate_direction = true;

  std::vector<std::string> validate() const;
};

// Foot marker kinematics.
struct FeetParams {
  // Peak swing clearance as a fraction of the limb length.
  double swing_height_frac = 0.12;
  // Horizontal paw acceleration right after lift-off and deceleration right
  // before touchdown (m/s^2): the swing's speed rises and falls along a
  // quarter sine with this slope at the contact, then cruises (docs).
  double touchdown_accel_mps2 = 40.0;
  // Marker centre height above the floor in stance (m).
  double stance_marker_z_m = 0.012;
  // Lateral offset of each foot from the midline (fraction of the back length).
  double half_width_frac = 0.16;
  // Lateral GRF of each limb as a fraction of its vertical force (medially
  // directed, cancels left to right).
  double lateral_force_frac = 0.04;

  std::vector<std::string> validate() const;
};

// A linear law y = at_fr0 + per_fr * Froude.
struct LinearLaw {
  double at_fr0 = 0.0;
  double per_fr = 0.0;
  double operator()(double froude) const { return at_fr0 + per_fr * froude; }
};

// Per-dog gait laws. Morphology comes from the dog file (Table 1).
struct DogSimParams {
  std::string dog_file;  // relative to the generator file
  int n_trials = 0;
  double froude_min = 0.1, froude_max = 0.4;
  // theta_hind (Eq. 2) of the trials: mean and s.d. over the dog's trials
  // (Table 1), with correlation speed_corr to the trial's speed rank (stride
  // length grows with speed); the stride period follows as
  // T = 4 L_hind sin(theta_hind) / V, i.e. stride frequency V / (4 L sin theta).
  double theta_hind_mean_deg = 24.0, theta_hind_sd_deg = 1.5, theta_speed_corr = 0.7;
  // Limb phase (Eq. 1) mean and s.d. over the trials (Table 1).
  double phase_mean_pct = 12.0, phase_sd_pct = 1.5;
  // Hind duty factor D(Fr) (> 0.5, falling with speed); fore feet stand
  // fore_duty_extra longer.
  LinearLaw duty_factor{0.72, -0.30};
  double fore_duty_extra = 0.02;
  // Limb compliance: the fraction of the stiff-limbed 4-bar COM excursion
  // the limbs keep, CR(Fr); the vertical force shape factor q of every limb
  // is solved so the true Ep amplitude is CR(Fr) times the model's.
  LinearLaw compression_ratio{1.05, -1.5};
  // Trial-to-trial scatter about that law (s.d. of a Gaussian, drawn after
  // the kinematics so theta_hind and phase are unchanged): real dogs do not
  // sit on a line (the paper's Fig. 4 scatters by a few hundredths).
  double compression_ratio_sd = 0.0;
  // "vaulting" (double-humped limb forces, COM highest in mid-support) or
  // "bouncing" (single-humped, COM lowest; Dog 5).
  std::string gait = "vaulting";
  // Fore-aft force of each limb as a fraction kx(Fr) of the force along the
  // leg (kx = 1: GRF along the hip-foot or shoulder-foot line).
  LinearLaw fore_aft{0.35, 2.0};
  // Net propulsive impulse of each hind limb (fraction of m g, sine-shaped
  // over stance), balanced exactly by braking in the fore limbs.
  double hind_propulsion_frac = 0.02;

  std::vector<std::string> validate() const;
};

// The generator file: seed, measurement and foot settings, dogs.
struct StudySimParams {
  std::uint64_t seed = 20070101;
  MeasurementParams measurement;
  FeetParams feet;
  std::vector<DogSimParams> dogs;

  std::vector<std::string> validate() const;
};

}  // namespace quadwalk::simulate
