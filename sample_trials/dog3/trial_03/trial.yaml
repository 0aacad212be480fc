dog: dog3
speed_label: moderate
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 21.7
  V_mps: 0.950381966
  T_s: 0.810458037
  phase_pct: 11.4213455
  theta_hind_deg: 24.746941  # Eq. 2
  froude: 0.200156425
  duty_factor_hind: 0.659953073
  duty_factor_fore: 0.679953073
  H1_s: 0.546  # LH contact starting the analysed step
  H2_s: 0.951229018
  F1_s: 0.638565213
  ER: 0.7450286  # Eq. 8 over the noise-free stride
  Ep_amp_J: 4.32376997
  Ek_amp_J: 2.76974372
  Ep_amp_mod_J: 5.97269457  # stiff-limbed 4-bar model, default settings
  CR: 0.723922832  # Eq. 9
  CR_target: 0.723921447  # the compliance law
  shape_q: 0.334037406  # vertical force shape factor of every limb
  fore_aft_kx: 0.750312849
  Fx_offset_N: -1.77906679  # plate offsets, lab axes
  Fz_offset_N: 0.262156733
  mains_hum_N: 1.5
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.264458, 0.270406], [0.546000, 1.080864], [1.356458, 1.891322]]
    RH: [[0.140771, 0.675635], [0.951229, 1.486093]]
    LF: [[-0.171893, 0.379181], [0.638565, 1.189639], [1.449023, 2.000097]]
    RF: [[0.233336, 0.784410], [1.043794, 1.594868]]
