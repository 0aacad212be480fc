# Dog 4 of the paper's Table 1.
id: dog4
breed: Springer spaniel
sex: male
mass_kg: 18.1
hindlimb_m: 0.40      # floor to hip, standing
back_m: 0.53          # hip to shoulder
forelimb_m: 0.40      # floor to shoulder, standing
trials: ../../sample_trials/dog4/*     # glob, relative to this file
markers: {trunk: trunk, LH: LH, RH: RH, LF: LF, RF: RF}   # role -> marker name
exclude_from_fig4: false
