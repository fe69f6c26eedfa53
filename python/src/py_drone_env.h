#pragma once
// PyDroneEnv: one sim::DroneEnv for Python — observations as numpy arrays
// over the C++ observation's own buffers (kept alive by the arrays), info as
// a dict, the side-by-side render, episode videos. Stepping releases the
// GIL. One Python thread at a time (the Python wrapper is not thread-safe).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "env_config.h"
#include "trackgym/sim/drone_env.h"
#include "trackgym/sim/episode_recorder.h"
#include "trackgym/sim/scripted_pursuit.h"

namespace trackgym::python {

using sim::DroneEnv;
using sim::EnvConfig;
using sim::Observation;

// numpy views of one observation that keep it alive.
inline py::dict ObservationDict(const std::shared_ptr<Observation>& observation) {
  Observation* owned = observation.get();
  py::capsule keep(new std::shared_ptr<Observation>(observation),
                   [](void* p) { delete static_cast<std::shared_ptr<Observation>*>(p); });
  const py::ssize_t h = owned->camera.height, w = owned->camera.width;
  py::dict obs;
  obs["depth"] = py::array_t<float>({h, w}, owned->camera.depth.data(), keep);
  obs["rgb"] = py::array_t<uint8_t>({h, w, py::ssize_t{3}}, owned->camera.rgb.data(), keep);
  obs["vector"] = py::array_t<float>({static_cast<py::ssize_t>(owned->vector.size())}, owned->vector.data(), keep);
  return obs;
}

inline py::dict InfoDict(const sim::StepInfo& info) {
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

inline int CheckedAction(const py::handle& action) {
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

}  // namespace trackgym::python
