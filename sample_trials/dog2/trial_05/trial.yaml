dog: dog2
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 25.3
  V_mps: 1.40025758
  T_s: 0.6841239
  phase_pct: 11.8009546
  theta_hind_deg: 28.0072429  # Eq. 2
  froude: 0.391901279
  duty_factor_hind: 0.602429616
  duty_factor_fore: 0.622429616
  H1_s: 0.476  # LH contact starting the analysed step
  H2_s: 0.81806195
  F1_s: 0.556733151
  ER: 0.657558336  # Eq. 8 over the noise-free stride
  Ep_amp_J: 4.32350664
  Ek_amp_J: 8.77123079
  Ep_amp_mod_J: 10.383927  # stiff-limbed 4-bar model, default settings
  CR: 0.416365278  # Eq. 9
  CR_target: 0.416364322  # the compliance law
  shape_q: 0.51595415  # vertical force shape factor of every limb
  fore_aft_kx: 1.13380256
  Fx_offset_N: 1.94809599  # plate offsets, lab axes
  Fz_offset_N: -0.267445755
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.208124, 0.204013], [0.476000, 0.888136], [1.160124, 1.572260]]
    RH: [[0.133938, 0.546075], [0.818062, 1.230198]]
    LF: [[-0.127391, 0.298428], [0.556733, 0.982552], [1.240857, 1.666676]]
    RF: [[0.214671, 0.640490], [0.898795, 1.324614]]
