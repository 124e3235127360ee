#pragma once
// The peers as the oracle's engine (ubot/episode_engine.hpp): `ubot sim
// --engine mujoco`, `ubot evolve --engine bullet`, ubot.Oracle(engine=...).
// The same episodes as `ubot bench --peers` (one simulation per robot, our
// servo law, the controller's targets every step) with the COG sampled as our
// episodes sample it.
namespace bench {

// Registers "mujoco" and "bullet" (a peer not built into this ubot still gets
// its name, and an InputError saying how to get it). Call once at start-up.
void registerPeerEpisodeEngines();

}  // namespace bench
