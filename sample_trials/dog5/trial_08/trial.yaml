dog: dog5
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 13
  V_mps: 1.19553762
  T_s: 0.388610957
  phase_pct: 16.5732507
  theta_hind_deg: 18.8225477  # Eq. 2
  froude: 0.404720295
  duty_factor_hind: 0.598583911
  duty_factor_fore: 0.618583911
  H1_s: 0.314  # LH contact starting the analysed step
  H2_s: 0.508305478
  F1_s: 0.378405468
  ER: 0.0291165527  # Eq. 8 over the noise-free stride
  Ep_amp_J: 0.697493422
  Ek_amp_J: 0.196048312
  Ep_amp_mod_J: 1.45010793  # stiff-limbed 4-bar model, default settings
  CR: 0.480994143  # Eq. 9
  CR_target: 0.48099309  # the compliance law
  shape_q: -0.178187477  # vertical force shape factor of every limb
  fore_aft_kx: 0.3
  Fx_offset_N: -1.62859655  # plate offsets, lab axes
  Fz_offset_N: -0.189565596
  mains_hum_N: 1.5
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.074611, 0.158005], [0.314000, 0.546616], [0.702611, 0.935227]]
    RH: [[0.119695, 0.352311], [0.508305, 0.740922]]
    LF: [[-0.010205, 0.230183], [0.378405, 0.618794], [0.767016, 1.007405]]
    RF: [[-0.204511, 0.035878], [0.184100, 0.424488], [0.572711, 0.813099]]
