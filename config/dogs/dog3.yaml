# Dog 3 of the paper's Table 1: the dog of the Fig. 3 example trials.
id: dog3
breed: Australian shepherd
sex: female
mass_kg: 21.7
hindlimb_m: 0.46      # floor to hip, standing
back_m: 0.52          # hip to shoulder
forelimb_m: 0.47      # floor to shoulder, standing
trials: ../../sample_trials/dog3/*     # glob, relative to this file
markers: {trunk: trunk, LH: LH, RH: RH, LF: LF, RF: RF}   # role -> marker name
exclude_from_fig4: false
