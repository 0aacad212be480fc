dog: dog4
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 18.1
  V_mps: 1.14695005
  T_s: 0.643511427
  phase_pct: 10.119228
  theta_hind_deg: 27.4708429  # Eq. 2
  froude: 0.335243226
  duty_factor_hind: 0.619427032
  duty_factor_fore: 0.639427032
  H1_s: 0.454  # LH contact starting the analysed step
  H2_s: 0.775755713
  F1_s: 0.519118388
  ER: 0.880119492  # Eq. 8 over the noise-free stride
  Ep_amp_J: 3.50375397
  Ek_amp_J: 4.30771728
  Ep_amp_mod_J: 5.68405909  # stiff-limbed 4-bar model, default settings
  CR: 0.616417583  # Eq. 9
  CR_target: 0.616416235  # the compliance law
  shape_q: 0.535649234  # vertical force shape factor of every limb
  fore_aft_kx: 1.02048645
  Fx_offset_N: 1.11308605  # plate offsets, lab axes
  Fz_offset_N: -0.266722718
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.189511, 0.209097], [0.454000, 0.852608], [1.097511, 1.496120]]
    RH: [[0.132244, 0.530853], [0.775756, 1.174364]]
    LF: [[-0.124393, 0.287086], [0.519118, 0.930597], [1.162630, 1.574108]]
    RF: [[0.197363, 0.608841], [0.840874, 1.252353]]
