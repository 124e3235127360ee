#pragma once
// `ubot bench --fidelity N`: how closely the float engine follows the double
// one (docs/performance.md, "Single precision"). N random controllers, each
// run as a whole episode in double at dt and dt/2 and in float at dt and
// dt/2; the distances' agreement between the runs. The rule, fixed before
// any result: float is good enough when its Spearman against double at dt is
// at least double's own dt/2-against-dt Spearman, and no float robot diverges
// that does not diverge in double.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/validation/crosscheck_stats.hpp"
#include "ubot/controller.hpp"
#include "ubot/robot.hpp"

namespace bench {

struct FidelityCase {
  ubot::Robot robot;
  ubot::Controller controller = ubot::ControllerType::Wave;
  int count = 1000;  // random controllers, uniform in the gene ranges
  std::uint64_t seed = 1;
  double seconds = 10;
  int threads = 1;   // oneTBB threads for every run
};

struct PrecisionRun {
  engine::Precision precision = engine::Precision::Double;
  double dt = 0;                  // s
  std::vector<double> distance;   // m, behaviour 4, per controller
  std::vector<bool> failed;       // per controller
  double wall_s = 0;              // the whole batch, every thread
  double robotStepsPerSecond(double seconds) const;
};

struct Fidelity {
  // Double at dt, double at dt/2, float at dt, float at dt/2.
  PrecisionRun dbl, dbl_half, flt, flt_half;
  validation::Agreement float_vs_double, double_half_vs_double, float_half_vs_float, float_half_vs_double_half;
  int failed_only_in_float = 0;   // failed in float at dt but not in double at dt
  bool good_enough() const;       // the rule above
};

// InputError for a count outside 2 .. 100000.
Fidelity measureFidelity(const FidelityCase& c);

std::string fidelityText(const FidelityCase& c, const Fidelity& f);
nlohmann::json fidelityJson(const FidelityCase& c, const Fidelity& f);

}  // namespace bench
