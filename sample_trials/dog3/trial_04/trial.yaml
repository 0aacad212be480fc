dog: dog3
speed_label: moderate
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 21.7
  V_mps: 1.10953499
  T_s: 0.636401126
  phase_pct: 12.0133083
  theta_hind_deg: 22.5664747  # Eq. 2
  froude: 0.272806783
  duty_factor_hind: 0.638157965
  duty_factor_fore: 0.658157965
  H1_s: 0.45  # LH contact starting the analysed step
  H2_s: 0.768200563
  F1_s: 0.526452829
  ER: 0.856184019  # Eq. 8 over the noise-free stride
  Ep_amp_J: 3.30311212
  Ek_amp_J: 2.88183714
  Ep_amp_mod_J: 4.85770795  # stiff-limbed 4-bar model, default settings
  CR: 0.679973384  # Eq. 9
  CR_target: 0.679972336  # the compliance law
  shape_q: 0.449238085  # vertical force shape factor of every limb
  fore_aft_kx: 0.895613566
  Fx_offset_N: 1.39116264  # plate offsets, lab axes
  Fz_offset_N: 0.20748782
  mains_hum_N: 1.5
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.186401, 0.219723], [0.450000, 0.856124], [1.086401, 1.492526]]
    RH: [[0.131799, 0.537924], [0.768201, 1.174325]]
    LF: [[-0.109948, 0.308904], [0.526453, 0.945305], [1.162854, 1.581706]]
    RF: [[0.208252, 0.627105], [0.844653, 1.263506]]
