#pragma once
// How the Python envs read their config and describe it: the env section of
// a preset (by name or file, its `base:` chain resolved) or of the defaults,
// with "key=value" overrides of the whole-run config; and the sizes Python
// builds its spaces from.

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "trackgym/common/config_loader.h"
#include "trackgym/run/preset_path.h"
#include "trackgym/run/run_config.h"
#include "trackgym/sim/drone_env.h"

namespace trackgym::python {

namespace py = pybind11;

inline sim::EnvConfig LoadEnvConfig(const std::string& path, const std::vector<std::string>& overrides) {
  return LoadConfigOrDefaults<run::RunConfig>(path.empty() ? "" : run::ResolvePreset(path, "config"), overrides).env;
}

// What Python needs of a config to describe its spaces.
inline py::dict EnvSummary(const sim::EnvConfig& c) {
  py::dict d;
  d["height"] = c.camera.height;
  d["width"] = c.camera.width;
  d["max_depth"] = c.camera.max_depth;
  d["vector_size"] = sim::VectorObservationSize(c);
  d["num_actions"] = sim::kNumActions;
  d["max_steps"] = c.max_steps;
  d["scene"] = c.scene.kind;
  d["max_level"] = c.curriculum.max_level;
  return d;
}


}  // namespace trackgym::python
