dog: dog5
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 13
  V_mps: 1.22307985
  T_s: 0.381751667
  phase_pct: 16.646461
  theta_hind_deg: 18.9198386  # Eq. 2
  froude: 0.423582603
  duty_factor_hind: 0.592925219
  duty_factor_fore: 0.612925219
  H1_s: 0.31  # LH contact starting the analysed step
  H2_s: 0.500875834
  F1_s: 0.373548142
  ER: 0.0313605818  # Eq. 8 over the noise-free stride
  Ep_amp_J: 0.649630951
  Ek_amp_J: 0.195492446
  Ep_amp_mod_J: 1.46089846  # stiff-limbed 4-bar model, default settings
  CR: 0.444679058  # Eq. 9
  CR_target: 0.444678307  # the compliance law
  shape_q: -0.160995071  # vertical force shape factor of every limb
  fore_aft_kx: 0.3
  Fx_offset_N: 1.52153024  # plate offsets, lab axes
  Fz_offset_N: 0.236589756
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.071752, 0.154599], [0.310000, 0.536350], [0.691752, 0.918102]]
    RH: [[0.119124, 0.345474], [0.500876, 0.727226]]
    LF: [[-0.008204, 0.225782], [0.373548, 0.607533], [0.755300, 0.989285]]
    RF: [[-0.199079, 0.034906], [0.182672, 0.416658], [0.564424, 0.798409]]
