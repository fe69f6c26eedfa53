#include "trackgym/policy/model_config.h"

#include <string>

#include "trackgym/common/config_error.h"

namespace trackgym::policy {

namespace {
std::string Str(double v) { return std::to_string(v); }
}  // namespace

std::pair<int, int> ConvOutputSize(const ModelConfig& m) {
  int h = m.height, w = m.width;
  for (size_t i = 0; i < m.conv_kernels.size(); ++i) {
    h = (h - m.conv_kernels[i]) / m.conv_strides[i] + 1;
    w = (w - m.conv_kernels[i]) / m.conv_strides[i] + 1;
  }
  return {h, w};
}

std::string NetworkShape(const ModelConfig& m) {
  std::string conv;
  for (int c : m.conv_channels) conv += (conv.empty() ? "" : ",") + std::to_string(c);
  std::string inputs = "depth";
  if (m.use_rgb) inputs += "+rgb";
  if (m.use_vector) inputs += "+vector(" + std::to_string(m.vector_dim) + ")";
  return std::to_string(m.height) + "x" + std::to_string(m.width) + " " + inputs + ", " +
         std::to_string(m.frame_stack) + " frames, conv [" + conv + "], fc " + std::to_string(m.fc_size) +
         (m.lstm_size > 0 ? ", LSTM " + std::to_string(m.lstm_size) : ", no LSTM") +
         (m.dueling ? ", dueling head, " : ", plain head, ") + std::to_string(m.num_actions) + " actions";
}

void ModelConfig::Validate() const {
  ConfigCheck(height >= 4 && height <= 2048, "height", std::to_string(height), "must be in [4, 2048]");
  ConfigCheck(width >= 4 && width <= 2048, "width", std::to_string(width), "must be in [4, 2048]");
  ConfigCheck(frame_stack >= 1 && frame_stack <= 16, "frame_stack", std::to_string(frame_stack),
              "must be in [1, 16]");
  ConfigCheck(vector_dim >= 1, "vector_dim", std::to_string(vector_dim), "must be >= 1");
  ConfigCheck(vector_scale.empty() || vector_scale.size() == static_cast<size_t>(vector_dim), "vector_scale",
              std::to_string(vector_scale.size()) + " entries", "needs vector_dim entries (or none)");
  for (double s : vector_scale) ConfigCheck(s > 0, "vector_scale", Str(s), "entries must be > 0");
  ConfigCheck(!conv_channels.empty(), "conv_channels", "[]", "needs at least one conv layer");
  ConfigCheck(conv_kernels.size() == conv_channels.size(), "conv_kernels",
              std::to_string(conv_kernels.size()) + " entries", "needs one entry per conv_channels entry");
  ConfigCheck(conv_strides.size() == conv_channels.size(), "conv_strides",
              std::to_string(conv_strides.size()) + " entries", "needs one entry per conv_channels entry");
  for (size_t i = 0; i < conv_channels.size(); ++i) {
    ConfigCheck(conv_channels[i] > 0, "conv_channels", std::to_string(conv_channels[i]), "must be > 0");
    ConfigCheck(conv_kernels[i] > 0, "conv_kernels", std::to_string(conv_kernels[i]), "must be > 0");
    ConfigCheck(conv_strides[i] > 0, "conv_strides", std::to_string(conv_strides[i]), "must be > 0");
  }
  const auto [h, w] = ConvOutputSize(*this);
  ConfigCheck(h >= 1 && w >= 1, "conv_kernels", std::to_string(height) + "x" + std::to_string(width),
              "the conv stack shrinks this input to nothing");
  ConfigCheck(fc_size > 0, "fc_size", std::to_string(fc_size), "must be > 0");
  ConfigCheck(lstm_size >= 0, "lstm_size", std::to_string(lstm_size), "must be >= 0 (0: no LSTM)");
  ConfigCheck(num_actions >= 2, "num_actions", std::to_string(num_actions), "must be >= 2");
}

}  // namespace trackgym::policy
