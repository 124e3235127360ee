#pragma once
// The peer engines of `ubot bench --peers`: which were built, how to get the
// missing ones, and how each runs a bench case (the same robots, genes,
// controllers and episodes as ours).
#include <functional>
#include <string>
#include <vector>

#include "bench/bench_case.hpp"
#include "peer_episodes.hpp"

namespace bench {

// Another setting of a peer that a careful user might as well have chosen:
// the spread of its own rankings over such settings (docs/reference-spread.md).
struct PeerVariant {
  std::string name;                                     // what differs from the bench's settings, e.g. "elliptic cones"
  std::function<PeerSetup(const ubot::Robot&)> setup;  // its robots
};

struct PeerEngine {
  std::string name;        // "mujoco", "bullet"
  std::string label;       // for people: "MuJoCo", "Bullet btMultiBody"
  bool built = false;
  std::string how_to_get;  // when not built: the Debian package and what to re-run
  std::function<EngineResult(const BenchCase&)> run;  // empty when not built
  std::function<PeerSetup(const ubot::Robot&)> setup;  // its robots with the bench's settings; empty when not built
  std::vector<PeerVariant> variants;                    // empty when not built
};

// Every peer, built or not, in the order the bench runs them.
std::vector<PeerEngine> peerEngines();

// Each peer's episodes: one simulation per robot (its own mjData or Bullet
// world), robots split across threads. Only in builds with that peer.
EngineResult runMujoco(const BenchCase& c);
EngineResult runBullet(const BenchCase& c);
// How each peer makes this robot: MuJoCo with solref time constant
// `timeconst` (s) on contacts and limits, Bullet with the cross-check's
// settings. Throws what the peer's model throws.
PeerSetup mujocoSetup(const ubot::Robot& r, double timeconst = 0.004);
PeerSetup bulletSetup(const ubot::Robot& r);
// Each peer's variants, one setting changed from the bench's each.
std::vector<PeerVariant> mujocoVariants();
std::vector<PeerVariant> bulletVariants();

}  // namespace bench
