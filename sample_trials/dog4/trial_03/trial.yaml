dog: dog4
speed_label: moderate
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 18.1
  V_mps: 0.889537315
  T_s: 0.730224787
  phase_pct: 7.63507867
  theta_hind_deg: 23.9523262  # Eq. 2
  froude: 0.201650519
  duty_factor_hind: 0.659504844
  duty_factor_fore: 0.679504844
  H1_s: 0.502  # LH contact starting the analysed step
  H2_s: 0.867112394
  F1_s: 0.557753237
  ER: 0.794891794  # Eq. 8 over the noise-free stride
  Ep_amp_J: 3.38806379
  Ek_amp_J: 2.30361309
  Ep_amp_mod_J: 4.73847787  # stiff-limbed 4-bar model, default settings
  CR: 0.715010998  # Eq. 9
  CR_target: 0.715009668  # the compliance law
  shape_q: 0.327391825  # vertical force shape factor of every limb
  fore_aft_kx: 0.753301037
  Fx_offset_N: -1.93703338  # plate offsets, lab axes
  Fz_offset_N: -0.174745548
  mains_hum_N: 1.5
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.228225, 0.253362], [0.502000, 0.983587], [1.232225, 1.713812]]
    RH: [[0.136888, 0.618474], [0.867112, 1.348699]]
    LF: [[-0.172472, 0.323720], [0.557753, 1.053945], [1.287978, 1.784169]]
    RF: [[0.192641, 0.688832], [0.922866, 1.419057]]
