# Generator settings of the bundled study: `quadwalk simulate config/simulate.yaml -o sample_trials`
# writes sample_trials/dog1..dog5 (docs/stages/simulate.md explains every law and value).
# Morphology comes from the dog files (the paper's Table 1); theta_hind and phase means and
# s.d.s are Table 1's; trial counts are Table 1's.
seed: 20070101
measurement:
  force_rate_hz: 1000          # Kistler 9827BA in the paper
  marker_rate_hz: 240          # Qualisys in the paper
  force_noise_N: 2.0           # RMS, each channel
  plate_offset_Fx_max_N: 2.0   # zero offsets drawn per trial, magnitude in [max/2, max]
  plate_offset_Fz_max_N: 0.3
  mains_hum_N: 1.5             # in a fraction of the trials
  mains_hz: 50
  mains_hum_fraction: 0.3
  marker_noise_m: 0.001
  gaps_per_trial: 2
  gap_min_frames: 2
  gap_max_frames: 6
  alternate_direction: true    # trial_02, trial_04, ... walk towards -x
feet:
  swing_height_frac: 0.12
  touchdown_accel_mps2: 40
  stance_marker_z_m: 0.012
  half_width_frac: 0.16
  lateral_force_frac: 0.04
dogs:
  - dog_file: dogs/dog1.yaml
    n_trials: 6
    froude: [0.10, 0.40]
    theta_hind_deg: {mean: 25.3, sd: 2.2, speed_corr: 0.7}
    phase_pct: {mean: 16.5, sd: 0.9}
    duty_factor: {at_fr0: 0.72, per_fr: -0.30, fore_extra: 0.02}
    compliance: {gait: vaulting, cr_at_fr0: 1.05, cr_per_fr: -1.5, cr_sd: 0.04}
    fore_aft: {kx_at_fr0: 0.35, kx_per_fr: 2.0, hind_propulsion_frac: 0.02}
  - dog_file: dogs/dog2.yaml
    n_trials: 5
    froude: [0.10, 0.42]
    theta_hind_deg: {mean: 26.7, sd: 1.2, speed_corr: 0.7}
    phase_pct: {mean: 12.9, sd: 1.6}
    duty_factor: {at_fr0: 0.72, per_fr: -0.30, fore_extra: 0.02}
    compliance: {gait: vaulting, cr_at_fr0: 1.05, cr_per_fr: -1.5, cr_sd: 0.04}
    fore_aft: {kx_at_fr0: 0.35, kx_per_fr: 2.0, hind_propulsion_frac: 0.02}
  - dog_file: dogs/dog3.yaml
    n_trials: 6
    froude: [0.06, 0.42]
    theta_hind_deg: {mean: 23.4, sd: 1.6, speed_corr: 0.7}
    phase_pct: {mean: 11.6, sd: 1.8}
    duty_factor: {at_fr0: 0.72, per_fr: -0.30, fore_extra: 0.02}
    compliance: {gait: vaulting, cr_at_fr0: 1.05, cr_per_fr: -1.5, cr_sd: 0.04}
    fore_aft: {kx_at_fr0: 0.35, kx_per_fr: 2.0, hind_propulsion_frac: 0.02}
  - dog_file: dogs/dog4.yaml
    n_trials: 8
    froude: [0.10, 0.45]
    theta_hind_deg: {mean: 25.4, sd: 1.7, speed_corr: 0.7}
    phase_pct: {mean: 9.6, sd: 1.6}
    duty_factor: {at_fr0: 0.72, per_fr: -0.30, fore_extra: 0.02}
    compliance: {gait: vaulting, cr_at_fr0: 1.05, cr_per_fr: -1.5, cr_sd: 0.04}
    fore_aft: {kx_at_fr0: 0.35, kx_per_fr: 2.0, hind_propulsion_frac: 0.02}
  - dog_file: dogs/dog5.yaml
    n_trials: 10
    froude: [0.23, 0.46]         # the paper's range for its Dog 5
    theta_hind_deg: {mean: 18.2, sd: 0.9, speed_corr: 0.7}
    phase_pct: {mean: 15.8, sd: 1.5}
    duty_factor: {at_fr0: 0.72, per_fr: -0.30, fore_extra: 0.02}
    compliance: {gait: bouncing, cr_at_fr0: 0.8, cr_per_fr: -0.8, cr_sd: 0.04}
    fore_aft: {kx_at_fr0: 0.3, kx_per_fr: 0.0, hind_propulsion_frac: 0.02}
