#include "trackgym/learner/batch_builder.h"

#include <string>
#include <vector>

#include "trackgym/common/frame_codec.h"
#include "trackgym/common/wire_enums.h"
#include "trackgym/policy/observation_tensors.h"

namespace trackgym::learner {
namespace {

Status CheckFrame(const msg::Frame& f, const policy::ModelConfig& model, int channels, const char* stream) {
  if (f.height() != model.height || f.width() != model.width || f.channels() != channels) {
    return Status::InvalidArgument(std::string(stream) + " frame " + std::to_string(f.height()) + "x" +
                                   std::to_string(f.width()) + "x" + std::to_string(f.channels()) +
                                   " does not fit the model's " + std::to_string(model.height) + "x" +
                                   std::to_string(model.width) + "x" + std::to_string(channels));
  }
  return Status::Ok();
}

// Decodes frames[0 .. count) into dst [count, ...], repeating the last one up to `total`.
Status DecodeStream(const std::vector<msg::Frame>& frames, const policy::ModelConfig& model, bool rgb, int64_t total,
                    torch::Tensor dst) {
  std::vector<uint8_t> pixels;
  for (int64_t i = 0; i < total; ++i) {
    if (i >= static_cast<int64_t>(frames.size())) {
      dst[i].copy_(dst[i - 1]);
      continue;
    }
    const msg::Frame& f = frames[static_cast<size_t>(i)];
    if (Status s = CheckFrame(f, model, rgb ? 3 : 1, rgb ? "rgb" : "depth"); !s.ok()) return s;
    if (Status s = DecodeFrame(f, &pixels); !s.ok()) return s;
    const auto dtype = static_cast<FrameDtype>(f.dtype());
    if (rgb) {
      if (dtype != FrameDtype::kUint8) return Status::InvalidArgument("rgb frames must be uint8");
      dst[i].copy_(policy::RgbTensor(pixels.data(), model.height, model.width));
    } else if (dtype == FrameDtype::kUint16) {
      dst[i].copy_(policy::DepthTensor(reinterpret_cast<const uint16_t*>(pixels.data()), model.height, model.width));
    } else if (dtype == FrameDtype::kUint8) {
      dst[i].copy_(policy::DepthTensor(pixels.data(), model.height, model.width));
    } else {
      return Status::InvalidArgument("depth frames must be uint16 or uint8 (quantized over max_depth)");
    }
  }
  return Status::Ok();
}

}  // namespace

Status BuildTrainingBatch(const msg::SampleBatch& batch, const policy::ModelConfig& model, int length,
                          TrainingBatch* out) {
  const int64_t b = static_cast<int64_t>(batch.sequences().size());
  const int64_t t = length;
  const int64_t history = model.frame_stack - 1;
  const int64_t frames = t + 1 + history;
  const int64_t h = model.height, w = model.width, v = model.vector_dim;
  TrainingBatch result;
  result.observations.depth = torch::empty({b, frames, h, w});
  if (model.use_rgb) result.observations.rgb = torch::empty({b, frames, 3, h, w});
  torch::Tensor vector = torch::empty({b, t + 1, v});
  torch::Tensor actions = torch::zeros({b, t}, torch::kLong);
  torch::Tensor rewards = torch::zeros({b, t});
  torch::Tensor discounts = torch::zeros({b, t});
  torch::Tensor ends = torch::ones({b, t});
  torch::Tensor mask = torch::zeros({b, t});
  torch::Tensor starts_episode = torch::zeros({b}, torch::kBool);
  if (model.lstm_size > 0) {
    result.initial_state.h = torch::zeros({b, model.lstm_size});
    result.initial_state.c = torch::zeros({b, model.lstm_size});
  }
  auto a = actions.accessor<int64_t, 2>();
  auto r = rewards.accessor<float, 2>();
  auto d = discounts.accessor<float, 2>();
  auto e = ends.accessor<float, 2>();
  auto m = mask.accessor<float, 2>();
  for (int64_t i = 0; i < b; ++i) {
    const msg::Sequence& s = batch.sequences()[static_cast<size_t>(i)];
    const int64_t n = s.num_steps();
    const std::string which = "sequence " + std::to_string(i) + ": ";
    if (n > t) {
      return Status::InvalidArgument(which + std::to_string(n) + " steps, more than the configured " +
                                     std::to_string(t));
    }
    if (static_cast<int64_t>(s.history_frames()) != history) {
      return Status::InvalidArgument(which + std::to_string(s.history_frames()) +
                                     " history frames; the model stacks " + std::to_string(model.frame_stack));
    }
    if (static_cast<int64_t>(s.vector_dim()) != v) {
      return Status::InvalidArgument(which + "vector_dim " + std::to_string(s.vector_dim()) + ", model has " +
                                     std::to_string(v));
    }
    if (Status st = DecodeStream(s.depth_frames(), model, false, frames, result.observations.depth[i]); !st.ok()) {
      return Status(st.code(), which + st.message());
    }
    if (model.use_rgb) {
      if (s.rgb_frames().empty()) return Status::InvalidArgument(which + "no rgb frames for an rgb model");
      if (Status st = DecodeStream(s.rgb_frames(), model, true, frames, result.observations.rgb[i]); !st.ok()) {
        return Status(st.code(), which + st.message());
      }
    }
    torch::Tensor stored = torch::from_blob(const_cast<float*>(s.vector_obs().data()), {n + 1, v}).clone();
    vector[i].narrow(0, 0, n + 1).copy_(stored);
    if (n < t) vector[i].narrow(0, n + 1, t - n).copy_(stored[n].expand({t - n, v}));
    starts_episode[i] = s.first_step() == 0;
    for (int64_t j = 0; j < n; ++j) {
      a[i][j] = s.actions()[j];
      r[i][j] = s.rewards()[j];
      d[i][j] = s.discounts()[j];
      e[i][j] = s.step_end()[j] != static_cast<uint8_t>(StepEnd::kNone) ? 1.0f : 0.0f;
      m[i][j] = 1.0f;
    }
    if (model.lstm_size > 0 && !s.lstm_h().empty()) {
      if (static_cast<int>(s.lstm_h().size()) != model.lstm_size) {
        return Status::InvalidArgument(which + "LSTM state of " + std::to_string(s.lstm_h().size()) +
                                       ", model has " + std::to_string(model.lstm_size));
      }
      result.initial_state.h[i].copy_(torch::tensor(s.lstm_h()));
      result.initial_state.c[i].copy_(torch::tensor(s.lstm_c()));
    }
  }
  if (model.use_vector) result.observations.vector = vector;
  result.actions = actions;
  result.rewards = rewards;
  result.discounts = discounts;
  result.ends = ends;
  result.mask = mask;
  result.starts_episode = starts_episode;
  std::vector<float> is(batch.importance_weights().begin(), batch.importance_weights().end());
  result.is_weights = torch::tensor(is);
  *out = std::move(result);
  return Status::Ok();
}

}  // namespace trackgym::learner
