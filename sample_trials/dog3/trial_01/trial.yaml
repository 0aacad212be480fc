dog: dog3
notes: first-day sample trial, made by scripts/make_sample_trials.py
truth:
  direction: +x
  V_mps: 0.8
  T_s: 0.9
  phase_pct: 12.0
  duty_factor: 0.68
  H1_s: 0.35
  theta_hind_deg: 23.0357
  froude: 0.14183
  Ep_amp_J: 4.25754
  ER: 0.39312
