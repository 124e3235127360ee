#pragma once
// The parts of the Python module, each bound in its own file.
#include <pybind11/pybind11.h>

#include "ubot/fitness_oracle.hpp"

namespace ubot_python {

namespace py = pybind11;

// ubot.Oracle, its gene ranges and evaluate(), ubot.Evaluation.
py::class_<ubot::FitnessOracle> bindOracle(py::module_& m);
// Oracle.trajectory(), Oracle.classify(), ubot.Trajectory, ubot.patterns().
void bindGaits(py::module_& m, py::class_<ubot::FitnessOracle>& oracle);
// ubot.evolve(), ubot.read_experiment().
void bindExperiments(py::module_& m);
// ubot.coevolve().
void bindCoevolution(py::module_& m);

}  // namespace ubot_python
