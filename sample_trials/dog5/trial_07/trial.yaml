dog: dog5
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 13
  V_mps: 1.16600417
  T_s: 0.402064585
  phase_pct: 14.8145777
  theta_hind_deg: 18.9996145  # Eq. 2
  froude: 0.384971606
  duty_factor_hind: 0.604508518
  duty_factor_fore: 0.624508518
  H1_s: 0.321  # LH contact starting the analysed step
  H2_s: 0.522032292
  F1_s: 0.38056417
  ER: 0.023537041  # Eq. 8 over the noise-free stride
  Ep_amp_J: 0.864076786
  Ek_amp_J: 0.246953924
  Ep_amp_mod_J: 1.58237633  # stiff-limbed 4-bar model, default settings
  CR: 0.546062761  # Eq. 9
  CR_target: 0.546061668  # the compliance law
  shape_q: -0.177401332  # vertical force shape factor of every limb
  fore_aft_kx: 0.3
  Fx_offset_N: 1.12911635  # plate offsets, lab axes
  Fz_offset_N: 0.282444778
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.081065, 0.161987], [0.321000, 0.564051], [0.723065, 0.966116]]
    RH: [[0.119968, 0.363019], [0.522032, 0.765084]]
    LF: [[-0.021500, 0.229592], [0.380564, 0.631657], [0.782629, 1.033722]]
    RF: [[-0.222533, 0.028560], [0.179532, 0.430625], [0.581596, 0.832689]]
