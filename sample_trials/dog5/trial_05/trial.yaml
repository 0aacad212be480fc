dog: dog5
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 13
  V_mps: 1.08675621
  T_s: 0.402003977
  phase_pct: 15.9250219
  theta_hind_deg: 17.6612752  # Eq. 2
  froude: 0.334420395
  duty_factor_hind: 0.619673882
  duty_factor_fore: 0.639673882
  H1_s: 0.321  # LH contact starting the analysed step
  H2_s: 0.522001989
  F1_s: 0.385019221
  ER: 0.0208723396  # Eq. 8 over the noise-free stride
  Ep_amp_J: 0.654768135
  Ek_amp_J: 0.187649869
  Ep_amp_mod_J: 1.30986087  # stiff-limbed 4-bar model, default settings
  CR: 0.499876094  # Eq. 9
  CR_target: 0.499875247  # the compliance law
  shape_q: -0.14760347  # vertical force shape factor of every limb
  fore_aft_kx: 0.3
  Fx_offset_N: 1.70084098  # plate offsets, lab axes
  Fz_offset_N: -0.260264486
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.081004, 0.168107], [0.321000, 0.570111], [0.723004, 0.972115]]
    RH: [[0.119998, 0.369109], [0.522002, 0.771113]]
    LF: [[-0.016985, 0.240167], [0.385019, 0.642171], [0.787023, 1.044175]]
    RF: [[-0.217987, 0.039165], [0.184017, 0.441169], [0.586021, 0.843173]]
