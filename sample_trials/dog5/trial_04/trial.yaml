dog: dog5
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 13
  V_mps: 1.04598983
  T_s: 0.448995023
  phase_pct: 17.5101547
  theta_hind_deg: 19.0347664  # Eq. 2
  froude: 0.309801427
  duty_factor_hind: 0.627059572
  duty_factor_fore: 0.647059572
  H1_s: 0.347  # LH contact starting the analysed step
  H2_s: 0.571497511
  F1_s: 0.425619723
  ER: 0.0228073092  # Eq. 8 over the noise-free stride
  Ep_amp_J: 0.819641247
  Ek_amp_J: 0.186904739
  Ep_amp_mod_J: 1.42863211  # stiff-limbed 4-bar model, default settings
  CR: 0.573724505  # Eq. 9
  CR_target: 0.573723331  # the compliance law
  shape_q: -0.211635118  # vertical force shape factor of every limb
  fore_aft_kx: 0.3
  Fx_offset_N: -1.04927365  # plate offsets, lab axes
  Fz_offset_N: 0.219641243
  mains_hum_N: 1.5
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.101995, 0.179552], [0.347000, 0.628547], [0.795995, 1.077542]]
    RH: [[0.122502, 0.404049], [0.571498, 0.853044]]
    LF: [[-0.023375, 0.267151], [0.425620, 0.716146], [0.874615, 1.165141]]
    RF: [[-0.247873, 0.042654], [0.201122, 0.491649], [0.650117, 0.940644]]
