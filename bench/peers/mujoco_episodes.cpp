// MuJoCo's side of `ubot bench --peers`: one mjData per robot on one shared mjModel.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mujoco_model.hpp"
#include "peer_engines.hpp"
#include "peer_episodes.hpp"

namespace bench {

namespace {

class MujocoPeer final : public PeerRobot {
 public:
  explicit MujocoPeer(std::shared_ptr<const peers::MujocoModel> m) : model_(std::move(m)), robot_(*model_) {}
  void step(const double* targets) override { robot_.step(targets); }
  bool healthy() const override { return robot_.healthy(); }
  engine::Vec3 centerOfMass() override { return robot_.centerOfMass(); }

  // MuJoCo's contacts (d->contact: those within the margin); a negative
  // distance is a depth, on the ground when either geom is the ground plane.
  int countContacts(DepthStats& ground, DepthStats& self) override {
    const mjData* d = robot_.data();
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& ct = d->contact[i];
      if (ct.dist >= 0) continue;
      const bool on_ground = ct.geom1 == model_->groundGeom() || ct.geom2 == model_->groundGeom();
      (on_ground ? ground : self).add(-ct.dist);
    }
    return d->ncon;
  }

 private:
  std::shared_ptr<const peers::MujocoModel> model_;  // shared by the batch's robots, read-only
  peers::MujocoRobot robot_;
};

peers::MujocoSettings withTimeconst(double timeconst) {
  peers::MujocoSettings s;
  s.contact_timeconst = s.limit_timeconst = timeconst;
  return s;
}

PeerSetup setupWith(const ubot::Robot& r, const peers::MujocoSettings& settings) {
  auto model = std::make_shared<const peers::MujocoModel>(r, settings);
  return {"mujoco", peers::mujocoVersion(), peers::describe(settings),
          [model] { return std::make_unique<MujocoPeer>(model); }};
}

PeerVariant variant(std::string name, peers::MujocoSettings s) {
  return {std::move(name), [s](const ubot::Robot& r) { return setupWith(r, s); }};
}

}  // namespace

PeerSetup mujocoSetup(const ubot::Robot& r, double timeconst) { return setupWith(r, withTimeconst(timeconst)); }

// Why these: docs/reference-spread.md.
std::vector<PeerVariant> mujocoVariants() {
  return {variant("elliptic cones", {.elliptic_cones = true}),
          variant("elliptic cones, impratio 10", {.elliptic_cones = true, .impratio = 10}),
          variant("noslip, 10 iterations", {.noslip_iterations = 10}),
          variant("solref 2 ms", withTimeconst(0.002)),
          variant("solref 10 ms", withTimeconst(0.01)),
          variant("RK4 integrator", {.rk4 = true})};
}

EngineResult runMujoco(const BenchCase& c) {
  const peers::MujocoSettings settings = withTimeconst(c.mujoco_timeconst);
  EngineResult out = runPeerEpisodes(c, mujocoSetup(c.robot, c.mujoco_timeconst));
  // The figure to set beside our 7.4 um: the module's box at rest.
  out.resting_box_depth = peers::mujocoRestingBoxDepth(c.robot.model.options, c.box_mass, c.box_size, settings);
  return out;
}

}  // namespace bench
