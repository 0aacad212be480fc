# Dog 1 of the paper's Table 1.
id: dog1
breed: Labrador
sex: male
mass_kg: 33.8
hindlimb_m: 0.46      # floor to hip, standing
back_m: 0.59          # hip to shoulder
forelimb_m: 0.48      # floor to shoulder, standing
trials: ../../sample_trials/dog1/*     # glob, relative to this file
markers: {trunk: trunk, LH: LH, RH: RH, LF: LF, RF: RF}   # role -> marker name
exclude_from_fig4: false
