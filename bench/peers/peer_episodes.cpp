#include "peer_episodes.hpp"

#include <cmath>
#include <vector>

namespace bench {

namespace {

// One robot's episode from rest; its contacts and their depths are counted
// after every step (a pass over a few contacts: small next to a step).
struct Episode {
  std::unique_ptr<PeerRobot> robot;
  engine::Vec3 cog0 = engine::Vec3::Zero();
  double contacts = 0;
  bool failed = false;
  DepthStats ground, self;

  void run(const BenchCase& c, int index) {
    std::vector<double> targets(c.robot.model.numJoints());
    const double dt = c.robot.model.options.dt;
    const double* genes = c.genesOf(index);
    const long steps = c.steps();
    ubot::ControllerTargets controller(c.controller, c.robot);
    for (long k = 0; k < steps; ++k) {
      controller(genes, k * dt, targets.data());
      robot->step(targets.data());
      if (!robot->healthy()) {
        failed = true;
        return;
      }
      contacts += robot->countContacts(ground, self);
    }
  }
};

}  // namespace

EngineResult runPeerEpisodes(const BenchCase& c, const PeerSetup& setup) {
  EngineResult out;
  out.engine = setup.engine;
  out.version = setup.version;
  out.settings = setup.settings;
  out.robot_steps = c.steps() * c.batch;
  std::vector<Episode> episodes;
  out.wall = timeRepetitions(
      c.repetitions,
      [&](int) {  // fresh robots at rest in the zero pose, untimed
        episodes.clear();
        episodes.resize(c.batch);
        for (Episode& e : episodes) {
          e.robot = setup.make();
          e.cog0 = e.robot->centerOfMass();
        }
      },
      [&](int) { forEachRobot(c.batch, c.threads, [&](int i) { episodes[i].run(c, i); }); });
  DepthStats ground, self;
  for (Episode& e : episodes) {
    const engine::Vec3 d = e.robot->centerOfMass() - e.cog0;  // a peer may have reset a failed robot
    out.distance.push_back(e.failed ? std::nan("") : std::hypot(d.x(), d.y()));
    out.mean_contacts += e.contacts / (static_cast<double>(c.steps()) * c.batch);
    out.failed += e.failed ? 1 : 0;
    ground.merge(e.ground);
    self.merge(e.self);
  }
  out.ground_depth = ground;
  out.self_depth = self;
  return out;
}

}  // namespace bench
