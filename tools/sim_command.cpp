// ubot sim: one episode of one robot, its COG samples and behaviours.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "arguments.hpp"
#include "search/file_io.hpp"
#include "commands.hpp"
#include "engine/robot_kinematics.hpp"
#include "ubot/catalogue.hpp"
#include "ubot/episode.hpp"
#include "ubot/episode_engine.hpp"
#include "ubot/precision.hpp"

namespace tools {

void addSimCommand(CLI::App& app, SimOptions& o) {
  CLI::App* sim = app.add_subcommand("sim", "Simulate one episode and print the COG samples and behaviours 1-4");
  sim->footer(
      "Controllers and their genes (angles in rad):\n"
      "  independent     p1,p2,p3 per module: theta_i = p1_i + p2_i sin(2 pi t + p3_i)\n"
      "  wave            p1,p2,p3: theta_i = p1 + p2 sin(2 pi t + i p3)\n"
      "  two-joint-wave  p1,p2,p3,p4: J00 as wave, J10_i = p1 + p2 sin(2 pi t + i p3 + p4)\n"
      "Ranges: p1 in [-pi/2, pi/2], p2 in [0, pi/2], p3 and p4 in [-pi, pi].\n"
      "Example: ubot sim --robot worm-8 --controller wave --genes -0.3,1.2,0.9");
  sim->add_option("--robot", o.robot, kRobotHelp)->capture_default_str();
  sim->add_option("--controller", o.controller,
                  "independent, wave, two-joint-wave, or an expression 'expr:FORMULA; p1 in [lo, hi]; ...' (docs/controllers.md) (default: the robot's; worm-N: wave)");
  sim->add_option("--genes", o.genes, "Comma-separated genes, e.g. -0.3,1.2,0.9")->required()->allow_extra_args(false);
  sim->add_option("--seconds", o.seconds, "Episode length in s (default: the module file's, 10)");
  sim->add_option("--dt", o.dt, "Time step in s (default: the module file's, 0.001)");
  sim->add_flag("--json", o.json, "Print the result as JSON");
  sim->add_option("--trajectory", o.trajectory,
                  "Write every body's pose at 50 Hz to this CSV file (t,body,x,y,z,qw,qx,qy,qz)");
  sim->add_option("--module", o.module_file, "Module description file (default: ubot/data/ubot-module.json)");
  sim->add_option("--precision", o.precision, "The engine's arithmetic: double or float")->capture_default_str();
  sim->add_option("--engine", o.engine,
                  "The simulator: ubot, or a reference engine built in (mujoco, bullet) to re-check a result with "
                  "the same genes, servo law and COG samples")
      ->capture_default_str();
}

namespace {

std::string trajectoryHeader() { return "t,body,x,y,z,qw,qx,qy,qz\n"; }

void appendPoses(std::ostringstream& csv, const ubot::Robot& r, const engine::BatchState& s,
                 engine::RobotKinematics& ws) {
  ws.compute(s, 0);
  for (int b = 0; b < static_cast<int>(r.body_names.size()); ++b) {
    const engine::Pose X = ws.bodyPoseW(b);
    const engine::Quat q(X.R);
    csv << s.time << ',' << r.body_names[b] << ',' << X.p.x() << ',' << X.p.y() << ',' << X.p.z() << ',' << q.w()
        << ',' << q.x() << ',' << q.y() << ',' << q.z() << '\n';
  }
}

}  // namespace

int runSim(const SimOptions& o) {
  ubot::ModuleDescription d = ubot::loadModuleDescription(o.module_file.empty() ? ubot::defaultModuleFile() : o.module_file);
  if (o.dt) {
    if (!(*o.dt > 0 && *o.dt <= ubot::kMaxTimeStep))
      throw ubot::InputError("--dt " + std::to_string(*o.dt) + ": allowed 0 < dt <= 0.01 s");
    d.options.dt = *o.dt;
  }
  d.options.precision = ubot::parsePrecision(o.precision, "--precision");
  const double seconds = episodeSeconds(o.seconds, d.episode_seconds);
  const ubot::Robot robot = ubot::buildNamedRobot(d, o.robot);
  const ubot::Controller c = o.controller.empty() ? robot.config.controller : ubot::parseController(o.controller);
  const std::vector<double> genes = parseNumberList(o.genes, "--genes");
  ubot::checkGenes(c, robot, genes);
  const std::shared_ptr<const ubot::EpisodeEngine> reference = ubot::makeEpisodeEngine(o.engine, robot, "--engine");
  if (reference && !o.trajectory.empty())
    throw ubot::InputError("--trajectory: only with --engine ubot (a reference engine's poses are not recorded)");

  std::ostringstream csv;
  csv << std::setprecision(9);
  engine::RobotKinematics ws(robot.model);
  const long every = std::max(1L, std::lround(0.02 / robot.model.options.dt));
  ubot::StepObserver observe;
  if (!o.trajectory.empty()) {
    csv << trajectoryHeader();
    observe = [&](const engine::BatchState& s) {
      if (s.steps % every == 0) appendPoses(csv, robot, s, ws);
    };
  }

  const auto t0 = std::chrono::steady_clock::now();
  const ubot::EpisodeSettings settings{seconds, d.sample_period};
  const ubot::EpisodeResult res = reference ? reference->run(robot, c, genes, 1, settings).front()
                                            : ubot::runEpisodes(robot, c, genes, 1, settings, observe).front();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.trajectory.empty()) ubot::search::writeFileAtomically(o.trajectory, csv.str());

  const double dist = ubot::distance(res.cog);
  if (o.json) {
    nlohmann::json j;
    j["robot"] = robot.name;
    j["controller"] = ubot::controllerName(c);
    j["genes"] = genes;
    j["seconds"] = seconds;
    j["dt"] = robot.model.options.dt;
    j["precision"] = ubot::precisionName(robot.model.options.precision);
    j["engine"] = o.engine;
    nlohmann::json cog = nlohmann::json::array();
    for (std::size_t k = 0; k < res.cog.size(); ++k)
      cog.push_back({{"t", (k + 1) * d.sample_period}, {"x", res.cog[k].x}, {"y", res.cog[k].y}});
    j["cog"] = cog;
    // A diverged robot has no behaviour or distance (null), only its frozen
    // path up to the failure.
    for (int b = 1; b <= 4; ++b)
      j["behaviours"][std::to_string(b)] = res.failed ? nlohmann::json() : nlohmann::json(ubot::behaviour(b, res.cog));
    j["distance"] = res.failed ? nlohmann::json() : nlohmann::json(dist);
    j["failed"] = res.failed;
    if (res.failed) j["failed_time"] = res.failed_time;
    j["mean_contacts"] = res.mean_contacts;
    j["wall_seconds"] = wall;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << std::fixed << std::setprecision(4);
  std::cout << robot.name << ", " << ubot::controllerName(c) << " controller, genes " << o.genes << ", " << seconds
            << " s at dt = " << robot.model.options.dt << " s"
            << (robot.model.options.precision == engine::Precision::Float ? ", float lanes" : "")
            << (reference ? ", in " + reference->name() : std::string()) << "\n";
  if (res.failed) std::cout << "FAILED: the simulation diverged at t = " << res.failed_time << " s (state frozen)\n";
  std::cout << "COG relative to t = 0:\n   t (s)     x (m)     y (m)\n";
  for (std::size_t k = 0; k < res.cog.size(); ++k)
    std::cout << std::setw(8) << (k + 1) * d.sample_period << std::setw(10) << res.cog[k].x << std::setw(10)
              << res.cog[k].y << "\n";
  const char* names[] = {"centre trajectory", "speed projection", "end position", "distance"};
  for (int b = 1; b <= 4; ++b) {
    std::cout << "behaviour " << b << " (" << names[b - 1] << "):";
    if (res.failed) {
      std::cout << " n/a (diverged)";
    } else {
      for (double x : ubot::behaviour(b, res.cog)) std::cout << ' ' << x;
    }
    std::cout << "\n";
  }
  if (res.failed)
    std::cout << "distance: n/a (diverged)\n";
  else
    std::cout << "distance: " << dist << " m\n";
  std::cout << std::setprecision(3) << "mean contact points: " << res.mean_contacts << "\nwall time: " << wall
            << " s\n";
  return 0;
}

}  // namespace tools
