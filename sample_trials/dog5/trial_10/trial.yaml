dog: dog5
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 13
  V_mps: 1.26269114
  T_s: 0.365208875
  phase_pct: 16.989237
  theta_hind_deg: 18.677457  # Eq. 2
  froude: 0.45146362
  duty_factor_hind: 0.584560914
  duty_factor_fore: 0.604560914
  H1_s: 0.301  # LH contact starting the analysed step
  H2_s: 0.483604437
  F1_s: 0.363046201
  ER: 0.0363665592  # Eq. 8 over the noise-free stride
  Ep_amp_J: 0.612752282
  Ek_amp_J: 0.179471497
  Ep_amp_mod_J: 1.40443261  # stiff-limbed 4-bar model, default settings
  CR: 0.436298814  # Eq. 9
  CR_target: 0.43629797  # the compliance law
  shape_q: -0.171955241  # vertical force shape factor of every limb
  fore_aft_kx: 0.3
  Fx_offset_N: 1.83650889  # plate offsets, lab axes
  Fz_offset_N: 0.272859951
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.064209, 0.149278], [0.301000, 0.514487], [0.666209, 0.879696]]
    RH: [[0.118396, 0.331882], [0.483604, 0.697091]]
    LF: [[-0.002163, 0.218628], [0.363046, 0.583837], [0.728255, 0.949046]]
    RF: [[-0.184767, 0.036024], [0.180442, 0.401233], [0.545651, 0.766442]]
