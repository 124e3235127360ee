#include "peer_engines.hpp"

namespace bench {

namespace {

using Runner = EngineResult (*)(const BenchCase&);
using Setup = PeerSetup (*)(const ubot::Robot&);
using Variants = std::vector<PeerVariant> (*)();

// Each peer's runner and setup, or none when CMake did not find it.
#ifdef UBOT_HAVE_MUJOCO
constexpr Runner kMujoco = runMujoco;
const Setup kMujocoSetup = [](const ubot::Robot& r) { return mujocoSetup(r); };
constexpr Variants kMujocoVariants = mujocoVariants;
#else
constexpr Runner kMujoco = nullptr;
constexpr Setup kMujocoSetup = nullptr;
constexpr Variants kMujocoVariants = nullptr;
#endif
#ifdef UBOT_HAVE_BULLET
constexpr Runner kBullet = runBullet;
constexpr Setup kBulletSetup = bulletSetup;
constexpr Variants kBulletVariants = bulletVariants;
#else
constexpr Runner kBullet = nullptr;
constexpr Setup kBulletSetup = nullptr;
constexpr Variants kBulletVariants = nullptr;
#endif

// Null pointers make empty std::functions: the peer is not built.
PeerEngine peer(const char* name, const char* label, Runner run, Setup setup, Variants variants,
               const char* how_to_get) {
  PeerEngine p{name, label, run != nullptr, how_to_get, {}, {}, {}};
  if (run != nullptr) p.run = run;
  if (setup != nullptr) p.setup = setup;
  if (variants != nullptr) p.variants = variants();
  return p;
}

}  // namespace

std::vector<PeerEngine> peerEngines() {
  return {peer("mujoco", "MuJoCo", kMujoco, kMujocoSetup, kMujocoVariants,
               "install it (Debian: libmujoco-dev) and re-run cmake (it looks for find_package(mujoco))"),
          peer("bullet", "Bullet btMultiBody", kBullet, kBulletSetup, kBulletVariants,
               "install it (Debian: libbullet-dev) and re-run cmake (it looks for pkg-config bullet-float64)")};
}

}  // namespace bench
