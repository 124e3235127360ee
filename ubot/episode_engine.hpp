#pragma once
// The simulator behind an oracle: ours (engine/) unless another is named. A
// reference engine (MuJoCo, Bullet) is registered by the library that builds
// it (bench/peers) so that any result can be re-run in it with the same genes,
// controller, servo law, COG samples and failure rule; ubot itself knows no
// reference engine.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "episode.hpp"

namespace ubot {

inline constexpr const char* kOwnEngine = "ubot";

class EpisodeEngine {
 public:
  virtual ~EpisodeEngine() = default;
  virtual std::string name() const = 0;
  // As runEpisodes (genes checked the same way, one row per robot), for the
  // robot the engine was made for; every robot's result is the same whatever
  // the batch and the thread count.
  virtual std::vector<EpisodeResult> run(const Robot& r, const Controller& c, const std::vector<double>& genes,
                                         int count, const EpisodeSettings& s) const = 0;
};

// Makes the engine for one robot (a reference engine builds its model once
// here); throws InputError when it cannot (not built, or the robot uses what
// it cannot express).
using EpisodeEngineMaker = std::function<std::shared_ptr<const EpisodeEngine>(const Robot&)>;

// At start-up, before any oracle is made (not thread-safe). A name given twice
// keeps the last maker.
void registerEpisodeEngine(const std::string& name, EpisodeEngineMaker make);

// kOwnEngine first, then the registered names in the order they came.
std::vector<std::string> episodeEngineNames();

// nullptr for kOwnEngine; the registered engine otherwise (InputError if the
// robot's model asks for float lanes); InputError naming `what` (e.g.
// "--engine") and the allowed names for any other name.
std::shared_ptr<const EpisodeEngine> makeEpisodeEngine(const std::string& name, const Robot& r,
                                                       const std::string& what = "engine");

}  // namespace ubot
