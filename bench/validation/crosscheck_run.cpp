#include "crosscheck_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "bench/bench_case.hpp"
#include "spread_compare.hpp"
#include "ubot/catalogue.hpp"
#include "ubot/module_description.hpp"

namespace validation {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The robot, controller, time step and episode length, checked.
struct Setup {
  ubot::ModuleDescription module;
  ubot::Robot robot;
  ubot::Controller controller;
  double seconds = 0;
};

Setup setUp(const CrosscheckOptions& o) {
  Setup s;
  ubot::ModuleDescription& d = s.module;
  d = ubot::loadModuleDescription(o.module_file.empty() ? ubot::defaultModuleFile() : o.module_file);
  if (o.dt >= 0) {
    if (!(o.dt > 0 && o.dt <= 0.01)) throw ubot::InputError("--dt " + std::to_string(o.dt) + ": allowed 0 < dt <= 0.01 s");
    d.options.dt = o.dt;
  }
  s.seconds = o.seconds >= 0 ? o.seconds : d.episode_seconds;
  if (!(s.seconds > 0 && s.seconds <= 3600)) throw ubot::InputError("--seconds: allowed 0 < seconds <= 3600");
  if (o.count < 2 || o.count > 100000) throw ubot::InputError("--count: allowed 2 .. 100000");
  if (o.worst < 0) throw ubot::InputError("--worst: allowed >= 0");
  s.robot = ubot::buildNamedRobot(d, o.robot);
  s.robot.model.options.dt = d.options.dt;
  s.controller = o.controller.empty() ? s.robot.config.controller : ubot::parseController(o.controller);
  if (o.reference != "bullet" && o.reference != "mujoco")
    throw ubot::InputError("--reference '" + o.reference + "': allowed bullet, mujoco");
  if (o.reference != "bullet" && (o.scenarios.count(1) || o.scenarios.count(2) || o.scenarios.count(3)))
    throw ubot::InputError("--scenarios: " + o.reference + " runs scenarios 4, 5 and 6; 1-3 are Bullet's (give --scenarios 4)");
  ubot::checkControllerFits(s.controller, s.robot);
  return s;
}

IdentityReport identity(const Setup& s, std::uint64_t seed, const BulletSettings& bs) {
  const auto t0 = Clock::now();
  IdentityReport out;
  out.result = checkIdentity(s.robot.model, kIdentitySamples, seed, bs);
  const IdentityResult& r = out.result;
  out.largest = std::max({r.position, r.rotation, r.cog, r.velocity});
  out.pass = out.largest <= kIdentityTolerance;
  out.wall_seconds = secondsSince(t0);
  return out;
}

ContactFreeReport contactFree(const Setup& s, std::uint64_t seed, const BulletSettings& bs) {
  const auto t0 = Clock::now();
  const double dt = s.robot.model.options.dt;
  ContactFreeReport out;
  out.genes = freeFlightGenes(s.controller, s.robot, seed);
  // Which limit is the problem's, where the two engines converge to different ones.
  out.exact = exactFreeFlight(freeFlightRobot(s.robot, dt, true, false), s.controller, out.genes,
                              freeFlightStart(s.robot), dt / 10, dt, out.seconds);
  for (double h : {dt, dt / 10, dt / 100})
    out.runs.push_back(checkFreeFlight(s.robot, s.controller, out.genes, h, out.seconds, bs, true, false, &out.exact));
  // Without gravity the robot has no linear momentum: this separates the
  // drift of each integrator's angular momentum about the COM from the rest.
  out.gravity_off = checkFreeFlight(s.robot, s.controller, out.genes, dt, out.seconds, bs, false);
  // With the root held (and no gravity, so no joint sags into a limit) the
  // two integrators are the same recursion one step apart: what is left is
  // the joint dynamics themselves.
  out.root_held = checkFreeFlight(s.robot, s.controller, out.genes, dt, out.seconds, bs, false, true);
  out.wall_seconds = secondsSince(t0);
  return out;
}

SimpleContactsReport simpleContacts(const Setup& s, const BulletSettings& bs) {
  const auto t0 = Clock::now();
  const ubot::BodySpec* box = bench::moduleBox(s.module);
  if (box == nullptr) throw ubot::InputError(s.module.file + ": no body with a collision box for scenario 3");
  SimpleContactsReport out;
  out.box_mass = box->mass;
  out.box_size = box->collision_box;
  out.friction = s.robot.model.options.contact.ground_friction;
  out.cases = checkSimpleContacts(s.robot.model.options, box->mass, box->collision_box, bs);
  out.wall_seconds = secondsSince(t0);
  return out;
}

GaitReport gaits(const Setup& s, const CrosscheckOptions& o, const std::function<void(int)>& progress) {
  const auto t0 = Clock::now();
  GaitReport out;
  out.count = o.count;
  out.result = compareGaits(s.robot, s.controller, o.count, o.seed, s.robot.model.options.dt, s.seconds,
                            s.module.sample_period, o.reference, progress);
  const std::vector<GaitRun>& runs = out.result.runs;
  for (std::size_t k = 0; k < runs.size(); ++k) out.worst.push_back(static_cast<int>(k));
  std::sort(out.worst.begin(), out.worst.end(), [&](int a, int b) {
    return std::abs(runs[a].ours - runs[a].reference) > std::abs(runs[b].ours - runs[b].reference);
  });
  out.worst.resize(std::min<std::size_t>(out.worst.size(), o.worst));
  out.wall_seconds = secondsSince(t0);
  return out;
}

// --rescore: the stored report's robot, controller, seed and episode; ours
// under o's module file and step (the report's step unless --dt).
CrosscheckReport rescore(const CrosscheckOptions& given, const CrosscheckObserver& observe) {
  ReportOrigin origin;
  const SpreadResult stored = readSpreadReport(given.rescore, &origin);
  CrosscheckOptions o = given;
  o.robot = origin.robot;
  o.controller = origin.controller;
  o.seed = origin.seed;
  o.reference = stored.reference;
  o.scenarios = {6};
  o.count = static_cast<int>(stored.genes.size());
  o.seconds = stored.seconds;
  if (o.dt < 0) o.dt = stored.dt;
  const Setup s = setUp(o);
  CrosscheckReport r;
  r.robot = s.robot.name;
  r.controller = ubot::controllerName(s.controller);
  r.seed = o.seed;
  r.dt = stored.dt;
  r.reference = o.reference;
  if (observe.started) observe.started(r);
  const auto t0 = Clock::now();
  r.spread = rescoreSpread(stored, s.robot, s.controller, s.module.sample_period, o.seed);
  r.spread->ours_module = s.module.file;
  r.spread_wall_seconds = secondsSince(t0);
  if (observe.finished) observe.finished(r, 6);
  return r;
}

}  // namespace

CrosscheckReport runCrosscheck(const CrosscheckOptions& o, const CrosscheckObserver& observe) {
  if (!o.rescore.empty()) return rescore(o, observe);
  const Setup s = setUp(o);
  CrosscheckReport r;
  r.robot = s.robot.name;
  r.controller = ubot::controllerName(s.controller);
  r.seed = o.seed;
  r.dt = s.robot.model.options.dt;
  r.reference = o.reference;
  if (observe.started) observe.started(r);
  auto finished = [&](int scenario) {
    if (observe.finished) observe.finished(r, scenario);
  };
  if (o.scenarios.count(1)) {
    r.identity = identity(s, o.seed, r.bullet);
    finished(1);
  }
  if (o.scenarios.count(2)) {
    r.contact_free = contactFree(s, o.seed, r.bullet);
    finished(2);
  }
  if (o.scenarios.count(3)) {
    r.simple_contacts = simpleContacts(s, r.bullet);
    finished(3);
  }
  if (o.scenarios.count(4)) {
    r.gaits = gaits(s, o, observe.gait_progress);
    finished(4);
  }
  if (o.scenarios.count(5)) {
    const auto t0 = Clock::now();
    r.divergence = measureDivergence(s.robot, s.controller, o.count, o.seed, s.seconds, o.reference, {},
                                     observe.gait_progress);
    r.divergence_wall_seconds = secondsSince(t0);
    finished(5);
  }
  if (o.scenarios.count(6)) {
    const auto t0 = Clock::now();
    r.spread = measureSpread(s.robot, s.controller, o.count, o.seed, s.robot.model.options.dt, s.seconds,
                             s.module.sample_period, o.reference, observe.spread_progress,
                             kSpreadResamples, o.variants);
    r.spread_wall_seconds = secondsSince(t0);
    finished(6);
  }
  return r;
}

}  // namespace validation
