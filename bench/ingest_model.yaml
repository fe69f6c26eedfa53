# The model dds_throughput's sequences fit (25×75 frames, 3 history frames,
# vector 10, LSTM 16, 4 steps): the replay server refuses what its model
# cannot take.
env:
  camera:
    width: 75
    height: 25
model:
  width: 75
  height: 25
  conv_channels: [8, 16, 16]
  conv_kernels: [3, 3, 3]
  conv_strides: [1, 1, 1]
  fc_size: 32
  lstm_size: 16
actor:
  sequence_length: 4
