dog: dog2
speed_label: slow
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 25.3
  V_mps: 0.819619452
  T_s: 1.06396734
  phase_pct: 11.1884955
  theta_hind_deg: 25.3074028  # Eq. 2
  froude: 0.134271961
  duty_factor_hind: 0.679718412
  duty_factor_fore: 0.699718412
  H1_s: 0.685  # LH contact starting the analysed step
  H2_s: 1.21698367
  F1_s: 0.804041938
  ER: 0.569484922  # Eq. 8 over the noise-free stride
  Ep_amp_J: 7.26525543
  Ek_amp_J: 3.03841914
  Ep_amp_mod_J: 8.67672943  # stiff-limbed 4-bar model, default settings
  CR: 0.837326493  # Eq. 9
  CR_target: 0.837325168  # the compliance law
  shape_q: 0.259459233  # vertical force shape factor of every limb
  fore_aft_kx: 0.618543921
  Fx_offset_N: -1.45149741  # plate offsets, lab axes
  Fz_offset_N: -0.269744001
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.378967, 0.344231], [0.685000, 1.408198], [1.748967, 2.472166]]
    RH: [[0.153016, 0.876215], [1.216984, 1.940182]]
    LF: [[-0.259925, 0.484552], [0.804042, 1.548519], [1.868009, 2.612487]]
    RF: [[0.272058, 1.016536], [1.336026, 2.080503]]
