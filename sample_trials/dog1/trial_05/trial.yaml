dog: dog1
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 33.8
  V_mps: 1.23018617
  T_s: 0.629986039
  phase_pct: 16.3225867
  theta_hind_deg: 24.9101008  # Eq. 2
  froude: 0.335362764
  duty_factor_hind: 0.619391171
  duty_factor_fore: 0.639391171
  H1_s: 0.446  # LH contact starting the analysed step
  H2_s: 0.760993019
  F1_s: 0.548830017
  ER: 0.644653252  # Eq. 8 over the noise-free stride
  Ep_amp_J: 4.21040147
  Ek_amp_J: 4.88609401
  Ep_amp_mod_J: 7.58999729  # stiff-limbed 4-bar model, default settings
  CR: 0.5547303  # Eq. 9
  CR_target: 0.554729464  # the compliance law
  shape_q: 0.543336816  # vertical force shape factor of every limb
  fore_aft_kx: 1.02072553
  Fx_offset_N: -1.32969313  # plate offsets, lab axes
  Fz_offset_N: 0.226335514
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.183986, 0.206222], [0.446000, 0.836208], [1.075986, 1.466194]]
    RH: [[0.131007, 0.521215], [0.760993, 1.151201]]
    LF: [[-0.081156, 0.321651], [0.548830, 0.951638], [1.178816, 1.581624]]
    RF: [[-0.396149, 0.006658], [0.233837, 0.636645], [0.863823, 1.266631]]
