#include "peer_engines.hpp"

namespace bench {

std::vector<PeerEngine> peerEngines() {
  std::vector<PeerEngine> out;
  PeerEngine mujoco{"mujoco", "MuJoCo", false,
                    "install it (Debian: libmujoco-dev) and re-run cmake (it looks for find_package(mujoco))", {}};
#ifdef UBOT_HAVE_MUJOCO
  mujoco.built = true;
  mujoco.run = runMujoco;
#endif
  out.push_back(mujoco);
  PeerEngine bullet{"bullet", "Bullet btMultiBody", false,
                    "install it (Debian: libbullet-dev) and re-run cmake (it looks for pkg-config bullet-float64)", {}};
#ifdef UBOT_HAVE_BULLET
  bullet.built = true;
  bullet.run = runBullet;
#endif
  out.push_back(bullet);
  return out;
}

}  // namespace bench
