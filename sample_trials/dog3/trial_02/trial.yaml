dog: dog3
speed_label: slow
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 21.7
  V_mps: 0.782303838
  T_s: 0.978086251
  phase_pct: 12.6256779
  theta_hind_deg: 24.572741  # Eq. 2
  froude: 0.135620107
  duty_factor_hind: 0.679313968
  duty_factor_fore: 0.699313968
  H1_s: 0.638  # LH contact starting the analysed step
  H2_s: 1.12704313
  F1_s: 0.76149002
  ER: 0.558334659  # Eq. 8 over the noise-free stride
  Ep_amp_J: 4.64620653
  Ek_amp_J: 1.95110058
  Ep_amp_mod_J: 5.62104483  # stiff-limbed 4-bar model, default settings
  CR: 0.826573469  # Eq. 9
  CR_target: 0.826571882  # the compliance law
  shape_q: 0.251055165  # vertical force shape factor of every limb
  fore_aft_kx: 0.621240214
  Fx_offset_N: 1.73625777  # plate offsets, lab axes
  Fz_offset_N: -0.178971797
  mains_hum_N: 1.5
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.340086, 0.324341], [0.638000, 1.302428], [1.616086, 2.280514]]
    RH: [[0.148957, 0.813385], [1.127043, 1.791471]]
    LF: [[-0.216596, 0.467393], [0.761490, 1.445479], [1.739576, 2.423566]]
    RF: [[0.272447, 0.956436], [1.250533, 1.934523]]
