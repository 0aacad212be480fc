dog: dog1
speed_label: very slow
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 33.8
  V_mps: 0.725104958
  T_s: 1.067239
  phase_pct: 15.7739458
  theta_hind_deg: 24.8709734  # Eq. 2
  froude: 0.116513141
  duty_factor_hind: 0.685046058
  duty_factor_fore: 0.705046058
  H1_s: 0.687  # LH contact starting the analysed step
  H2_s: 1.2206195
  F1_s: 0.8553457
  ER: 0.431066191  # Eq. 8 over the noise-free stride
  Ep_amp_J: 7.07403771
  Ek_amp_J: 2.16608991
  Ep_amp_mod_J: 7.74599976  # stiff-limbed 4-bar model, default settings
  CR: 0.913250443  # Eq. 9
  CR_target: 0.913248813  # the compliance law
  shape_q: 0.245262687  # vertical force shape factor of every limb
  fore_aft_kx: 0.583026282
  Fx_offset_N: -1.06882085  # plate offsets, lab axes
  Fz_offset_N: -0.167791931
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.380239, 0.350869], [0.687000, 1.418108], [1.754239, 2.485347]]
    RH: [[0.153381, 0.884488], [1.220619, 1.951727]]
    LF: [[-0.211893, 0.540559], [0.855346, 1.607798]]
    RF: [[-0.745513, 0.006940], [0.321726, 1.074179], [1.388965, 2.141418]]
