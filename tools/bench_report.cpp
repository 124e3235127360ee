// ubot bench: the report, as text or JSON.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench_command.hpp"

namespace tools {

namespace {

std::string label(const bench::EngineResult& r) {
  if (r.engine == "ours") return "ours";
  const std::string name = r.engine == "mujoco" ? "MuJoCo" : r.engine == "bullet" ? "Bullet" : r.engine;
  return r.version.empty() ? name : name + " " + r.version;
}

std::string micrometres(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f um", 1e6 * m);
  return buf;
}

std::string depthText(const bench::DepthStats& s) {
  if (s.points == 0) return "none";
  return micrometres(s.mean()) + " / " + micrometres(s.max);
}

nlohmann::json depthJson(const bench::DepthStats& s) {
  return {{"points", s.points}, {"mean_m", s.mean()}, {"max_m", s.max}};
}

}  // namespace

void printBenchText(const bench::BenchCase& c, const std::vector<bench::EngineResult>& results,
                    const std::vector<bench::PeerEngine>& missing) {
  const double ours = bench::robotStepsPerSecond(results.front()).median;
  std::printf("ubot bench: %s, %s controller, batch %d, %d thread%s, %g-s episodes at dt = %g s (%ld steps), "
              "%d repetition%s, genes from seed %llu\n",
              c.robot.name.c_str(), ubot::controllerName(c.controller).c_str(), c.batch, c.threads,
              c.threads == 1 ? "" : "s", c.seconds, c.robot.model.options.dt, c.steps(), c.repetitions,
              c.repetitions == 1 ? "" : "s", static_cast<unsigned long long>(c.seed));
  std::printf("%-14s %14s %25s %10s %14s %12s %7s %10s\n", "engine", "robot-steps/s", "(min .. max)", "wall s",
              "contacts/step", "distance m", "failed", "ours/this");
  for (const bench::EngineResult& r : results) {
    const bench::Spread s = bench::robotStepsPerSecond(r);
    char range[64];
    std::snprintf(range, sizeof range, "(%.0f .. %.0f)", s.min, s.max);
    std::printf("%-14s %14.0f %25s %10.3f %14.2f %12.3f %7d %10.2f\n", label(r).c_str(), s.median, range,
                bench::median(r.wall), r.mean_contacts, bench::median(r.distance), r.failed,
                s.median > 0 ? ours / s.median : 0.0);
  }
  std::printf("(robot-steps/s: median over the repetitions; wall s: median per repetition; distance: median over\n"
              " the robots that did not fail of how far the COG moved in the plane)\n");
  bool any_depth = false;
  for (const bench::EngineResult& r : results) any_depth = any_depth || r.ground_depth || r.self_depth;
  if (any_depth) {
    std::printf("penetration of contact points, mean / max:\n");
    for (const bench::EngineResult& r : results) {
      std::string line = "  " + label(r) + ": ground " + (r.ground_depth ? depthText(*r.ground_depth) : "-");
      if (r.self_depth) line += "; box-box " + depthText(*r.self_depth);
      if (r.engine == "ours") line += " (box vertices below the ground, in an extra untimed run)";
      if (r.resting_box_depth)
        line += "; one " + std::to_string(static_cast<int>(std::lround(1000 * c.box_size.x()))) +
                "-mm box at rest: " + micrometres(*r.resting_box_depth) + (r.engine == "ours" ? " (m g / 4k)" : "");
      std::printf("%s\n", line.c_str());
    }
  }
  for (const bench::EngineResult& r : results)
    if (!r.settings.empty()) std::printf("%s: %s\n", label(r).c_str(), r.settings.c_str());
  for (const bench::PeerEngine& p : missing)
    std::printf("%s: not built into this ubot; %s\n", p.label.c_str(), p.how_to_get.c_str());
}

void printBenchJson(const bench::BenchCase& c, const std::vector<bench::EngineResult>& results,
                    const std::vector<bench::PeerEngine>& missing, bool peers) {
  nlohmann::json j;
  j["robot"] = c.robot.name;
  j["controller"] = ubot::controllerName(c.controller);
  j["batch"] = c.batch;
  j["threads"] = c.threads;
  j["seconds"] = c.seconds;
  j["dt"] = c.robot.model.options.dt;
  j["steps"] = c.steps();
  j["repetitions"] = c.repetitions;
  j["seed"] = c.seed;
  nlohmann::json genes = nlohmann::json::array();
  for (int i = 0; i < c.batch; ++i) genes.push_back(std::vector<double>(c.genesOf(i), c.genesOf(i) + c.geneCount()));
  j["genes"] = genes;
  const double ours = bench::robotStepsPerSecond(results.front()).median;
  for (const bench::EngineResult& r : results) {
    const bench::Spread s = bench::robotStepsPerSecond(r);
    nlohmann::json e = {{"robot_steps_per_s", {{"median", s.median}, {"min", s.min}, {"max", s.max}}},
                        {"robot_steps_per_repetition", r.robot_steps},
                        {"wall_seconds", r.wall},
                        {"mean_contacts", r.mean_contacts},
                        {"distance_median_m", bench::median(r.distance)},
                        {"distances_m", r.distance},
                        {"failed", r.failed},
                        {"settings", r.settings}};
    if (!r.version.empty()) e["version"] = r.version;
    if (r.engine != "ours") e["ours_over_this"] = s.median > 0 ? ours / s.median : 0.0;
    if (r.ground_depth) e["penetration"]["ground"] = depthJson(*r.ground_depth);
    if (r.self_depth) e["penetration"]["box_box"] = depthJson(*r.self_depth);
    if (r.resting_box_depth) e["penetration"]["resting_box_m"] = *r.resting_box_depth;
    j["engines"][r.engine] = e;
  }
  if (peers) {
    nlohmann::json m = nlohmann::json::array();
    for (const bench::PeerEngine& p : missing) m.push_back({{"engine", p.name}, {"how_to_get", p.how_to_get}});
    j["missing_peers"] = m;
  }
  std::cout << j.dump(2) << "\n";
}

}  // namespace tools
