dog: dog4
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 18.1
  V_mps: 1.28339945
  T_s: 0.579217456
  phase_pct: 12.0706147
  theta_hind_deg: 27.6846356  # Eq. 2
  froude: 0.419753861
  duty_factor_hind: 0.594073842
  duty_factor_fore: 0.614073842
  H1_s: 0.419  # LH contact starting the analysed step
  H2_s: 0.708608728
  F1_s: 0.488915107
  ER: 0.590062534  # Eq. 8 over the noise-free stride
  Ep_amp_J: 2.063059
  Ek_amp_J: 4.88395108
  Ep_amp_mod_J: 5.36694909  # stiff-limbed 4-bar model, default settings
  CR: 0.384400703  # Eq. 9
  CR_target: 0.384399933  # the compliance law
  shape_q: 0.518296817  # vertical force shape factor of every limb
  fore_aft_kx: 1.18950772
  Fx_offset_N: 1.3339559  # plate offsets, lab axes
  Fz_offset_N: 0.243612541
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.160217, 0.183880], [0.419000, 0.763098], [0.998217, 1.342315]]
    RH: [[0.129391, 0.473489], [0.708609, 1.052707]]
    LF: [[-0.090302, 0.265380], [0.488915, 0.844597], [1.068133, 1.423815]]
    RF: [[0.199306, 0.554989], [0.778524, 1.134206]]
