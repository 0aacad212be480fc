# Dog 5 of the paper's Table 1: the smallest dog, left out of Fig. 4 by the paper (energy recovery below 0.5 throughout, a 'bouncing' gait).
id: dog5
breed: Bull terrier
sex: male
mass_kg: 13.0
hindlimb_m: 0.36      # floor to hip, standing
back_m: 0.37          # hip to shoulder
forelimb_m: 0.33      # floor to shoulder, standing
trials: ../../sample_trials/dog5/*     # glob, relative to this file
markers: {trunk: trunk, LH: LH, RH: RH, LF: LF, RF: RF}   # role -> marker name
exclude_from_fig4: false
