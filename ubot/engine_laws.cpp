#include "ubot/engine_laws.hpp"

#include <algorithm>

namespace ubot {
namespace {

struct EngineLaw {
  const char* key;
  const char* value;
  bool engine::Options::*on;
};
constexpr EngineLaw kEngineLaws[] = {
    {"root_step", "com-follows-momentum", &engine::Options::com_follows_momentum},
    {"slip_onset", "breaking-force", &engine::Options::slip_onset_breaking_force},
    {"sliding_normal", "this-step", &engine::Options::sliding_friction_this_step},
    {"sliding_normal", "implicit", &engine::Options::sliding_friction_implicit},
    {"landing", "new-velocity", &engine::Options::landing_by_new_velocity},
};

}  // namespace

void recordEngineLaws(const engine::Options& o, nlohmann::json& episode) {
  for (const EngineLaw& law : kEngineLaws)
    if (o.*law.on) episode[law.key] = law.value;
}

std::vector<std::string> lawsNotRecorded(const nlohmann::json& record) {
  std::vector<std::string> keys;
  for (const EngineLaw& law : kEngineLaws)
    if (!(record.contains("episode") && record.at("episode").contains(law.key))) keys.push_back(law.key);
  return keys;
}

void switchLawsOff(engine::Options& o, const std::vector<std::string>& keys) {
  for (const EngineLaw& law : kEngineLaws)
    if (std::find(keys.begin(), keys.end(), law.key) != keys.end()) o.*law.on = false;
}

}  // namespace ubot
