#include "bench_scaling.hpp"

#include <cstdio>

namespace bench {

namespace {

double microsecondsPerRobotStep(const EngineResult& r) {
  const double rate = robotStepsPerSecond(r).median;
  return rate > 0 ? 1e6 / rate : 0.0;
}

}  // namespace

std::vector<ScalingRow> scalingRows(const BenchRun& run, const BenchRun& against) {
  std::vector<ScalingRow> rows;
  for (const EngineResult& r : run.results)
    for (const EngineResult& a : against.results)
      if (a.engine == r.engine)
        rows.push_back({r.engine, microsecondsPerRobotStep(r), microsecondsPerRobotStep(a), r.mean_contacts,
                        a.mean_contacts});
  return rows;
}

std::string scalingText(const BenchCase& c, const BenchCase& against, const std::vector<ScalingRow>& rows) {
  std::string out = "cost per robot-step, " + c.robot.name + " against " + against.robot.name + ":\n";
  char line[160];
  std::snprintf(line, sizeof line, "%-8s %12s %12s %8s %16s\n", "engine", "us", "against us", "ratio",
                "contacts ratio");
  out += line;
  for (const ScalingRow& r : rows) {
    std::snprintf(line, sizeof line, "%-8s %12.3f %12.3f %7.2fx %15.2fx\n", r.engine.c_str(), r.us, r.us_against,
                  r.ratio(), r.contacts_against > 0 ? r.contacts / r.contacts_against : 0.0);
    out += line;
  }
  return out;
}

nlohmann::json scalingJson(const BenchCase& against, const std::vector<ScalingRow>& rows) {
  nlohmann::json j;
  j["against"] = against.robot.name;
  for (const ScalingRow& r : rows)
    j["engines"][r.engine] = {{"us_per_robot_step", r.us},
                              {"against_us_per_robot_step", r.us_against},
                              {"ratio", r.ratio()},
                              {"contacts_per_robot_step", r.contacts},
                              {"against_contacts_per_robot_step", r.contacts_against}};
  return j;
}

}  // namespace bench
