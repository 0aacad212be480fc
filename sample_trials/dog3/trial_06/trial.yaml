dog: dog3
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 21.7
  V_mps: 1.31105516
  T_s: 0.589898934
  phase_pct: 12.0548181
  theta_hind_deg: 24.8548346  # Eq. 2
  froude: 0.380903609
  duty_factor_hind: 0.605728917
  duty_factor_fore: 0.625728917
  H1_s: 0.424  # LH contact starting the analysed step
  H2_s: 0.718949467
  F1_s: 0.495111243
  ER: 0.757700128  # Eq. 8 over the noise-free stride
  Ep_amp_J: 2.99277247
  Ek_amp_J: 4.85008558
  Ep_amp_mod_J: 5.87966281  # stiff-limbed 4-bar model, default settings
  CR: 0.509004098  # Eq. 9
  CR_target: 0.509002753  # the compliance law
  shape_q: 0.544234166  # vertical force shape factor of every limb
  fore_aft_kx: 1.11180722
  Fx_offset_N: -1.11291412  # plate offsets, lab axes
  Fz_offset_N: 0.268880498
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.165899, 0.191420], [0.424000, 0.781319], [1.013899, 1.371218]]
    RH: [[0.129051, 0.486369], [0.718949, 1.076268]]
    LF: [[-0.094788, 0.274329], [0.495111, 0.864228], [1.085010, 1.454127]]
    RF: [[0.200162, 0.569279], [0.790061, 1.159178]]
