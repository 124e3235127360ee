#include "episode_engine.hpp"

#include <utility>

#include "search/input_error.hpp"

namespace ubot {

namespace {

struct Entry {
  std::string name;
  EpisodeEngineMaker make;
};

std::vector<Entry>& registry() {
  static std::vector<Entry> entries;
  return entries;
}

}  // namespace

void registerEpisodeEngine(const std::string& name, EpisodeEngineMaker make) {
  for (Entry& e : registry())
    if (e.name == name) {
      e.make = std::move(make);
      return;
    }
  registry().push_back({name, std::move(make)});
}

std::vector<std::string> episodeEngineNames() {
  std::vector<std::string> names{kOwnEngine};
  for (const Entry& e : registry()) names.push_back(e.name);
  return names;
}

std::shared_ptr<const EpisodeEngine> makeEpisodeEngine(const std::string& name, const Robot& r,
                                                       const std::string& what) {
  if (name == kOwnEngine) return nullptr;
  for (const Entry& e : registry())
    if (e.name == name) {
      if (r.model.options.precision != engine::Precision::Double)
        throw InputError(what + " " + name + ": a reference engine runs in double; float lanes are " + kOwnEngine +
                         "'s alone");
      return e.make(r);
    }
  std::string allowed;
  for (const std::string& n : episodeEngineNames()) allowed += (allowed.empty() ? "" : ", ") + n;
  throw InputError(what + " '" + name + "': allowed " + allowed);
}

}  // namespace ubot
