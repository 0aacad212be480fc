dog: dog1
speed_label: slow
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 33.8
  V_mps: 0.884211558
  T_s: 0.835475375
  phase_pct: 16.6759462
  theta_hind_deg: 23.6712017  # Eq. 2
  froude: 0.173254904
  duty_factor_hind: 0.668023529
  duty_factor_fore: 0.688023529
  H1_s: 0.56  # LH contact starting the analysed step
  H2_s: 0.977737687
  F1_s: 0.699323424
  ER: 0.513285827  # Eq. 8 over the noise-free stride
  Ep_amp_J: 5.78994998
  Ek_amp_J: 2.18339529
  Ep_amp_mod_J: 6.74712202  # stiff-limbed 4-bar model, default settings
  CR: 0.858136248  # Eq. 9
  CR_target: 0.858133875  # the compliance law
  shape_q: 0.364870112  # vertical force shape factor of every limb
  fore_aft_kx: 0.696509807
  Fx_offset_N: -1.53542224  # plate offsets, lab axes
  Fz_offset_N: 0.197624415
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.275475, 0.282642], [0.560000, 1.118117], [1.395475, 1.953593]]
    RH: [[0.142262, 0.700380], [0.977738, 1.535855]]
    LF: [[-0.136152, 0.438675], [0.699323, 1.274150], [1.534799, 2.109626]]
    RF: [[-0.553890, 0.020937], [0.281586, 0.856412], [1.117061, 1.691888]]
