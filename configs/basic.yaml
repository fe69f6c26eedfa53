# The basic scene (the paper's Fig. 2a): ground, one obstacle, the target.
# Learns to recognise and intercept the target. Every key not given here
# keeps its default (see README "Configuration").
#
# Tuned so that `trackgym train` learns on a 2-core CPU machine within an
# hour (docs/results.md): a narrower network than the paper's, R2D2 value
# rescaling for the ±100 terminal rewards, a faster target-network copy.
env:
  scene:
    kind: basic
  target:
    behavior: hover
  reward:
    kind: cascade
model:
  conv_channels: [16, 32, 32]
  fc_size: 128
  lstm_size: 128
learner:
  value_rescaling: true
  learning_rate: 2.5e-4
  target_update_period: 200
replay:
  table:
    min_size_to_sample: 200
