dog: dog3
notes: first-day sample trial, made by scripts/make_sample_trials.py
truth:
  direction: -x
  V_mps: 1.05
  T_s: 0.78
  phase_pct: 11.0
  duty_factor: 0.64
  H1_s: 0.35
  theta_hind_deg: 26.4303
  froude: 0.24432
  Ep_amp_J: 3.61891
  ER: 0.72339
