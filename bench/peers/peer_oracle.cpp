#include "peer_oracle.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <tbb/parallel_for.h>

#include "peer_engines.hpp"
#include "search/input_error.hpp"
#include "ubot/episode_engine.hpp"

namespace bench {

namespace {

class PeerEpisodeEngine final : public ubot::EpisodeEngine {
 public:
  explicit PeerEpisodeEngine(PeerSetup setup) : setup_(std::move(setup)) {}
  std::string name() const override { return setup_.engine; }

  std::vector<ubot::EpisodeResult> run(const ubot::Robot& r, const ubot::Controller& c, const std::vector<double>& genes,
                                       int count, const ubot::EpisodeSettings& s) const override {
    ubot::checkGeneRows(c, r, genes, count);
    const std::size_t G = ubot::geneRanges(c, r).size();
    std::vector<ubot::EpisodeResult> out(count);
    tbb::parallel_for(0, count, [&](int l) { out[l] = episode(r, c, genes.data() + l * G, s); });
    return out;
  }

 private:
  // One robot from rest. A failed robot keeps its last sample before the
  // failure for the samples after it (a peer may reset a failed state).
  ubot::EpisodeResult episode(const ubot::Robot& r, const ubot::Controller& c, const double* genes,
                              const ubot::EpisodeSettings& s) const {
    const double dt = r.model.options.dt;
    const long steps = std::lround(s.seconds / dt);
    const long per_sample = std::max(1L, std::lround(s.sample_period / dt));
    std::unique_ptr<PeerRobot> robot = setup_.make();
    const engine::Vec3 cog0 = robot->centerOfMass();
    std::vector<double> targets(r.model.numJoints());
    ubot::ControllerTargets controller(c, r);
    ubot::EpisodeResult e;
    DepthStats ground, self;
    double contacts = 0;
    for (long k = 0; k < steps; ++k) {
      if (!e.failed) {
        controller(genes, k * dt, targets.data());
        bool finite = true;  // as in ours: a target that is not a number fails the robot
        for (double x : targets) finite = finite && std::isfinite(x);
        if (finite) robot->step(targets.data());
        if (finite && robot->healthy()) {
          contacts += robot->countContacts(ground, self);
        } else {
          e.failed = true;
          e.failed_time = (finite ? k + 1 : k) * dt;
        }
      }
      if ((k + 1) % per_sample != 0) continue;
      if (e.failed) {
        e.cog.push_back(e.cog.empty() ? ubot::CogSample{0, 0} : e.cog.back());
      } else {
        const engine::Vec3 d = robot->centerOfMass() - cog0;
        e.cog.push_back({d.x(), d.y()});
      }
    }
    e.mean_contacts = steps > 0 ? contacts / steps : 0.0;
    return e;
  }

  PeerSetup setup_;
};

}  // namespace

const PeerEngine& builtPeer(const std::string& name, const std::string& option) {
  static const std::vector<PeerEngine> peers = peerEngines();
  std::string names;
  for (const PeerEngine& p : peers) {
    names += (names.empty() ? "" : ", ") + p.name;
    if (p.name != name) continue;
    if (!p.built) throw ubot::InputError(option + " " + name + ": not built into this ubot; " + p.how_to_get);
    return p;
  }
  throw ubot::InputError(option + " '" + name + "': allowed " + names);
}

std::shared_ptr<const ubot::EpisodeEngine> peerEpisodeEngine(const PeerEngine& p, const ubot::Robot& r) {
  return std::make_shared<PeerEpisodeEngine>(p.setup(r));
}

std::shared_ptr<const ubot::EpisodeEngine> peerEpisodeEngine(PeerSetup setup) {
  return std::make_shared<PeerEpisodeEngine>(std::move(setup));
}

void registerPeerEpisodeEngines() {
  for (const PeerEngine& p : peerEngines()) {
    const std::string name = p.name;
    ubot::registerEpisodeEngine(name, [name](const ubot::Robot& r) -> std::shared_ptr<const ubot::EpisodeEngine> {
      const PeerEngine& peer = builtPeer(name, "engine");
      try {
        return peerEpisodeEngine(peer, r);
      } catch (const std::invalid_argument& err) {  // Bullet: a model it cannot express
        throw ubot::InputError("engine " + name + ": " + err.what());
      } catch (const std::runtime_error& err) {  // MuJoCo: the exported model did not load
        throw ubot::InputError("engine " + name + ": " + err.what());
      }
    });
  }
}

}  // namespace bench
