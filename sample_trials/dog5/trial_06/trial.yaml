dog: dog5
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 13
  V_mps: 1.12310109
  T_s: 0.401604393
  phase_pct: 13.8298946
  theta_hind_deg: 18.2536219  # Eq. 2
  froude: 0.357162773
  duty_factor_hind: 0.612851168
  duty_factor_fore: 0.632851168
  H1_s: 0.321  # LH contact starting the analysed step
  H2_s: 0.521802197
  F1_s: 0.376541464
  ER: 0.0149775897  # Eq. 8 over the noise-free stride
  Ep_amp_J: 0.741013654
  Ek_amp_J: 0.247065974
  Ep_amp_mod_J: 1.51681208  # stiff-limbed 4-bar model, default settings
  CR: 0.488533593  # Eq. 9
  CR_target: 0.488532443  # the compliance law
  shape_q: -0.120468386  # vertical force shape factor of every limb
  fore_aft_kx: 0.3
  Fx_offset_N: -1.40968474  # plate offsets, lab axes
  Fz_offset_N: 0.169218832
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.080604, 0.165519], [0.321000, 0.567124], [0.722604, 0.968728]]
    RH: [[0.120198, 0.366322], [0.521802, 0.767926]]
    LF: [[-0.025063, 0.229093], [0.376541, 0.630697], [0.778146, 1.032302]]
    RF: [[-0.225865, 0.028291], [0.175739, 0.429895], [0.577344, 0.831499]]
