dog: dog1
speed_label: moderate
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 33.8
  V_mps: 1.10737248
  T_s: 0.674764069
  phase_pct: 16.9123251
  theta_hind_deg: 23.959776  # Eq. 2
  froude: 0.271744406
  duty_factor_hind: 0.638476678
  duty_factor_fore: 0.658476678
  H1_s: 0.471  # LH contact starting the analysed step
  H2_s: 0.808382034
  F1_s: 0.585118293
  ER: 0.690641726  # Eq. 8 over the noise-free stride
  Ep_amp_J: 4.40489728
  Ek_amp_J: 3.31552826
  Ep_amp_mod_J: 6.84216971  # stiff-limbed 4-bar model, default settings
  CR: 0.643786616  # Eq. 9
  CR_target: 0.643785807  # the compliance law
  shape_q: 0.483084644  # vertical force shape factor of every limb
  fore_aft_kx: 0.893488813
  Fx_offset_N: 1.83603497  # plate offsets, lab axes
  Fz_offset_N: 0.297088683
  mains_hum_N: 1.5
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.203764, 0.227057], [0.471000, 0.901821], [1.145764, 1.576585]]
    RH: [[0.133618, 0.564439], [0.808382, 1.239203]]
    LF: [[-0.089646, 0.354671], [0.585118, 1.029435], [1.259882, 1.704199]]
    RF: [[-0.427028, 0.017289], [0.247736, 0.692053], [0.922500, 1.366817]]
