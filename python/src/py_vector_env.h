#pragma once
// PyVectorEnv: sim::VectorEnv for Python — every call's results in fresh
// numpy arrays the envs write into directly, with the GIL released.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "env_config.h"
#include "trackgym/sim/vector_env.h"

namespace trackgym::python {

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

  py::tuple Step(const py::array& given) {
    // Ints only, as DroneEnv.step takes them: a float action is a caller's bug, not an action.
    if (given.dtype().kind() != 'i' && given.dtype().kind() != 'u') {
      throw py::value_error("actions must be ints in [0, " + std::to_string(sim::kNumActions) + "), not " +
                            std::string(py::str(given.dtype())));
    }
    const auto actions = py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(given);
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
    a.vector = py::array_t<float>({n, py::ssize_t{sim::VectorObservationSize(envs_.config())}});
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

}  // namespace trackgym::python
