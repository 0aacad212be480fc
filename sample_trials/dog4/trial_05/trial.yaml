dog: dog4
speed_label: brisk
notes: synthetic trial (made by quadwalk simulate from simulate.yaml, seed 20070101); docs/stages/simulate.md
truth:  # what the generator put in; the noise-free values
  direction: +x
  mass_kg: 18.1
  V_mps: 1.09899191
  T_s: 0.636063319
  phase_pct: 10.0200397
  theta_hind_deg: 25.9057956  # Eq. 2
  froude: 0.307793891
  duty_factor_hind: 0.627661833
  duty_factor_fore: 0.647661833
  H1_s: 0.45  # LH contact starting the analysed step
  H2_s: 0.76803166
  F1_s: 0.513733797
  ER: 0.891688341  # Eq. 8 over the noise-free stride
  Ep_amp_J: 2.98861491
  Ek_amp_J: 3.53981546
  Ep_amp_mod_J: 5.07820629  # stiff-limbed 4-bar model, default settings
  CR: 0.588517822  # Eq. 9
  CR_target: 0.588516929  # the compliance law
  shape_q: 0.462914827  # vertical force shape factor of every limb
  fore_aft_kx: 0.965587782
  Fx_offset_N: 1.76065712  # plate offsets, lab axes
  Fz_offset_N: 0.201237967
  mains_hum_N: 0
  marker_gaps: 2
  contacts:  # [on_s, off_s] of every stance overlapping the record
    LH: [[-0.186063, 0.213169], [0.450000, 0.849233], [1.086063, 1.485296]]
    RH: [[0.131968, 0.531201], [0.768032, 1.167264]]
    LF: [[-0.122330, 0.289624], [0.513734, 0.925688], [1.149797, 1.561751]]
    RF: [[0.195702, 0.607656], [0.831765, 1.243719]]
