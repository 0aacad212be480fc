dog: dog2
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: -x
  mass_kg: 25.3
  V_mps: 1.29547663
  T_s: 0.728081967
  phase_pct: 14.3464754
  theta_hind_deg: 27.5394603  # Eq. 2
  froude: 0.335443966
  duty_factor_hind: 0.61936681
  duty_factor_fore: 0.63936681
  H1_s: 0.5  # LH contact starting the analysed step
  H2_s: 0.864040983
  F1_s: 0.6044541
  ER: 0.760667429  # Eq. 8 over the noise-free stride
  Ep_amp_J: 5.22511322
  Ek_amp_J: 6.13345599
  Ep_amp_mod_J: 9.13732141  # stiff-limbed 4-bar model, default settings
  CR: 0.571842993  # Eq. 9
  CR_target: 0.571841963  # the compliance law
  shape_q: 0.568720943  # vertical force shape factor of every limb
  fore_aft_kx: 1.02088793
  Fx_offset_N: -1.04531718  # plate offsets, lab axes
  Fz_offset_N: -0.175568847
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.228082, 0.222868], [0.500000, 0.950950], [1.228082, 1.679032]]
    RH: [[0.135959, 0.586909], [0.864041, 1.314991]]
    LF: [[-0.123628, 0.341884], [0.604454, 1.069966], [1.332536, 1.798048]]
    RF: [[0.240413, 0.705925], [0.968495, 1.434007]]
