// Bullet's side of `ubot bench --peers`: the cross-check's BulletModel, one
// world per robot, with the cross-check's settings (docs/validation.md).
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "bullet_model.hpp"
#include "peer_engines.hpp"
#include "peer_episodes.hpp"

namespace bench {

namespace {

class BulletPeer final : public PeerRobot {
 public:
  BulletPeer(const ubot::Robot& r, const peers::BulletSettings& s) : bullet_(r.model, s) { bullet_.setState(r.rest); }
  void step(const double* targets) override { bullet_.step(targets); }
  bool healthy() const override { return bullet_.healthy(); }
  engine::Vec3 centerOfMass() override { return bullet_.centerOfMass(); }

  // Every point of every manifold; those inside the other shape give a depth.
  // A manifold with a body that is not one of the robot's links is against the ground.
  int countContacts(DepthStats& ground, DepthStats& self) override {
    btDispatcher& d = *bullet_.world().getDispatcher();
    for (int k = 0; k < d.getNumManifolds(); ++k) {
      const btPersistentManifold& pm = *d.getManifoldByIndexInternal(k);
      const bool on_ground = btMultiBodyLinkCollider::upcast(pm.getBody0()) == nullptr ||
                             btMultiBodyLinkCollider::upcast(pm.getBody1()) == nullptr;
      for (int i = 0; i < pm.getNumContacts(); ++i) {
        const double dist = pm.getContactPoint(i).getDistance();
        if (dist < 0) (on_ground ? ground : self).add(-dist);
      }
    }
    return bullet_.contactPoints();
  }

 private:
  peers::BulletModel bullet_;
};

}  // namespace

namespace {

PeerSetup setupWith(const ubot::Robot& r, const peers::BulletSettings& settings) {
  char text[320];
  std::snprintf(text, sizeof text,
                "the cross-check's settings (docs/validation.md): double precision, %d solver iterations, margin %g "
                "m, %d box-plane multipoint iterations, no damping, no sleeping; servos: our law via addJointTorque",
                settings.solver_iterations, settings.collision_margin, settings.plane_iterations);
  const std::string version = std::to_string(btGetVersion() / 100) + "." + std::to_string(btGetVersion() % 100);
  // The maker keeps its own copy of the robot: the setup may outlive the caller's.
  return {"bullet", version, text, [r, settings] { return std::make_unique<BulletPeer>(r, settings); }};
}

PeerVariant variant(std::string name, peers::BulletSettings s) {
  return {std::move(name), [s](const ubot::Robot& r) { return setupWith(r, s); }};
}

}  // namespace

PeerSetup bulletSetup(const ubot::Robot& r) { return setupWith(r, peers::BulletSettings{}); }

// Bullet's own defaults for the two settings the cross-check changed for
// its box cases (docs/validation.md, "Bullet settings"), and a harder
// contact error reduction; why: docs/reference-spread.md. (A random solver
// order, SOLVER_RANDMIZE_ORDER, left a worm-2 gait as it was, to the bit.)
std::vector<PeerVariant> bulletVariants() {
  return {variant("10 solver iterations", {.solver_iterations = 10}),
          variant("box-plane points as Bullet adds them", {.plane_iterations = 1, .plane_threshold = 0}),
          variant("contact ERP 0.8", {.contact_erp = 0.8}),
          // Ground contacts as compliant as ours (the shipped module file's
          // k and c): the one variant that changes Bullet's contact law.
          variant("compliant ground, 1e5 N/m, 2000 N s/m", {.ground_stiffness = 1e5, .ground_damping = 2000})};
}

EngineResult runBullet(const BenchCase& c) { return runPeerEpisodes(c, bulletSetup(c.robot)); }

}  // namespace bench
