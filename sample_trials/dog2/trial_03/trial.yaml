dog: dog2
speed_label: moderate
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 25.3
  V_mps: 1.11237769
  T_s: 0.791646755
  phase_pct: 14.8230471
  theta_hind_deg: 25.5736949  # Eq. 2
  froude: 0.247323486
  duty_factor_hind: 0.645802954
  duty_factor_fore: 0.665802954
  H1_s: 0.535  # LH contact starting the analysed step
  H2_s: 0.930823377
  F1_s: 0.652346171
  ER: 0.736440617  # Eq. 8 over the noise-free stride
  Ep_amp_J: 5.70270242
  Ek_amp_J: 3.64354901
  Ep_amp_mod_J: 7.73582132  # stiff-limbed 4-bar model, default settings
  CR: 0.737181248  # Eq. 9
  CR_target: 0.737179923  # the compliance law
  shape_q: 0.490932047  # vertical force shape factor of every limb
  fore_aft_kx: 0.844646973
  Fx_offset_N: 1.92824487  # plate offsets, lab axes
  Fz_offset_N: 0.249804672
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.256647, 0.254601], [0.535000, 1.046248], [1.326647, 1.837895]]
    RH: [[0.139177, 0.650424], [0.930823, 1.442071]]
    LF: [[-0.139301, 0.387780], [0.652346, 1.179427], [1.443993, 1.971074]]
    RF: [[0.256523, 0.783604], [1.048170, 1.575250]]
