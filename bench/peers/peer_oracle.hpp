#pragma once
// The peers as the oracle's engine (ubot/episode_engine.hpp): `ubot sim
// --engine mujoco`, `ubot evolve --engine bullet`, ubot.Oracle(engine=...).
// The same episodes as `ubot bench --peers` (one simulation per robot, our
// servo law, the controller's targets every step) with the COG sampled as our
// episodes sample it.
#include <memory>
#include <string>

#include "peer_engines.hpp"
#include "ubot/episode_engine.hpp"

namespace bench {

// The peer of this name, built into this ubot; InputError naming `option`
// (e.g. "--reference") and the peers, or saying how to get a missing one.
const PeerEngine& builtPeer(const std::string& name, const std::string& option);

// Peer p (built) as the episode engine of robot r.
std::shared_ptr<const ubot::EpisodeEngine> peerEpisodeEngine(const PeerEngine& p, const ubot::Robot& r);
// ... and robots of any setup of a peer (a variant's, PeerEngine::variants).
std::shared_ptr<const ubot::EpisodeEngine> peerEpisodeEngine(PeerSetup setup);

// Registers "mujoco" and "bullet" (a peer not built into this ubot still gets
// its name, and an InputError saying how to get it). Call once at start-up.
void registerPeerEpisodeEngines();

}  // namespace bench
