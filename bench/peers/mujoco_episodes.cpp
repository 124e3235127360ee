// MuJoCo's side of `ubot bench --peers`.
#include <cmath>
#include <memory>

#include "mujoco_model.hpp"
#include "peer_engines.hpp"

namespace bench {

namespace {

// One robot's episode from rest; its contacts and their depths are counted
// after every step (a pass over d->contact: small next to mj_step).
struct MujocoEpisode {
  std::unique_ptr<peers::MujocoRobot> robot;
  engine::Vec3 cog0 = engine::Vec3::Zero();
  double contacts = 0;
  bool failed = false;
  DepthStats ground, self;

  void run(const BenchCase& c, const peers::MujocoModel& model, int index) {
    std::vector<double> targets(model.model().numJoints());
    const double dt = model.model().options.dt;
    const mjData* d = robot->data();
    const double* genes = c.genesOf(index);
    const long steps = c.steps();
    for (long k = 0; k < steps; ++k) {
      ubot::controllerTargets(c.controller, c.robot, genes, k * dt, targets.data());
      robot->step(targets.data());
      if (!robot->healthy()) {
        failed = true;  // frozen from here on, as our engine freezes a failed lane
        return;
      }
      contacts += d->ncon;
      for (int i = 0; i < d->ncon; ++i) {
        const mjContact& ct = d->contact[i];
        if (ct.dist >= 0) continue;
        const bool on_ground = ct.geom1 == model.groundGeom() || ct.geom2 == model.groundGeom();
        (on_ground ? ground : self).add(-ct.dist);
      }
    }
  }
};

}  // namespace

EngineResult runMujoco(const BenchCase& c) {
  peers::MujocoSettings settings;
  settings.contact_timeconst = settings.limit_timeconst = c.mujoco_timeconst;
  const peers::MujocoModel model(c.robot, settings);
  EngineResult out;
  out.engine = "mujoco";
  out.version = peers::mujocoVersion();
  out.settings = peers::describe(settings);
  out.robot_steps = c.steps() * c.batch;
  std::vector<MujocoEpisode> episodes;
  out.wall = timeRepetitions(
      c.repetitions,
      [&](int) {  // fresh data at rest in the zero pose, untimed
        episodes.clear();
        episodes.resize(c.batch);
        for (MujocoEpisode& e : episodes) {
          e.robot = std::make_unique<peers::MujocoRobot>(model);
          e.cog0 = e.robot->centerOfMass();
        }
      },
      [&](int) { forEachRobot(c.batch, c.threads, [&](int i) { episodes[i].run(c, model, i); }); });
  DepthStats ground, self;
  for (MujocoEpisode& e : episodes) {
    const engine::Vec3 d = e.robot->centerOfMass() - e.cog0;  // MuJoCo may have reset a failed robot
    out.distance.push_back(e.failed ? std::nan("") : std::hypot(d.x(), d.y()));
    out.mean_contacts += e.contacts / (static_cast<double>(c.steps()) * c.batch);
    out.failed += e.failed ? 1 : 0;
    ground.merge(e.ground);
    self.merge(e.self);
  }
  out.ground_depth = ground;
  out.self_depth = self;
  // The figure to set beside our 7.4 um: the module's box at rest.
  out.resting_box_depth = peers::mujocoRestingBoxDepth(c.robot.model.options, c.box_mass, c.box_size, settings);
  return out;
}

}  // namespace bench
