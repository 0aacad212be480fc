dog: dog4
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 18.1
  V_mps: 1.21950713
  T_s: 0.580583041
  phase_pct: 10.9950048
  theta_hind_deg: 26.2645046  # Eq. 2
  froude: 0.379000416
  duty_factor_hind: 0.606299875
  duty_factor_fore: 0.626299875
  H1_s: 0.419  # LH contact starting the analysed step
  H2_s: 0.709291521
  F1_s: 0.482835133
  ER: 0.679428232  # Eq. 8 over the noise-free stride
  Ep_amp_J: 2.18631001
  Ek_amp_J: 4.19503515
  Ep_amp_mod_J: 5.0334112  # stiff-limbed 4-bar model, default settings
  CR: 0.434359507  # Eq. 9
  CR_target: 0.434358516  # the compliance law
  shape_q: 0.484533963  # vertical force shape factor of every limb
  fore_aft_kx: 1.10800083
  Fx_offset_N: -1.40415138  # plate offsets, lab axes
  Fz_offset_N: 0.269122114
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.161583, 0.190424], [0.419000, 0.771007], [0.999583, 1.351590]]
    RH: [[0.128708, 0.480716], [0.709292, 1.061299]]
    LF: [[-0.097748, 0.265871], [0.482835, 0.846454], [1.063418, 1.427037]]
    RF: [[0.192544, 0.556163], [0.773127, 1.136746]]
