# Dog 2 of the paper's Table 1.
id: dog2
breed: Australian shepherd
sex: male
mass_kg: 25.3
hindlimb_m: 0.51      # floor to hip, standing
back_m: 0.63          # hip to shoulder
forelimb_m: 0.48      # floor to shoulder, standing
trials: ../../sample_trials/dog2/*     # glob, relative to this file
markers: {trunk: trunk, LH: LH, RH: RH, LF: LF, RF: RF}   # role -> marker name
exclude_from_fig4: false
