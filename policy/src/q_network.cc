#include "trackgym/policy/q_network.h"

#include <sstream>
#include <string>

#include "trackgym/common/check.h"

namespace trackgym::policy {

torch::Tensor DuelingAggregate(const torch::Tensor& value, const torch::Tensor& advantage) {
  return value + advantage - advantage.mean(-1, /*keepdim=*/true);
}

QNetworkImpl::QNetworkImpl(const ModelConfig& config) : config_(config) {
  config_.Validate();
  const auto [h, w] = ConvOutputSize(config_);
  const int64_t branch_features = int64_t{config_.conv_channels.back()} * h * w;
  int64_t features = branch_features;
  depth_branch_ = register_module("depth_branch", MakeBranch(config_.frame_stack));
  if (config_.use_rgb) {
    rgb_branch_ = register_module("rgb_branch", MakeBranch(3 * config_.frame_stack));
    features += branch_features;
  }
  if (config_.use_vector) features += config_.vector_dim;
  if (!config_.vector_scale.empty()) {
    vector_scale_ = torch::tensor(std::vector<float>(config_.vector_scale.begin(), config_.vector_scale.end()));
  }
  fc_ = register_module("fc", torch::nn::Linear(features, config_.fc_size));
  int64_t head_in = config_.fc_size;
  if (config_.lstm_size > 0) {
    lstm_ = register_module(
        "lstm", torch::nn::LSTM(torch::nn::LSTMOptions(config_.fc_size, config_.lstm_size)));
    head_in = config_.lstm_size;
  }
  if (config_.dueling) value_ = register_module("value", torch::nn::Linear(head_in, 1));
  advantage_ = register_module("advantage", torch::nn::Linear(head_in, config_.num_actions));
}

torch::nn::Sequential QNetworkImpl::MakeBranch(int in_channels) {
  torch::nn::Sequential branch;
  int channels = in_channels;
  for (size_t i = 0; i < config_.conv_channels.size(); ++i) {
    branch->push_back(torch::nn::Conv2d(
        torch::nn::Conv2dOptions(channels, config_.conv_channels[i], config_.conv_kernels[i])
            .stride(config_.conv_strides[i])));
    branch->push_back(torch::nn::ReLU());
    channels = config_.conv_channels[i];
  }
  branch->push_back(torch::nn::Flatten());
  return branch;
}

namespace {

std::string ShapeOf(const torch::Tensor& t) {
  std::ostringstream out;
  out << t.sizes();
  return out.str();
}

// [B, S + K − 1, C, H, W] → [S·B, K·C, H, W] channels-last, row s·B + b
// stacking frames s .. s + K − 1 of sequence b.
torch::Tensor StackFrames(const torch::Tensor& frames, int64_t steps, int64_t k) {
  TRACKGYM_CHECK(frames.dim() == 5 && frames.size(1) == steps + k - 1,
                 "frame stream of shape " + ShapeOf(frames) + " for " + std::to_string(steps) +
                     " observations; expected " + std::to_string(steps + k - 1) + " frames");
  const int64_t b = frames.size(0), c = frames.size(2), h = frames.size(3), w = frames.size(4);
  // Within a sequence the frames are consecutive, so every stack is K·C·H·W
  // consecutive floats: a view at offset s·C·H·W.
  const torch::Tensor f = frames.stride(4) == 1 && frames.stride(3) == w && frames.stride(2) == h * w &&
                                  frames.stride(1) == c * h * w
                              ? frames
                              : frames.contiguous();
  const torch::Tensor stacks =
      f.as_strided({steps, b, k * c, h, w}, {c * h * w, f.stride(0), h * w, w, 1}, f.storage_offset());
  // One copy, straight into channels-last order: oneDNN's convolutions, and
  // above all their backward pass, run 2–3× faster on it (docs/learner.md).
  return stacks.permute({0, 1, 3, 4, 2}).contiguous().view({steps * b, h, w, k * c}).permute({0, 3, 1, 2});
}

}  // namespace

StackedInput StackedInput::Observations(int64_t from, int64_t to) const {
  StackedInput out{depth.slice(0, from * batch, to * batch), {}, {}, batch, to - from};
  if (rgb.defined()) out.rgb = rgb.slice(0, from * batch, to * batch);
  if (vector.defined()) out.vector = vector.slice(0, from * batch, to * batch);
  return out;
}

StackedInput StackedInput::Rows(const torch::Tensor& rows) const {
  StackedInput out{depth.index_select(0, rows).contiguous(torch::MemoryFormat::ChannelsLast), {}, {}, rows.size(0),
                   1};
  if (rgb.defined()) out.rgb = rgb.index_select(0, rows).contiguous(torch::MemoryFormat::ChannelsLast);
  if (vector.defined()) out.vector = vector.index_select(0, rows);
  return out;
}

StackedInput QNetworkImpl::Stack(const NetworkInput& input) const {
  const int64_t b = input.depth.size(0);
  const int64_t steps = input.depth.size(1) - config_.frame_stack + 1;
  StackedInput out;
  out.batch = b;
  out.steps = steps;
  out.depth = StackFrames(input.depth.unsqueeze(2), steps, config_.frame_stack);
  if (config_.use_rgb) out.rgb = StackFrames(input.rgb, steps, config_.frame_stack);
  if (config_.use_vector) {
    TRACKGYM_CHECK(input.vector.size(1) == steps, "vector input holds " + std::to_string(input.vector.size(1)) +
                                                      " steps for " + std::to_string(steps) + " observations");
    out.vector = input.vector.transpose(0, 1).reshape({steps * b, config_.vector_dim});
  }
  return out;
}

torch::Tensor QNetworkImpl::Encode(const StackedInput& input) {
  std::vector<torch::Tensor> features{depth_branch_->forward(input.depth)};
  if (config_.use_rgb) features.push_back(rgb_branch_->forward(input.rgb));
  if (config_.use_vector) features.push_back(vector_scale_.defined() ? input.vector / vector_scale_ : input.vector);
  return torch::relu(fc_->forward(torch::cat(features, 1)));
}

std::pair<torch::Tensor, RecurrentState> QNetworkImpl::Recur(const torch::Tensor& features,
                                                             const RecurrentState& initial) {
  if (config_.lstm_size == 0) return {features, {}};
  auto [out, state] = lstm_->forward(features, std::make_tuple(initial.h.unsqueeze(0), initial.c.unsqueeze(0)));
  return {out, {std::get<0>(state).squeeze(0), std::get<1>(state).squeeze(0)}};
}

torch::Tensor QNetworkImpl::Head(const torch::Tensor& features) {
  return config_.dueling ? DuelingAggregate(value_->forward(features), advantage_->forward(features))
                         : advantage_->forward(features);
}

std::pair<torch::Tensor, RecurrentState> QNetworkImpl::forward(const NetworkInput& input,
                                                               const RecurrentState& initial) {
  const StackedInput stacked = Stack(input);
  const torch::Tensor features = Encode(stacked).view({stacked.steps, stacked.batch, config_.fc_size});
  auto [recurrent, state] = Recur(features, initial);
  return {Head(recurrent).transpose(0, 1), state};
}

RecurrentState QNetworkImpl::InitialState(int64_t batch) const {
  RecurrentState s;
  if (config_.lstm_size > 0) {
    s.h = torch::zeros({batch, config_.lstm_size});
    s.c = torch::zeros({batch, config_.lstm_size});
  }
  return s;
}

void CopyParameters(const QNetwork& from, QNetwork& to) {
  torch::NoGradGuard no_grad;
  const auto source = from->parameters();
  auto target = to->parameters();
  TRACKGYM_CHECK(source.size() == target.size(), "CopyParameters: different architectures");
  for (size_t i = 0; i < source.size(); ++i) target[i].copy_(source[i]);
}

}  // namespace trackgym::policy
