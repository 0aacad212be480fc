dog: dog5
speed_label: moderate
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 13
  V_mps: 0.930010636
  T_s: 0.460282723
  phase_pct: 16.0607985
  theta_hind_deg: 17.293666  # Eq. 2
  froude: 0.244908762
  duty_factor_hind: 0.646527371
  duty_factor_fore: 0.666527371
  H1_s: 0.353  # LH contact starting the analysed step
  H2_s: 0.583141362
  F1_s: 0.426925081
  ER: 0.0137791076  # Eq. 8 over the noise-free stride
  Ep_amp_J: 0.736719464
  Ek_amp_J: 0.180167351
  Ep_amp_mod_J: 1.24927521  # stiff-limbed 4-bar model, default settings
  CR: 0.58971751  # Eq. 9
  CR_target: 0.589716333  # the compliance law
  shape_q: -0.148617026  # vertical force shape factor of every limb
  fore_aft_kx: 0.3
  Fx_offset_N: -1.70637932  # plate offsets, lab axes
  Fz_offset_N: -0.152501453
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.107283, 0.190303], [0.353000, 0.650585], [0.813283, 1.110868]]
    RH: [[0.122859, 0.420444], [0.583141, 0.880727]]
    LF: [[-0.033358, 0.273433], [0.426925, 0.733716], [0.887208, 1.193999]]
    RF: [[-0.263499, 0.043292], [0.196784, 0.503575], [0.657066, 0.963857]]
