#pragma once
// PyPolicy: a learner checkpoint acting from Python as an actor acts, with
// its memory (PolicyState) explicit. Acting releases the GIL.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "trackgym/actor/episode_runner.h"
#include "trackgym/actor/frame_history.h"
#include "trackgym/actor/observation_encoder.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/run/preset_path.h"
#include "trackgym/run/run_config.h"
#include "trackgym/launcher/checkpoint_paths.h"
#include "trackgym/learner/load_policy.h"
#include "trackgym/policy/acting_policy.h"

namespace trackgym::python {

namespace py = pybind11;

// A policy's memory between observations: the frame history the network
// sees and its LSTM state. Empty until the first act() of an episode.
struct PolicyState {
  std::optional<actor::FrameHistory> history;
  policy::RecurrentState recurrent;
};

// A trained checkpoint acting on observations as an actor does (the same
// quantisation, frame history and network), greedily or ε-greedily.
class PyPolicy {
 public:
  PyPolicy(const std::string& checkpoint, const std::string& config, const std::vector<std::string>& overrides,
           uint64_t seed)
      : checkpoint_(launcher::ResolveCheckpoint(checkpoint)),
        config_(LoadConfig<run::RunConfig>(
            config.empty() ? launcher::FindRunConfig(checkpoint_) : run::ResolvePreset(config, "config"), overrides)),
        model_(run::ActingModel(config_)),
        encoder_(config_.env.camera.max_depth, model_.use_rgb, 1) {
    if (Status s = learner::LoadPolicy(checkpoint_, model_, seed, &loaded_); !s.ok()) {
      throw std::runtime_error(checkpoint_ + ": " + s.ToString());
    }
  }

  PolicyState InitialState() const {
    PolicyState state;
    state.recurrent = loaded_.policy->InitialState();
    return state;
  }

  // (action, the state after this observation); `state` itself is unchanged.
  py::tuple Act(const py::dict& obs, const PolicyState& state, double epsilon) {
    sim::Observation o = FromDict(obs);
    PolicyState next = state;
    policy::ActResult result;
    {
      py::gil_scoped_release release;
      const actor::EncodedObservation encoded = encoder_.Quantize(o);
      if (next.history) {
        next.history->Push(encoded);
      } else {
        next.history.emplace(model_);
        next.history->Reset(encoded);
        loaded_.policy->BeginEpisode();
      }
      result = loaded_.policy->Act(next.history->Input(), next.recurrent, epsilon);
      next.recurrent = result.state;
    }
    last_q_values_ = result.q_values;
    return py::make_tuple(result.action, next);
  }

  const std::string& checkpoint() const { return checkpoint_; }
  int64_t updates() const { return loaded_.updates; }
  const std::vector<float>& last_q_values() const { return last_q_values_; }
  const std::string& algorithm() const { return config_.learner.algorithm; }
  // The curriculum level the run's checkpoints are judged at (as trackgym eval does).
  int evaluation_level() const { return EvaluationEnv(config_).curriculum.level; }

 private:
  sim::Observation FromDict(const py::dict& obs) const {
    using Floats = py::array_t<float, py::array::c_style | py::array::forcecast>;
    using Bytes = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>;
    const int h = config_.env.camera.height, w = config_.env.camera.width;
    const auto depth = obs["depth"].cast<Floats>();
    const auto vector = obs["vector"].cast<Floats>();
    if (depth.ndim() != 2 || depth.shape(0) != h || depth.shape(1) != w) {
      throw py::value_error("obs['depth'] must be " + std::to_string(h) + " x " + std::to_string(w) +
                            ", the camera this policy was trained with");
    }
    const int readings = sim::VectorObservationSize(config_.env);
    if (vector.size() != readings) {
      throw py::value_error("obs['vector'] must hold " + std::to_string(readings) + " values");
    }
    sim::Observation o;
    o.camera.height = h;
    o.camera.width = w;
    o.camera.depth.assign(depth.data(), depth.data() + depth.size());
    o.vector.assign(vector.data(), vector.data() + vector.size());
    if (model_.use_rgb) {
      const auto rgb = obs["rgb"].cast<Bytes>();
      if (rgb.ndim() != 3 || rgb.shape(0) != h || rgb.shape(1) != w || rgb.shape(2) != 3) {
        throw py::value_error("obs['rgb'] must be " + std::to_string(h) + " x " + std::to_string(w) + " x 3");
      }
      o.camera.rgb.assign(rgb.data(), rgb.data() + rgb.size());
    } else {
      o.camera.rgb.assign(static_cast<size_t>(h) * w * 3, 0);
    }
    return o;
  }

  std::string checkpoint_;
  run::RunConfig config_;
  policy::ModelConfig model_;
  actor::ObservationEncoder encoder_;
  learner::LoadedPolicy loaded_;
  std::vector<float> last_q_values_;
};

}  // namespace trackgym::python
