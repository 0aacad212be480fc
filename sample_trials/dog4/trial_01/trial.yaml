dog: dog4
speed_label: slow
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 18.1
  V_mps: 0.715186515
  T_s: 0.940877477
  phase_pct: 9.20310793
  theta_hind_deg: 24.8702194  # Eq. 2
  froude: 0.13034958
  duty_factor_hind: 0.680895126
  duty_factor_fore: 0.700895126
  H1_s: 0.617  # LH contact starting the analysed step
  H2_s: 1.08743874
  F1_s: 0.70358997
  ER: 0.58624235  # Eq. 8 over the noise-free stride
  Ep_amp_J: 4.04183417
  Ek_amp_J: 1.72089423
  Ep_amp_mod_J: 4.82549262  # stiff-limbed 4-bar model, default settings
  CR: 0.837600322  # Eq. 9
  CR_target: 0.837598937  # the compliance law
  shape_q: 0.237677001  # vertical force shape factor of every limb
  fore_aft_kx: 0.610699159
  Fx_offset_N: 1.16974257  # plate offsets, lab axes
  Fz_offset_N: 0.256573108
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.323877, 0.316761], [0.617000, 1.257639], [1.557877, 2.198516]]
    RH: [[0.146561, 0.787200], [1.087439, 1.728078]]
    LF: [[-0.237288, 0.422169], [0.703590, 1.363046], [1.644467, 2.303924]]
    RF: [[0.233151, 0.892608], [1.174029, 1.833485]]
