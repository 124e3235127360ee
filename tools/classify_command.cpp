// ubot classify: re-simulates one gait and prints its pattern and features.
#include "classify_command.hpp"

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "search/file_io.hpp"
#include "ubot/catalogue.hpp"
#include "ubot/gait_strip.hpp"
#include "ubot/patterns.hpp"

namespace tools {

void addClassifyCommand(CLI::App& app, ClassifyOptions& o) {
  CLI::App* c = app.add_subcommand("classify", "Classify one gait's locomotion pattern from its motion features");
  c->footer(
      "Patterns: none, caterpillar, rolling-loop, lateral-rolling, sidewinding, circling, undulating, other.\n"
      "The features and rules are in docs/patterns.md.\n"
      "Example: ubot classify --robot worm-8 --controller wave --genes -0.3,1.2,0.9 --json");
  c->add_option("--robot", o.robot, kRobotHelp)->capture_default_str();
  c->add_option("--controller", o.controller,
                "independent, wave, two-joint-wave, or an expression 'expr:FORMULA; p1 in [lo, hi]; ...' (docs/controllers.md) (default: the robot's; worm-N: wave)");
  c->add_option("--genes", o.genes, "Comma-separated genes, e.g. -0.3,1.2,0.9")->required()->allow_extra_args(false);
  c->add_option("--seconds", o.seconds, "Episode length in s (default: the module file's, 10)");
  c->add_flag("--json", o.json, "Print {\"pattern\": name, \"features\": {name: number}}");
  c->add_option("--module", o.module_file, "Module description file (default: ubot/data/ubot-module.json)");
  c->add_option("--strip", o.strip,
                "Also write the gait's snapshot strip (SVG: three views at equally spaced instants and the COG path; "
                "it shows nothing of the classification)");
  c->add_option("--strip-frames", o.strip_frames, "Instants in the strip")->capture_default_str()->check(
      CLI::Range(1, 40));
}

int runClassify(const ClassifyOptions& o) {
  const ubot::ModuleDescription d =
      ubot::loadModuleDescription(o.module_file.empty() ? ubot::defaultModuleFile() : o.module_file);
  const double seconds = episodeSeconds(o.seconds, d.episode_seconds);
  ubot::Robot robot = ubot::buildNamedRobot(d, o.robot);
  const ubot::Controller c = o.controller.empty() ? robot.config.controller : ubot::parseController(o.controller);
  const std::vector<double> genes = parseNumberList(o.genes, "--genes");
  const ubot::FitnessOracle oracle(std::move(robot), c, {seconds, d.sample_period});
  const ubot::GaitPattern g = ubot::classifyGaits(oracle, genes, 1).front();
  if (!o.strip.empty()) {
    ubot::StripOptions so;
    so.frames = o.strip_frames;
    so.title = oracle.robot().name + ", " + ubot::controllerName(c) + " controller, genes " + o.genes;
    const ubot::Trajectory t = ubot::sampleTrajectory(oracle.robot(), c, genes.data(), oracle.settings());
    ubot::search::writeFileAtomically(o.strip, ubot::drawGaitStripSvg(t, so));
  }
  const std::vector<ubot::NamedFeature> features = ubot::namedFeatures(g.features);
  if (o.json) {
    nlohmann::json j;
    j["pattern"] = ubot::patternName(g.pattern);
    j["features"] = nlohmann::json::object();
    for (const ubot::NamedFeature& f : features) j["features"][f.name] = f.value;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%s, %s controller, genes %s, %g s\npattern: %s\n", oracle.robot().name.c_str(),
              ubot::controllerName(c).c_str(), o.genes.c_str(), seconds, ubot::patternName(g.pattern).c_str());
  for (const ubot::NamedFeature& f : features) std::printf("  %-22s %12.6g %s\n", f.name, f.value, f.unit);
  return 0;
}

}  // namespace tools
