// ubot crosscheck: options; with Bullet, the run and the report of
// bench/validation, printed scenario by scenario (text) or at the end (JSON).
#include "crosscheck_command.hpp"

#include "ubot/module_description.hpp"

#ifdef UBOT_HAVE_BULLET
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <set>

#include "arguments.hpp"
#include "bench/validation/crosscheck_format.hpp"
#include "bench/validation/crosscheck_run.hpp"
#include "bench/validation/spread_compare.hpp"
#endif

namespace tools {

#ifdef UBOT_HAVE_BULLET
namespace {

std::set<int> parseScenarios(const std::string& text) {
  std::set<int> out;
  for (double x : parseNumberList(text, "--scenarios")) {
    if (x != std::floor(x) || x < 1 || x > 6) throw ubot::InputError("--scenarios: allowed 1, 2, 3, 4, 5, 6 (e.g. 1,3)");
    out.insert(static_cast<int>(x));
  }
  return out;
}

int compareSpreadReports(const CrosscheckOptions& o) {
  const validation::SpreadComparison c =
      validation::compareSpreads(validation::readSpreadReport(o.compare[0]), validation::readSpreadReport(o.compare[1]));
  if (o.json)
    std::cout << validation::comparisonJson(c).dump(2) << "\n";
  else
    std::cout << validation::comparisonText(c, o.compare[0], o.compare[1]);
  return 0;
}

// Text goes out scenario by scenario (scenario 4 takes minutes); JSON at the end.
int runBulletCrosscheck(const CrosscheckOptions& o) {
  validation::CrosscheckOptions run = o.run;
  run.scenarios = parseScenarios(!o.scenarios.empty() ? o.scenarios : run.reference == "bullet" ? "1,2,3,4" : "4");
  const bool tty = isatty(STDERR_FILENO);
  validation::CrosscheckObserver observe;
  observe.started = [&](const validation::CrosscheckReport& r) {
    if (!o.json) std::cout << validation::crosscheckHeaderText(r) << std::flush;
  };
  observe.gait_progress = [&](int done) {
    if (tty) std::cerr << "\r   scenario 4 or 5: " << done << " / " << o.run.count << " controllers" << std::flush;
  };
  observe.spread_progress = [&](int done, int of) {
    if (tty) std::cerr << "\r   scenario 6: " << done << " / " << of << " columns" << std::flush;
  };
  observe.finished = [&](const validation::CrosscheckReport& r, int scenario) {
    if (scenario >= 4 && tty) std::cerr << "\r" << std::string(50, ' ') << "\r";
    if (!o.json) std::cout << validation::crosscheckScenarioText(r, scenario) << std::flush;
  };
  const validation::CrosscheckReport r = validation::runCrosscheck(run, observe);
  if (o.json) std::cout << validation::crosscheckJson(r).dump(2) << "\n";
  return r.exitStatus();
}

}  // namespace
#endif

// The end of `ubot crosscheck --help`: the scenarios and the exit status.
constexpr const char* kCrosscheckFooter =
    "Scenarios: 1 model identity (poses, velocities, COG for random states);\n"
    "2 contact-free motion (no ground, released 1 m up, 1 s) at dt, dt/10, dt/100;\n"
    "3 one box on the ground against analytic answers; 4 gaits: distance after the\n"
    "episode for --count random controllers, and each engine against itself at dt/2.\n"
    "5 (only when asked for): when ours and the reference part ways per controller, against each\n"
    "engine parting from itself at dt/2 and with one gene nudged by 1e-9, and what ours was doing then.\n"
    "6 (only when asked for): the reference against itself under other settings of its own\n"
    "(docs/reference-spread.md), beside its dt/2 and ours, on --count random controllers.\n"
    "With --reference mujoco, scenarios 4, 5 and 6 (MuJoCo as ubot bench --peers runs it).\n"
    "--compare A B: two scenario-6 (or scenario-4) --json reports of the same controllers (a module file\n"
    "changed, or the other reference): each column against its own R in both, the gap\n"
    "rho(R dt/2, R) - rho(ours, R), with paired intervals, the same split by whether ours is the same\n"
    "to the bit in both, B's columns against A's reference, and the goal asked of B's reference there.\n"
    "--rescore R: the report R's controllers and reference columns, ours re-run with --module and --dt.\n"
    "Exit status 1 when scenario 1 misses its 1e-12 tolerance. Details: docs/validation.md.\n"
    "Example: ubot crosscheck --reference bullet --robot worm-8 --controller wave --count 50 --seed 1";

void addCrosscheckCommand(CLI::App& app, CrosscheckOptions& o) {
  CLI::App* cc = app.add_subcommand(
      "crosscheck", "Run the same robot and controllers in our engine and in a reference engine and report the agreement");
  cc->footer(kCrosscheckFooter);
  cc->add_option("--reference", o.run.reference, "Reference engine: bullet or mujoco")->capture_default_str();
  cc->add_option("--robot", o.run.robot, "Robot: worm-1 .. worm-32, a catalogue name or a configuration file")
      ->capture_default_str();
  cc->add_option("--controller", o.run.controller, "independent, wave, two-joint-wave, or an expression 'expr:FORMULA; p1 in [lo, hi]; ...' (docs/controllers.md) (default: the robot's)");
  cc->add_option("--count", o.run.count, "Random controllers in scenario 4 (>= 2)")->capture_default_str();
  cc->add_option("--seed", o.run.seed, "Seed of the random genes and states (std::mt19937_64)")->capture_default_str();
  cc->add_option("--dt", o.run.dt, "Time step in s (default: the module file's, 0.001)");
  cc->add_option("--seconds", o.run.seconds, "Episode length of scenario 4 in s (default: the module file's, 10)");
  cc->add_option("--scenarios", o.scenarios, "Which scenarios to run, e.g. 1,3 (default: all that the reference has)");
  cc->add_option("--worst", o.run.worst, "How many of the worst-agreeing controllers to list")->capture_default_str();
  cc->add_flag("--json", o.json, "Print the report as JSON");
  cc->add_flag("--no-variants{false}", o.run.variants,
               "Scenario 6 without the reference's variants: R, R dt/2, ours, ours dt/2 and their intervals");
  cc->add_option("--module", o.run.module_file, "Module description file (default: ubot/data/ubot-module.json)");
  CLI::Option* compare =
      cc->add_option("--compare", o.compare, "Compare two scenario-6 or scenario-4 --json reports instead of running (A B)")
          ->expected(2);
  CLI::Option* rescore = cc->add_option(
      "--rescore", o.run.rescore,
      "A scenario-6 or scenario-4 --json report: re-run ours and ours dt/2 on its controllers with --module and "
      "--dt (default: the report's step), its reference's columns kept; prints scenario 6 (--json: a report "
      "for --compare)");
  rescore->excludes(compare);
  for (const char* name : {"--reference", "--robot", "--controller", "--count", "--seed", "--seconds", "--scenarios",
                           "--worst", "--no-variants"})
    rescore->excludes(cc->get_option(name));
}

int runCrosscheck(const CrosscheckOptions& o) {
#ifdef UBOT_HAVE_BULLET
  if (!o.compare.empty()) return compareSpreadReports(o);
  return runBulletCrosscheck(o);
#else
  (void)o;
  throw ubot::InputError(
      "crosscheck: this ubot was built without Bullet; install it (Debian: libbullet-dev) and "
      "re-run cmake (it looks for pkg-config bullet-float64)");
#endif
}

}  // namespace tools
