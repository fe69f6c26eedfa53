# A cluster small enough for tests on 2 cores: 36×48 camera, a narrow
# network, short sequences, a small replay table that samples early.
env:
  scene:
    kind: basic
  camera:
    width: 48
    height: 36
model:
  width: 48
  height: 36
  conv_channels: [8, 16, 16]
  fc_size: 32
  lstm_size: 16
learner:
  burn_in: 2
  threads: 1
  target_update_period: 20
actor:
  sequence_length: 8
  sequence_period: 4
  wait_for_weights_s: 60
training:
  batch_size: 8
  weights_period: 2
  checkpoint_period_s: 20
  status_period_s: 0.5
  evaluation:
    episodes: 3
replay:
  status_period_s: 0.5
  table:
    max_steps: 5000
    min_size_to_sample: 8
    samples_per_insert: 2
