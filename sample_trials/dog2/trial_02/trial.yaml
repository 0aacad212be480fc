dog: dog2
speed_label: slow
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 25.3
  V_mps: 0.997336355
  T_s: 0.930909943
  phase_pct: 12.3410275
  theta_hind_deg: 27.0721991  # Eq. 2
  froude: 0.198812697
  duty_factor_hind: 0.660356191
  duty_factor_fore: 0.680356191
  H1_s: 0.612  # LH contact starting the analysed step
  H2_s: 1.07745497
  F1_s: 0.726883852
  ER: 0.696763847  # Eq. 8 over the noise-free stride
  Ep_amp_J: 7.37859335
  Ek_amp_J: 4.18287087
  Ep_amp_mod_J: 9.51485371  # stiff-limbed 4-bar model, default settings
  CR: 0.775481534  # Eq. 9
  CR_target: 0.775480572  # the compliance law
  shape_q: 0.37821099  # vertical force shape factor of every limb
  fore_aft_kx: 0.747625394
  Fx_offset_N: 1.02978237  # plate offsets, lab axes
  Fz_offset_N: -0.155323225
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.318910, 0.295822], [0.612000, 1.226732], [1.542910, 2.157642]]
    RH: [[0.146545, 0.761277], [1.077455, 1.692187]]
    LF: [[-0.204026, 0.429324], [0.726884, 1.360234], [1.657794, 2.291144]]
    RF: [[0.261429, 0.894779], [1.192339, 1.825689]]
