dog: dog5
speed_label: moderate
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 13
  V_mps: 1.0107861
  T_s: 0.441580473
  phase_pct: 16.7951474
  theta_hind_deg: 18.056862  # Eq. 2
  froude: 0.289299056
  duty_factor_hind: 0.633210283
  duty_factor_fore: 0.653210283
  H1_s: 0.343  # LH contact starting the analysed step
  H2_s: 0.563790237
  F1_s: 0.417164091
  ER: 0.021573362  # Eq. 8 over the noise-free stride
  Ep_amp_J: 0.847386616
  Ek_amp_J: 0.185756795
  Ep_amp_mod_J: 1.32283161  # stiff-limbed 4-bar model, default settings
  CR: 0.6405854  # Eq. 9
  CR_target: 0.640584005  # the compliance law
  shape_q: -0.213933329  # vertical force shape factor of every limb
  fore_aft_kx: 0.3
  Fx_offset_N: 1.18497332  # plate offsets, lab axes
  Fz_offset_N: -0.213504742
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.098580, 0.181033], [0.343000, 0.622613], [0.784580, 1.064194]]
    RH: [[0.122210, 0.401823], [0.563790, 0.843404]]
    LF: [[-0.024416, 0.264029], [0.417164, 0.705609], [0.858745, 1.147189]]
    RF: [[-0.245207, 0.043238], [0.196374, 0.484819], [0.637954, 0.926399]]
