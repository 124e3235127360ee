#include "bench_fidelity.hpp"

#include <chrono>
#include <cstdio>
#include <sstream>

#include <tbb/global_control.h>

#include "bench_case.hpp"
#include "search/input_error.hpp"
#include "ubot/behaviour.hpp"
#include "ubot/episode.hpp"
#include "ubot/precision.hpp"

namespace bench {

namespace {

PrecisionRun runAll(const FidelityCase& c, const std::vector<double>& genes, engine::Precision p, double dt) {
  ubot::Robot r = c.robot;
  r.model.options.precision = p;
  r.model.options.dt = dt;
  PrecisionRun run;
  run.precision = p;
  run.dt = dt;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<ubot::EpisodeResult> e =
      ubot::runEpisodes(r, c.controller, genes, c.count, ubot::EpisodeSettings{c.seconds, c.seconds});
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const ubot::EpisodeResult& x : e) {
    run.distance.push_back(ubot::distance(x.cog));
    run.failed.push_back(x.failed);
  }
  return run;
}

int failures(const PrecisionRun& r) {
  int n = 0;
  for (bool f : r.failed) n += f ? 1 : 0;
  return n;
}

std::string line(const char* what, const validation::Agreement& a) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "  %-34s Spearman %.4f  Pearson %.4f  |diff| median %.2e max %.2e m\n", what,
                a.spearman, a.pearson, a.median_abs_diff, a.max_abs_diff);
  return buf;
}

nlohmann::json agreementJson(const validation::Agreement& a) {
  return {{"spearman", a.spearman}, {"pearson", a.pearson}, {"median_abs_diff_m", a.median_abs_diff},
          {"max_abs_diff_m", a.max_abs_diff}};
}

}  // namespace

double PrecisionRun::robotStepsPerSecond(double seconds) const {
  return wall_s > 0 ? static_cast<double>(distance.size()) * (seconds / dt) / wall_s : 0.0;
}

bool Fidelity::good_enough() const {
  return float_vs_double.spearman >= double_half_vs_double.spearman && failed_only_in_float == 0;
}

Fidelity measureFidelity(const FidelityCase& c) {
  if (c.count < 2 || c.count > 100000)
    throw ubot::InputError("--fidelity " + std::to_string(c.count) + ": allowed 2 .. 100000 controllers");
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, c.threads);
  const std::vector<double> genes = uniformGenes(c.controller, c.robot, c.count, c.seed);
  const double dt = c.robot.model.options.dt;
  Fidelity f;
  f.dbl = runAll(c, genes, engine::Precision::Double, dt);
  f.dbl_half = runAll(c, genes, engine::Precision::Double, 0.5 * dt);
  f.flt = runAll(c, genes, engine::Precision::Float, dt);
  f.flt_half = runAll(c, genes, engine::Precision::Float, 0.5 * dt);
  f.float_vs_double = validation::agreement(f.flt.distance, f.dbl.distance);
  f.double_half_vs_double = validation::agreement(f.dbl_half.distance, f.dbl.distance);
  f.float_half_vs_float = validation::agreement(f.flt_half.distance, f.flt.distance);
  f.float_half_vs_double_half = validation::agreement(f.flt_half.distance, f.dbl_half.distance);
  for (int k = 0; k < c.count; ++k) f.failed_only_in_float += f.flt.failed[k] && !f.dbl.failed[k] ? 1 : 0;
  return f;
}

std::string fidelityText(const FidelityCase& c, const Fidelity& f) {
  std::ostringstream s;
  char buf[240];
  std::snprintf(buf, sizeof buf, "%s, %s controller: %d random controllers (seed %llu), %g s episodes, dt %g s\n",
                c.robot.name.c_str(), ubot::controllerName(c.controller).c_str(), c.count,
                static_cast<unsigned long long>(c.seed), c.seconds, f.dbl.dt);
  s << buf;
  for (const auto* r : {&f.dbl, &f.dbl_half, &f.flt, &f.flt_half}) {
    std::snprintf(buf, sizeof buf, "  %-6s dt %-7g median %.3f m  failed %d  %.0f robot-steps/s\n",
                  ubot::precisionName(r->precision).c_str(), r->dt, validation::median(r->distance), failures(*r),
                  r->robotStepsPerSecond(c.seconds));
    s << buf;
  }
  s << line("float vs double (dt)", f.float_vs_double);
  s << line("double dt/2 vs double dt", f.double_half_vs_double);
  s << line("float dt/2 vs float dt", f.float_half_vs_float);
  s << line("float vs double (dt/2)", f.float_half_vs_double_half);
  std::snprintf(buf, sizeof buf, "  failed in float only: %d\n", f.failed_only_in_float);
  s << buf;
  s << (f.good_enough() ? "float is as close to double as double is to itself at dt/2\n"
                        : "float is NOT as close to double as double is to itself at dt/2\n");
  return s.str();
}

nlohmann::json fidelityJson(const FidelityCase& c, const Fidelity& f) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto* r : {&f.dbl, &f.dbl_half, &f.flt, &f.flt_half})
    runs.push_back({{"precision", ubot::precisionName(r->precision)},
                    {"dt", r->dt},
                    {"median_distance_m", validation::median(r->distance)},
                    {"failed", failures(*r)},
                    {"robot_steps_per_s", r->robotStepsPerSecond(c.seconds)}});
  return {{"robot", c.robot.name},
          {"controller", ubot::controllerName(c.controller)},
          {"count", c.count},
          {"seed", c.seed},
          {"seconds", c.seconds},
          {"runs", runs},
          {"float_vs_double", agreementJson(f.float_vs_double)},
          {"double_half_vs_double", agreementJson(f.double_half_vs_double)},
          {"float_half_vs_float", agreementJson(f.float_half_vs_float)},
          {"float_half_vs_double_half", agreementJson(f.float_half_vs_double_half)},
          {"failed_only_in_float", f.failed_only_in_float},
          {"good_enough", f.good_enough()}};
}

}  // namespace bench
