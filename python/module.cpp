// The Python module `ubot` (docs/python.md): the fitness oracle, gaits and
// experiments of the C++ libraries. A bad input is ubot.InputError, a
// ValueError; a failed write is ubot.WriteError, an OSError.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bench/peers/peer_oracle.hpp"
#include "bindings.hpp"
#include "search/file_io.hpp"
#include "ubot/catalogue.hpp"
#include "ubot/episode_engine.hpp"

#ifndef UBOT_VERSION
#define UBOT_VERSION "unknown"
#endif

PYBIND11_MODULE(ubot, m) {
  namespace py = pybind11;
  m.doc() =
      "UBot modular robots: the batched Featherstone engine's fitness oracle (ubot.Oracle), gaits and their "
      "locomotion patterns, and PSO-family experiments (ubot.evolve, ubot.read_experiment). docs/python.md.";
  m.attr("__version__") = UBOT_VERSION;
  py::register_exception<ubot::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<ubot::search::WriteError>(m, "WriteError", PyExc_OSError);
  m.def("catalogue", &ubot::catalogueNames,
        "The catalogue's configuration names (worm-1 .. worm-32 are generated besides these).");
  bench::registerPeerEpisodeEngines();  // Oracle(engine="mujoco"|"bullet")
  m.def("engines", &ubot::episodeEngineNames,
        "The simulators an Oracle or evolve can run on: 'ubot', then the reference engines ('mujoco', "
        "'bullet'; one not built into this module says so when asked for).");
  py::class_<ubot::FitnessOracle> oracle = ubot_python::bindOracle(m);
  ubot_python::bindGaits(m, oracle);
  ubot_python::bindExperiments(m);
  ubot_python::bindCoevolution(m);
}
