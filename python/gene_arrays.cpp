#include "gene_arrays.hpp"

#include <algorithm>
#include <string>

namespace ubot_python {
namespace {

std::string shapeText(const GeneArray& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

GeneRows geneRows(const GeneArray& genes, const ubot::FitnessOracle& oracle) {
  const py::ssize_t g = oracle.geneCount();
  const bool one_row = genes.ndim() == 1 && genes.shape(0) == g;
  const bool rows = genes.ndim() == 2 && genes.shape(1) == g && genes.shape(0) >= 1;
  if (!one_row && !rows) {
    std::string names;
    for (const ubot::GeneRange& r : oracle.geneRanges()) names += (names.empty() ? "" : ", ") + r.name;
    throw py::value_error("genes: expected shape (n, " + std::to_string(g) + "), n >= 1, or (" + std::to_string(g) +
                          ",) for " + names + "; got " + shapeText(genes));
  }
  GeneRows out;
  out.count = one_row ? 1 : static_cast<int>(genes.shape(0));
  out.values.assign(genes.data(), genes.data() + genes.size());
  return out;
}

py::array_t<double> newArray(const std::vector<py::ssize_t>& shape) { return py::array_t<double>(shape); }

py::array_t<double> vectorArray(const std::vector<double>& values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array_t<double> matrixArray(const std::vector<std::vector<double>>& rows) {
  const py::ssize_t n = static_cast<py::ssize_t>(rows.size());
  const py::ssize_t m = rows.empty() ? 0 : static_cast<py::ssize_t>(rows.front().size());
  py::array_t<double> a({n, m});
  double* out = a.mutable_data();
  for (const std::vector<double>& row : rows) {
    if (static_cast<py::ssize_t>(row.size()) != m) throw std::logic_error("matrixArray: rows of unequal length");
    out = std::copy(row.begin(), row.end(), out);
  }
  return a;
}

}  // namespace ubot_python
