// _trackgym: the C++ side of the `trackgym` Python package (python/trackgym):
// DroneEnv, VectorEnv and Policy over numpy arrays. The Gymnasium-shaped API
// (spaces, dict configs, seeds) is in Python; this side only moves data.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "py_drone_env.h"
#include "py_policy.h"
#include "py_vector_env.h"
#include "trackgym/common/config_error.h"

namespace py = pybind11;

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

