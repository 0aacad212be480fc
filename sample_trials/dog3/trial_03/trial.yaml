dog: dog3
notes: first-day sample trial, made by scripts/make_sample_trials.py
truth:
  direction: +x
  V_mps: 1.3
  T_s: 0.7
  phase_pct: 13.5
  duty_factor: 0.6
  H1_s: 0.35
  theta_hind_deg: 29.6411
  froude: 0.37451
  Ep_amp_J: 2.98028
  ER: 0.95222
