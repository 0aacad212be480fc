dog: dog4
speed_label: slow
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 18.1
  V_mps: 0.820136813
  T_s: 0.791142992
  phase_pct: 9.4787471
  theta_hind_deg: 23.9242457  # Eq. 2
  froude: 0.171412944
  duty_factor_hind: 0.668576117
  duty_factor_fore: 0.688576117
  H1_s: 0.535  # LH contact starting the analysed step
  H2_s: 0.930571496
  F1_s: 0.609990443
  ER: 0.703240095  # Eq. 8 over the noise-free stride
  Ep_amp_J: 3.32307859
  Ek_amp_J: 1.88440837
  Ep_amp_mod_J: 4.42332148  # stiff-limbed 4-bar model, default settings
  CR: 0.751263186  # Eq. 9
  CR_target: 0.751262068  # the compliance law
  shape_q: 0.288722896  # vertical force shape factor of every limb
  fore_aft_kx: 0.692825888
  Fx_offset_N: 1.50124882  # plate offsets, lab axes
  Fz_offset_N: -0.255677477
  mains_hum_N: 1.5
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.256143, 0.272796], [0.535000, 1.063939], [1.326143, 1.855082]]
    RH: [[0.139429, 0.668368], [0.930571, 1.459511]]
    LF: [[-0.181153, 0.363610], [0.609990, 1.154753], [1.401133, 1.945896]]
    RF: [[0.214419, 0.759181], [1.005562, 1.550324]]
