#include "trackgym/learner/q_network.h"

namespace trackgym::learner {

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
        "lstm", torch::nn::LSTM(torch::nn::LSTMOptions(config_.fc_size, config_.lstm_size).batch_first(true)));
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

torch::Tensor QNetworkImpl::Stack(const torch::Tensor& frames, int64_t steps) const {
  const int64_t k = config_.frame_stack;
  const int64_t b = frames.size(0);
  // unfold over time: [B, S, C, H, W, K] → [B, S, K, C, H, W] → [B·S, K·C, H, W]
  torch::Tensor windows = frames.unfold(1, k, 1);
  TORCH_CHECK(windows.size(1) == steps, "frame stream holds ", frames.size(1), " frames for ", steps,
              " observations; expected ", steps + k - 1);
  windows = windows.permute({0, 1, 5, 2, 3, 4});
  return windows.reshape({b * steps, k * frames.size(2), frames.size(3), frames.size(4)});
}

std::pair<torch::Tensor, RecurrentState> QNetworkImpl::forward(const NetworkInput& input,
                                                               const RecurrentState& initial) {
  const int64_t b = input.depth.size(0);
  const int64_t steps = input.depth.size(1) - config_.frame_stack + 1;
  std::vector<torch::Tensor> features{depth_branch_->forward(Stack(input.depth.unsqueeze(2), steps))};
  if (config_.use_rgb) features.push_back(rgb_branch_->forward(Stack(input.rgb, steps)));
  if (config_.use_vector) {
    torch::Tensor v = input.vector.reshape({b * steps, config_.vector_dim});
    features.push_back(vector_scale_.defined() ? v / vector_scale_ : v);
  }
  torch::Tensor x = torch::relu(fc_->forward(torch::cat(features, 1))).view({b, steps, config_.fc_size});

  RecurrentState final_state;
  if (config_.lstm_size > 0) {
    auto [out, state] = lstm_->forward(x, std::make_tuple(initial.h.unsqueeze(0), initial.c.unsqueeze(0)));
    x = out;
    final_state.h = std::get<0>(state).squeeze(0);
    final_state.c = std::get<1>(state).squeeze(0);
  }
  torch::Tensor q = config_.dueling ? DuelingAggregate(value_->forward(x), advantage_->forward(x))
                                    : advantage_->forward(x);
  return {q, final_state};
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
  TORCH_CHECK(source.size() == target.size(), "CopyParameters: different architectures");
  for (size_t i = 0; i < source.size(); ++i) target[i].copy_(source[i]);
}

}  // namespace trackgym::learner
