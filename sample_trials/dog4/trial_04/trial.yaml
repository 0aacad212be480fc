dog: dog4
speed_label: moderate
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 18.1
  V_mps: 1.00042579
  T_s: 0.628176416
  phase_pct: 7.27817912
  theta_hind_deg: 23.12743  # Eq. 2
  froude: 0.255059063
  duty_factor_hind: 0.643482281
  duty_factor_fore: 0.663482281
  H1_s: 0.445  # LH contact starting the analysed step
  H2_s: 0.759088208
  F1_s: 0.490719805
  ER: 0.93110023  # Eq. 8 over the noise-free stride
  Ep_amp_J: 2.78103203
  Ek_amp_J: 2.69229505
  Ep_amp_mod_J: 4.47679116  # stiff-limbed 4-bar model, default settings
  CR: 0.621211027  # Eq. 9
  CR_target: 0.621209772  # the compliance law
  shape_q: 0.37999872  # vertical force shape factor of every limb
  fore_aft_kx: 0.860118127
  Fx_offset_N: -1.79205649  # plate offsets, lab axes
  Fz_offset_N: -0.293980783
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.183176, 0.221044], [0.445000, 0.849220], [1.073176, 1.477397]]
    RH: [[0.130912, 0.535132], [0.759088, 1.163309]]
    LF: [[-0.137457, 0.279327], [0.490720, 0.907504], [1.118896, 1.535680]]
    RF: [[0.176632, 0.593416], [0.804808, 1.221592]]
