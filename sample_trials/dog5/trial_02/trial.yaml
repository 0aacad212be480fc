dog: dog5
speed_label: moderate
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 13
  V_mps: 0.958613929
  T_s: 0.421114311
  phase_pct: 12.8554565
  theta_hind_deg: 16.2803506  # Eq. 2
  froude: 0.260205195
  duty_factor_hind: 0.641938442
  duty_factor_fore: 0.661938442
  H1_s: 0.332  # LH contact starting the analysed step
  H2_s: 0.542557155
  F1_s: 0.386136167
  ER: 0.00579153301  # Eq. 8 over the noise-free stride
  Ep_amp_J: 0.761454498
  Ek_amp_J: 0.211986944
  Ep_amp_mod_J: 1.25277343  # stiff-limbed 4-bar model, default settings
  CR: 0.607815015  # Eq. 9
  CR_target: 0.607813741  # the compliance law
  shape_q: -0.126960534  # vertical force shape factor of every limb
  fore_aft_kx: 0.3
  Fx_offset_N: -1.95100513  # plate offsets, lab axes
  Fz_offset_N: 0.258172608
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.089114, 0.181215], [0.332000, 0.602329], [0.753114, 1.023444]]
    RH: [[0.121443, 0.391772], [0.542557, 0.812887]]
    LF: [[-0.034978, 0.243774], [0.386136, 0.664888], [0.807250, 1.086002]]
    RF: [[-0.245535, 0.033216], [0.175579, 0.454331], [0.596693, 0.875445]]
