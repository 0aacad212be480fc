dog: dog1
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 33.8
  V_mps: 1.31966768
  T_s: 0.690134278
  phase_pct: 15.3846633
  theta_hind_deg: 29.6678834  # Eq. 2
  froude: 0.385924478
  duty_factor_hind: 0.604222657
  duty_factor_fore: 0.624222657
  H1_s: 0.48  # LH contact starting the analysed step
  H2_s: 0.825067139
  F1_s: 0.586174835
  ER: 0.58043728  # Eq. 8 over the noise-free stride
  Ep_amp_J: 4.67949518
  Ek_amp_J: 8.48797738
  Ep_amp_mod_J: 11.2113255  # stiff-limbed 4-bar model, default settings
  CR: 0.417390001  # Eq. 9
  CR_target: 0.417389317  # the compliance law
  shape_q: 0.517579016  # vertical force shape factor of every limb
  fore_aft_kx: 1.12184896
  Fx_offset_N: -1.11554475  # plate offsets, lab axes
  Fz_offset_N: 0.254191099
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.210134, 0.206860], [0.480000, 0.896995], [1.170134, 1.587129]]
    RH: [[0.134933, 0.551928], [0.825067, 1.242062]]
    LF: [[-0.103959, 0.326838], [0.586175, 1.016972], [1.276309, 1.707107]]
    RF: [[0.241108, 0.671905], [0.931242, 1.362039]]
