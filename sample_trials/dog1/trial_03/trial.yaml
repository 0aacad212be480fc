dog: dog1
speed_label: moderate
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 33.8
  V_mps: 0.991997806
  T_s: 0.775667818
  phase_pct: 17.930533
  theta_hind_deg: 24.7200647  # Eq. 2
  froude: 0.218069327
  duty_factor_hind: 0.654579202
  duty_factor_fore: 0.674579202
  H1_s: 0.527  # LH contact starting the analysed step
  H2_s: 0.914833909
  F1_s: 0.666081374
  ER: 0.575049403  # Eq. 8 over the noise-free stride
  Ep_amp_J: 5.26612446
  Ek_amp_J: 2.51453233
  Ep_amp_mod_J: 6.96400394  # stiff-limbed 4-bar model, default settings
  CR: 0.756192057  # Eq. 9
  CR_target: 0.756190522  # the compliance law
  shape_q: 0.449568318  # vertical force shape factor of every limb
  fore_aft_kx: 0.786138655
  Fx_offset_N: -1.02565334  # plate offsets, lab axes
  Fz_offset_N: 0.232672877
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.248668, 0.259068], [0.527000, 1.034736], [1.302668, 1.810404]]
    RH: [[0.139166, 0.646902], [0.914834, 1.422570]]
    LF: [[-0.109586, 0.413663], [0.666081, 1.189331], [1.441749, 1.964999]]
    RF: [[-0.497420, 0.025829], [0.278247, 0.801497], [1.053915, 1.577165]]
