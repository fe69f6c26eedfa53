#pragma once
// A run config small enough for unit tests on 2 cores: a 48×36 camera, a
// narrow CNN-LSTM, short sequences and episodes. Header-only, so that test
// support itself does not link the simulator and LibTorch.

#include "trackgym/run/run_config.h"

namespace trackgym::testing {

inline run::RunConfig TinyConfig() {
  run::RunConfig c;
  c.env.camera.width = c.model.width = 48;
  c.env.camera.height = c.model.height = 36;
  c.model.conv_channels = {8, 16, 16};
  c.model.fc_size = 32;
  c.model.lstm_size = 16;
  c.actor.sequence_length = 8;
  c.actor.sequence_period = 4;
  c.learner.burn_in = 2;
  c.env.max_steps = 30;
  return c;
}

}  // namespace trackgym::testing
