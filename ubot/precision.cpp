#include "precision.hpp"

#include "search/input_error.hpp"

namespace ubot {

engine::Precision parsePrecision(const std::string& name, const std::string& what) {
  if (name == "double") return engine::Precision::Double;
  if (name == "float") return engine::Precision::Float;
  throw InputError(what + " " + name + ": allowed double, float");
}

std::string precisionName(engine::Precision p) { return p == engine::Precision::Float ? "float" : "double"; }

}  // namespace ubot
