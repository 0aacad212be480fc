# The bundled study: the paper's dogs (Table 1) over the sample trials.
study: dogs-2007
dogs: [dogs/dog1.yaml, dogs/dog2.yaml, dogs/dog3.yaml, dogs/dog4.yaml, dogs/dog5.yaml]
defaults:
  filter: {cutoff_hz: 25}
  mass_bias_p: 0.6
# Example trials drawn as Fig. 3 (very slow, slow, moderate in the paper).
fig3_trials: [dog3/trial_01, dog3/trial_02, dog3/trial_03]
