#pragma once
// NumPy arrays in and out: gene rows for the oracle, and the libraries'
// vectors as new float64 arrays (copies: the records are vectors of structs).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "ubot/fitness_oracle.hpp"

namespace ubot_python {

namespace py = pybind11;

// Anything NumPy can turn into float64: an array, a list, a list of lists.
using GeneArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

struct GeneRows {
  std::vector<double> values;  // count rows of the oracle's gene count, row-major
  int count = 0;
};

// An (n, g) array, or g values as one row (ValueError naming the shape
// expected and the genes otherwise). The ranges are the oracle's to check.
GeneRows geneRows(const GeneArray& genes, const ubot::FitnessOracle& oracle);

// A new C-ordered float64 array of this shape.
py::array_t<double> newArray(const std::vector<py::ssize_t>& shape);
py::array_t<double> vectorArray(const std::vector<double>& values);
// Rows of one length as (rows, length); (0, 0) when there are none.
py::array_t<double> matrixArray(const std::vector<std::vector<double>>& rows);

}  // namespace ubot_python
