// _trackgym: the C++ side of the `trackgym` Python package (python/trackgym):
// DroneEnv and VectorEnv over numpy arrays. The Gymnasium-shaped API
// (spaces, dict configs, info dicts) is in Python; this file only moves data.
//
// Observations are numpy arrays that own the C++ buffers they view (no copy
// for a single env; a VectorEnv writes straight into fresh batch arrays).
// Stepping releases the GIL.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "trackgym/actor/episode_runner.h"
#include "trackgym/actor/frame_history.h"
#include "trackgym/actor/observation_encoder.h"
#include "trackgym/common/config_error.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/config/preset_path.h"
#include "trackgym/config/trackgym_config.h"
#include "trackgym/launcher/checkpoint_paths.h"
#include "trackgym/learner/load_policy.h"
#include "trackgym/sim/drone_env.h"
#include "trackgym/sim/episode_recorder.h"
#include "trackgym/sim/scripted_pursuit.h"
#include "trackgym/sim/vector_env.h"

namespace py = pybind11;

namespace trackgym::python {
namespace {

using sim::DroneEnv;
using sim::EnvConfig;
using sim::Observation;

// The env section of a preset file (its `base:` chain resolved) or of the
// defaults, with "key=value" overrides of the whole-run config.
EnvConfig LoadEnvConfig(const std::string& path, const std::vector<std::string>& overrides) {
  return LoadConfigOrDefaults<TrackGymConfig>(path.empty() ? "" : ResolvePreset(path, "config"), overrides).env;
}

// numpy views of one observation that keep it alive.
py::dict ObservationDict(const std::shared_ptr<Observation>& observation) {
  Observation* owned = observation.get();
  py::capsule keep(new std::shared_ptr<Observation>(observation),
                   [](void* p) { delete static_cast<std::shared_ptr<Observation>*>(p); });
  const py::ssize_t h = owned->camera.height, w = owned->camera.width;
  py::dict obs;
  obs["depth"] = py::array_t<float>({h, w}, owned->camera.depth.data(), keep);
  obs["rgb"] = py::array_t<uint8_t>({h, w, py::ssize_t{3}}, owned->camera.rgb.data(), keep);
  obs["vector"] = py::array_t<float>({py::ssize_t{sim::kVectorObservationSize}}, owned->vector.data(), keep);
  return obs;
}

py::dict InfoDict(const sim::StepInfo& info) {
  py::dict d;
  d["termination"] = TerminationName(info.termination);
  d["step"] = info.step;
  d["episode_return"] = info.episode_return;
  d["distance"] = info.distance;
  d["heading_deg"] = info.heading_deg;
  d["altitude_gap"] = info.altitude_gap;
  d["reward_stage"] = info.reward_terms.stage;
  return d;
}

int CheckedAction(const py::handle& action) {
  if (!py::isinstance<py::int_>(action) && !py::hasattr(action, "__index__")) {
    throw py::value_error("action must be an int in [0, " + std::to_string(sim::kNumActions) + "), got " +
                          std::string(py::str(action)));
  }
  const long value = action.cast<long>();
  if (value < 0 || value >= sim::kNumActions) {
    throw py::value_error("action must be an int in [0, " + std::to_string(sim::kNumActions) + "), got " +
                          std::to_string(value));
  }
  return static_cast<int>(value);
}

class PyDroneEnv {
 public:
  PyDroneEnv(const std::string& config, const std::vector<std::string>& overrides)
      : env_(LoadEnvConfig(config, overrides)) {}

  py::tuple Reset(uint64_t seed) {
    auto o = std::make_shared<Observation>();
    {
      py::gil_scoped_release release;
      *o = env_.Reset(seed);
    }
    last_ = o;
    last_caption_ = sim::EpisodeRecorder::StartCaption(env_.Measure());
    done_ = false;
    if (!record_dir_.empty()) {
      const EnvConfig& c = env_.config();
      recorder_.emplace(record_dir_ + "/episode_" + std::to_string(recorded_episodes_++), c.camera.max_depth,
                        1.0 / c.actions.control_period_s, 4, true, record_frames_);
      recorder_->Add(*o, last_caption_, 0);
    }
    return py::make_tuple(ObservationDict(o), InfoDict(env_.Measure()));
  }

  py::tuple Step(const py::handle& action) {
    const int a = CheckedAction(action);
    if (done_) throw std::logic_error("step() after the episode ended: call reset()");
    sim::StepResult r;
    {
      py::gil_scoped_release release;
      r = env_.Step(a);
    }
    done_ = r.terminated || r.truncated;
    last_ = std::make_shared<Observation>(std::move(r.observation));
    last_caption_ = sim::EpisodeRecorder::StepCaption(r, a);
    if (recorder_) recorder_->Add(*last_, last_caption_, r.info.step);
    return py::make_tuple(ObservationDict(last_), r.reward, r.terminated, r.truncated, InfoDict(r.info));
  }

  // The side-by-side view of the last observation (RGB | depth, caption), RGB.
  py::array_t<uint8_t> Render(int scale) {
    if (!last_) throw std::logic_error("render() before reset()");
    cv::Mat bgr = sim::SideBySideView(*last_, last_caption_, env_.config().camera.max_depth, scale);
    auto image = py::array_t<uint8_t>({py::ssize_t{bgr.rows}, py::ssize_t{bgr.cols}, py::ssize_t{3}});
    cv::Mat rgb(bgr.rows, bgr.cols, CV_8UC3, image.mutable_data());
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return image;
  }

  // From the next reset() on, each episode as DIR/episode_N/episode.avi
  // (and its frames as PNGs); an empty dir stops (the video is closed).
  void Record(const std::string& dir, bool frames) {
    record_dir_ = dir;
    record_frames_ = frames;
    recorder_.reset();
  }

  int ScriptedAction() const { return sim::ScriptedPursuitAction(env_); }
  const EnvConfig& config() const { return env_.config(); }
  void set_curriculum_level(int level) { env_.set_curriculum_level(level); }
  int curriculum_level() const { return env_.curriculum_level(); }

 private:
  DroneEnv env_;
  std::shared_ptr<Observation> last_;  // shared with the arrays of the last step's observation
  std::string last_caption_;
  bool done_ = true;
  std::string record_dir_;
  bool record_frames_ = false;
  int recorded_episodes_ = 0;
  std::optional<sim::EpisodeRecorder> recorder_;
};

class PyVectorEnv {
 public:
  PyVectorEnv(const std::string& config, const std::vector<std::string>& overrides, int num_envs)
      : envs_(LoadEnvConfig(config, overrides), num_envs) {}

  py::tuple Reset(uint64_t seed) {
    Arrays a = NewArrays();
    {
      py::gil_scoped_release release;
      envs_.Reset(seed, a.batch);
    }
    return py::make_tuple(a.Observations(), a.Info());
  }

  py::tuple Step(const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& actions) {
    if (actions.ndim() != 1 || actions.shape(0) != envs_.size()) {
      throw py::value_error("actions must be a 1-d array of " + std::to_string(envs_.size()) + " ints");
    }
    std::vector<int> as(static_cast<size_t>(envs_.size()));
    for (int i = 0; i < envs_.size(); ++i) {
      const int64_t v = actions.at(i);
      if (v < 0 || v >= sim::kNumActions) {
        throw py::value_error("action " + std::to_string(v) + " of env " + std::to_string(i) +
                              " is outside [0, " + std::to_string(sim::kNumActions) + ")");
      }
      as[static_cast<size_t>(i)] = static_cast<int>(v);
    }
    Arrays a = NewArrays();
    {
      py::gil_scoped_release release;
      envs_.Step(as.data(), a.batch);
    }
    return py::make_tuple(a.Observations(), a.reward, a.terminated, a.truncated, a.Info());
  }

  int size() const { return envs_.size(); }
  const EnvConfig& config() const { return envs_.config(); }

 private:
  // Fresh numpy arrays for one call's results, and the batch that points into them.
  struct Arrays {
    py::array_t<float> depth, vector;
    py::array_t<uint8_t> rgb, termination;
    py::array_t<double> reward, episode_return, distance, heading_deg, altitude_gap;
    py::array_t<bool> terminated, truncated;
    py::array_t<int32_t> step;
    sim::VectorEnv::Batch batch;

    py::dict Observations() const {
      py::dict d;
      d["depth"] = depth;
      d["rgb"] = rgb;
      d["vector"] = vector;
      return d;
    }
    py::dict Info() const {
      py::dict d;
      d["termination"] = termination;
      d["step"] = step;
      d["episode_return"] = episode_return;
      d["distance"] = distance;
      d["heading_deg"] = heading_deg;
      d["altitude_gap"] = altitude_gap;
      return d;
    }
  };

  Arrays NewArrays() {
    const py::ssize_t n = envs_.size(), h = envs_.config().camera.height, w = envs_.config().camera.width;
    Arrays a;
    a.depth = py::array_t<float>({n, h, w});
    a.rgb = py::array_t<uint8_t>({n, h, w, py::ssize_t{3}});
    a.vector = py::array_t<float>({n, py::ssize_t{sim::kVectorObservationSize}});
    a.reward = py::array_t<double>(n);
    a.terminated = py::array_t<bool>(n);
    a.truncated = py::array_t<bool>(n);
    a.termination = py::array_t<uint8_t>(n);
    a.step = py::array_t<int32_t>(n);
    a.episode_return = py::array_t<double>(n);
    a.distance = py::array_t<double>(n);
    a.heading_deg = py::array_t<double>(n);
    a.altitude_gap = py::array_t<double>(n);
    a.batch.depth = a.depth.mutable_data();
    a.batch.rgb = a.rgb.mutable_data();
    a.batch.vector = a.vector.mutable_data();
    a.batch.reward = a.reward.mutable_data();
    a.batch.terminated = a.terminated.mutable_data();
    a.batch.truncated = a.truncated.mutable_data();
    a.batch.termination = a.termination.mutable_data();
    a.batch.step = a.step.mutable_data();
    a.batch.episode_return = a.episode_return.mutable_data();
    a.batch.distance = a.distance.mutable_data();
    a.batch.heading_deg = a.heading_deg.mutable_data();
    a.batch.altitude_gap = a.altitude_gap.mutable_data();
    return a;
  }

  sim::VectorEnv envs_;
};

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
        config_(LoadConfig<TrackGymConfig>(
            config.empty() ? launcher::FindRunConfig(checkpoint_) : ResolvePreset(config, "config"), overrides)),
        model_(actor::ActingModel(config_)),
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
    if (vector.size() != sim::kVectorObservationSize) {
      throw py::value_error("obs['vector'] must hold " + std::to_string(sim::kVectorObservationSize) + " values");
    }
    sim::Observation o;
    o.camera.height = h;
    o.camera.width = w;
    o.camera.depth.assign(depth.data(), depth.data() + depth.size());
    std::copy(vector.data(), vector.data() + vector.size(), o.vector.begin());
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
  TrackGymConfig config_;
  policy::ModelConfig model_;
  actor::ObservationEncoder encoder_;
  learner::LoadedPolicy loaded_;
  std::vector<float> last_q_values_;
};

// What Python needs of a config to describe its spaces.
py::dict EnvSummary(const EnvConfig& c) {
  py::dict d;
  d["height"] = c.camera.height;
  d["width"] = c.camera.width;
  d["max_depth"] = c.camera.max_depth;
  d["vector_size"] = sim::kVectorObservationSize;
  d["num_actions"] = sim::kNumActions;
  d["max_steps"] = c.max_steps;
  d["scene"] = c.scene.kind;
  d["max_level"] = c.curriculum.max_level;
  return d;
}

}  // namespace
}  // namespace trackgym::python

PYBIND11_MODULE(_trackgym, m) {
  using namespace trackgym::python;
  m.doc() = "TrackGym's simulator: the C++ DroneEnv and VectorEnv (use the trackgym package)";
  // A bad config key or value: the message names the key, the value and the file.
  static py::exception<trackgym::ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const trackgym::ConfigError& e) {
      PyErr_SetString(config_error.ptr(), e.what());
    }
  });
  m.attr("ACTION_NAMES") = [] {
    py::list names;
    for (int a = 0; a < trackgym::sim::kNumActions; ++a) names.append(trackgym::sim::ActionName(a));
    return names;
  }();

  m.attr("TERMINATIONS") = [] {
    py::list names;
    for (uint8_t t = 0; t <= trackgym::kMaxTermination; ++t) {
      names.append(trackgym::TerminationName(static_cast<trackgym::Termination>(t)));
    }
    return names;
  }();

  py::class_<PyDroneEnv>(m, "DroneEnv")
      .def(py::init<const std::string&, const std::vector<std::string>&>(), py::arg("config"), py::arg("overrides"))
      .def("reset", &PyDroneEnv::Reset, py::arg("seed"))
      .def("step", &PyDroneEnv::Step, py::arg("action"))
      .def("render", &PyDroneEnv::Render, py::arg("scale") = 4)
      .def("record", &PyDroneEnv::Record, py::arg("dir"), py::arg("frames") = false)
      .def("scripted_action", &PyDroneEnv::ScriptedAction,
           "the scripted pursuit's action now (turn to the target, match its altitude, fly at it)")
      .def_property("curriculum_level", &PyDroneEnv::curriculum_level, &PyDroneEnv::set_curriculum_level)
      .def_property_readonly("summary", [](const PyDroneEnv& e) { return EnvSummary(e.config()); });

  py::class_<PolicyState>(m, "PolicyState",
                          "a policy's memory between observations (frame history and LSTM state)");

  py::class_<PyPolicy>(m, "Policy")
      .def(py::init<const std::string&, const std::string&, const std::vector<std::string>&, uint64_t>(),
           py::arg("checkpoint"), py::arg("config"), py::arg("overrides"), py::arg("seed"))
      .def("initial_state", &PyPolicy::InitialState)
      .def("act", &PyPolicy::Act, py::arg("obs"), py::arg("state"), py::arg("epsilon") = 0.0)
      .def_property_readonly("checkpoint", &PyPolicy::checkpoint)
      .def_property_readonly("updates", &PyPolicy::updates)
      .def_property_readonly("algorithm", &PyPolicy::algorithm)
      .def_property_readonly("evaluation_level", &PyPolicy::evaluation_level)
      .def_property_readonly("last_q_values", &PyPolicy::last_q_values);

  py::class_<PyVectorEnv>(m, "VectorEnv")
      .def(py::init<const std::string&, const std::vector<std::string>&, int>(), py::arg("config"),
           py::arg("overrides"), py::arg("num_envs"))
      .def("reset", &PyVectorEnv::Reset, py::arg("seed"))
      .def("step", &PyVectorEnv::Step, py::arg("actions"))
      .def_property_readonly("num_envs", &PyVectorEnv::size)
      .def_property_readonly("summary", [](const PyVectorEnv& e) { return EnvSummary(e.config()); });
}
