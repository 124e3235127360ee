// ubot view: one HTML page with the 3-D replay of a gait (docs/report.md).
#include <cstdio>

#include "arguments.hpp"
#include "commands.hpp"
#include "report_command.hpp"
#include "search/file_io.hpp"
#include "ubot/catalogue.hpp"
#include "ubot/gait_view.hpp"
#include "ubot/module_description.hpp"
#include "ubot/trajectory_csv.hpp"

namespace tools {

void addViewCommand(CLI::App& app, ViewOptions& o) {
  CLI::App* c = app.add_subcommand("view", "Write a self-contained HTML page with the 3-D replay of one gait");
  c->footer("Example: ubot view --robot worm-8 --controller wave --genes -0.3,1.2,0.9 --out gait.html\n"
            "         ubot view --robot worm-8 --trajectory poses.csv --out gait.html   (poses from ubot sim --trajectory)");
  c->add_option("--robot", o.robot, kRobotHelp)->capture_default_str();
  c->add_option("--controller", o.controller,
                "independent, wave, two-joint-wave, or an expression 'expr:FORMULA; p1 in [lo, hi]; ...' (docs/controllers.md) (default: the robot's; worm-N: wave)");
  c->add_option("--genes", o.genes, "Comma-separated genes, e.g. -0.3,1.2,0.9")->allow_extra_args(false);
  c->add_option("--trajectory", o.trajectory, "Replay this file of ubot sim --trajectory instead of simulating --genes");
  c->add_option("--seconds", o.seconds, "Episode length in s (default: the module file's, 10)");
  c->add_option("--module", o.module_file, "Module description file (default: ubot/data/ubot-module.json)");
  c->add_option("--out", o.out, "HTML file to write")->required();
}

int runView(const ViewOptions& o) {
  if (o.genes.empty() == o.trajectory.empty()) throw ubot::InputError("give one of --genes and --trajectory");
  ubot::ModuleDescription d =
      ubot::loadModuleDescription(o.module_file.empty() ? ubot::defaultModuleFile() : o.module_file);
  const double seconds = episodeSeconds(o.seconds, d.episode_seconds);
  const ubot::Robot robot = ubot::buildNamedRobot(d, o.robot);
  const ubot::Controller c = o.controller.empty() ? robot.config.controller : ubot::parseController(o.controller);
  ubot::GaitViewInput g;
  g.robot = robot.name;
  g.controller = ubot::controllerName(c);
  if (!o.trajectory.empty()) {
    g.title = robot.name + ", trajectory " + o.trajectory;
    g.trajectory = ubot::readPoseCsv(robot, o.trajectory);
  } else {
    const std::vector<double> genes = parseNumberList(o.genes, "--genes");
    ubot::checkGenes(c, robot, genes);
    g.title = robot.name + ", " + g.controller + " controller, genes " + o.genes;
    g.trajectory = ubot::sampleTrajectory(robot, c, genes.data(), {seconds, d.sample_period});
  }
  const std::string html = ubot::gaitViewHtml(g);
  ubot::search::writeFileAtomically(o.out, html);
  std::printf("wrote %s (%.1f MB)\n", o.out.c_str(), html.size() / 1e6);
  return 0;
}

}  // namespace tools
