# The model the deterministic test sequences of tests/support/sample_messages.h
# fit (12×16 frames, 3 history frames, vector 10, LSTM 16, 8 steps): for
# replay servers fed those sequences, which refuse what their model cannot take.
env:
  camera:
    width: 16
    height: 12
model:
  width: 16
  height: 12
  conv_channels: [8, 16, 16]
  conv_kernels: [3, 3, 3]
  conv_strides: [1, 1, 1]
  fc_size: 32
  lstm_size: 16
actor:
  sequence_length: 8
