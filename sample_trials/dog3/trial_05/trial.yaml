dog: dog3
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 21.7
  V_mps: 1.19360296
  T_s: 0.597262914
  phase_pct: 8.16681694
  theta_hind_deg: 22.7954772  # Eq. 2
  froude: 0.315713341
  duty_factor_hind: 0.625285998
  duty_factor_fore: 0.645285998
  H1_s: 0.428  # LH contact starting the analysed step
  H2_s: 0.726631457
  F1_s: 0.476777369
  ER: 0.834622878  # Eq. 8 over the noise-free stride
  Ep_amp_J: 3.13461319
  Ek_amp_J: 4.26178307
  Ep_amp_mod_J: 5.7256764  # stiff-limbed 4-bar model, default settings
  CR: 0.547466007  # Eq. 9
  CR_target: 0.54746486  # the compliance law
  shape_q: 0.438838378  # vertical force shape factor of every limb
  fore_aft_kx: 0.981426681
  Fx_offset_N: -1.61797277  # plate offsets, lab axes
  Fz_offset_N: -0.288286363
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.169263, 0.204197], [0.428000, 0.801460], [1.025263, 1.398723]]
    RH: [[0.129369, 0.502829], [0.726631, 1.100092]]
    LF: [[-0.120486, 0.264920], [0.476777, 0.862183], [1.074040, 1.459446]]
    RF: [[0.178146, 0.563551], [0.775409, 1.160814]]
