dog: dog3
speed_label: very slow
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 21.7
  V_mps: 0.604787295
  T_s: 1.08352754
  phase_pct: 13.3180333
  theta_hind_deg: 20.8635315  # Eq. 2
  froude: 0.0810547517
  duty_factor_hind: 0.695683574
  duty_factor_fore: 0.715683574
  H1_s: 0.696  # LH contact starting the analysed step
  H2_s: 1.23776377
  F1_s: 0.840304558
  ER: 0.439565627  # Eq. 8 over the noise-free stride
  Ep_amp_J: 3.43733239
  Ek_amp_J: 1.06803709
  Ep_amp_mod_J: 3.94449508  # stiff-limbed 4-bar model, default settings
  CR: 0.871425193  # Eq. 9
  CR_target: 0.871424218  # the compliance law
  shape_q: 0.157013163  # vertical force shape factor of every limb
  fore_aft_kx: 0.512109503
  Fx_offset_N: 1.44500493  # plate offsets, lab axes
  Fz_offset_N: -0.160173576
  mains_hum_N: 1.5
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.387528, 0.366265], [0.696000, 1.449792], [1.779528, 2.533320]]
    RH: [[0.154236, 0.908029], [1.237764, 1.991556]]
    LF: [[-0.243223, 0.532240], [0.840305, 1.615767], [1.923832, 2.699295]]
    RF: [[0.298541, 1.074004], [1.382068, 2.157531]]
