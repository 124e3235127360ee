// Bullet's side of `ubot bench --peers`: the cross-check's BulletModel, one
// world per robot, with the cross-check's settings (docs/validation.md).
#include <cmath>
#include <cstdio>
#include <memory>

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "bullet_model.hpp"
#include "peer_engines.hpp"

namespace bench {

namespace {

// Every manifold point inside the other shape; a manifold with a body that is
// not one of the robot's links is against the ground.
void addDepths(peers::BulletModel& b, DepthStats& ground, DepthStats& self) {
  btDispatcher& d = *b.world().getDispatcher();
  for (int k = 0; k < d.getNumManifolds(); ++k) {
    const btPersistentManifold& pm = *d.getManifoldByIndexInternal(k);
    const bool on_ground = btMultiBodyLinkCollider::upcast(pm.getBody0()) == nullptr ||
                           btMultiBodyLinkCollider::upcast(pm.getBody1()) == nullptr;
    for (int i = 0; i < pm.getNumContacts(); ++i) {
      const double dist = pm.getContactPoint(i).getDistance();
      if (dist < 0) (on_ground ? ground : self).add(-dist);
    }
  }
}

struct BulletEpisode {
  std::unique_ptr<peers::BulletModel> robot;
  engine::Vec3 cog0 = engine::Vec3::Zero();
  double contacts = 0;
  bool failed = false;
  DepthStats ground, self;

  void run(const BenchCase& c, int index) {
    std::vector<double> targets(c.robot.model.numJoints());
    const double dt = c.robot.model.options.dt;
    const double* genes = c.genesOf(index);
    const long steps = c.steps();
    for (long k = 0; k < steps; ++k) {
      ubot::controllerTargets(c.controller, c.robot, genes, k * dt, targets.data());
      robot->step(targets.data());
      if (!robot->healthy()) {
        failed = true;  // frozen from here on, as our engine freezes a failed lane
        return;
      }
      contacts += robot->contactPoints();
      addDepths(*robot, ground, self);
    }
  }
};

}  // namespace

EngineResult runBullet(const BenchCase& c) {
  const peers::BulletSettings settings;
  EngineResult out;
  out.engine = "bullet";
  out.version = std::to_string(btGetVersion() / 100) + "." + std::to_string(btGetVersion() % 100);
  char text[320];
  std::snprintf(text, sizeof text,
                "the cross-check's settings (docs/validation.md): double precision, %d solver iterations, margin %g "
                "m, %d box-plane multipoint iterations, no damping, no sleeping; servos: our law via addJointTorque",
                settings.solver_iterations, settings.collision_margin, settings.plane_iterations);
  out.settings = text;
  out.robot_steps = c.steps() * c.batch;
  std::vector<BulletEpisode> episodes;
  out.wall = timeRepetitions(
      c.repetitions,
      [&](int) {  // a fresh world per robot at rest in the zero pose, untimed
        episodes.clear();
        episodes.resize(c.batch);
        for (BulletEpisode& e : episodes) {
          e.robot = std::make_unique<peers::BulletModel>(c.robot.model, settings);
          e.robot->setState(c.robot.rest);
          e.cog0 = e.robot->centerOfMass();
        }
      },
      [&](int) { forEachRobot(c.batch, c.threads, [&](int i) { episodes[i].run(c, i); }); });
  DepthStats ground, self;
  for (BulletEpisode& e : episodes) {
    const engine::Vec3 d = e.robot->centerOfMass() - e.cog0;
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
