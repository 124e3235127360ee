// Config ↔ JSON. Strict on read: a misspelt key is an error, not a silent
// default, because a typo in an experiment file would otherwise go unnoticed.
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "search/config.hpp"

namespace ubot::search {
namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + ": " + what);
}

std::string join(std::initializer_list<const char*> keys) {
  std::string out;
  for (const char* key : keys) {
    if (!out.empty()) out += ", ";
    out += key;
  }
  return out;
}

// Throws unless json is an object whose keys are all in `allowed`.
void checkObject(const json& object, const std::string& where,
                  std::initializer_list<const char*> allowed) {
  if (!object.is_object()) bad(where.empty() ? "config" : where, "must be a JSON object");
  for (const auto& item : object.items()) {
    bool known = false;
    for (const char* key : allowed) known = known || item.key() == key;
    if (!known)
      bad((where.empty() ? "" : where + ".") + item.key(),
          "unknown key; allowed keys: " + join(allowed));
  }
}

std::string fieldName(const std::string& where, const char* key) {
  return where.empty() ? std::string(key) : where + "." + key;
}

void read(const json& object, const std::string& where, const char* key, double& out) {
  if (!object.contains(key)) return;
  const json& value = object.at(key);
  if (!value.is_number()) bad(fieldName(where, key), "must be a number");
  out = value.get<double>();
}

void read(const json& object, const std::string& where, const char* key, std::uint64_t& out) {
  if (!object.contains(key)) return;
  const json& value = object.at(key);
  if (!value.is_number_unsigned()) bad(fieldName(where, key), "must be a non-negative integer");
  out = value.get<std::uint64_t>();
}

template <class T>
void readArray(const json& object, const std::string& where, const char* key, std::vector<T>& out) {
  if (!object.contains(key)) return;
  const json& value = object.at(key);
  if (!value.is_array()) bad(fieldName(where, key), "must be an array");
  out.clear();
  for (std::size_t i = 0; i < value.size(); ++i) {
    const json& item = value[i];
    const std::string field = fieldName(where, key) + "[" + std::to_string(i) + "]";
    if constexpr (std::is_same_v<T, double>) {
      if (!item.is_number()) bad(field, "must be a number");
      out.push_back(item.get<double>());
    } else {
      if (!item.is_number_unsigned()) bad(field, "must be a non-negative integer");
      out.push_back(static_cast<T>(item.get<std::uint64_t>()));
    }
  }
}

#if SIZE_MAX != UINT64_MAX
void read(const json& object, const std::string& where, const char* key, std::size_t& out) {
  std::uint64_t wide = out;
  read(object, where, key, wide);
  out = static_cast<std::size_t>(wide);
}
#endif

}  // namespace

json configToJson(const Config& config) {
  const PsoParams& p = config.pso;
  const NoveltyParams& n = config.novelty;
  json out{
      {"algorithm", std::string(to_string(config.algorithm))},
      {"seed", config.seed},
      {"run", config.run},
      {"stream", config.stream},
      {"generations", config.generations},
      {"pso",
       {{"particles", p.particles},
        {"inertia", p.inertia},
        {"cognitive", p.cognitive},
        {"social", p.social},
        {"velocity_fraction", p.velocity_fraction}}},
      {"novelty",
       {{"rule", std::string(to_string(n.rule))},
        {"k", n.k},
        {"initial_threshold", n.initial_threshold},
        {"window_evaluations", n.window_evaluations},
        {"stall_windows", n.stall_windows},
        {"stall_generations", n.stall_generations},
        {"lower_factor", n.lower_factor},
        {"add_limit", n.add_limit},
        {"raise_factor", n.raise_factor},
        {"threshold_floor", n.threshold_floor},
        {"random_add_probability", n.random_add_probability}}},
      {"species", {{"radius", config.species.radius}, {"radius_fraction", config.species.radius_fraction}}},
      {"hybrid",
       {{"novelty_generations", config.hybrid.novelty_generations},
        {"objective_generations", config.hybrid.objective_generations}}},
  };
  // Only MAP-Elites writes its section, so the other algorithms' files are
  // what they were before it existed.
  if (config.algorithm == Algorithm::map_elites) {
    const MapElitesParams& m = config.map_elites;
    out["map_elites"] = {{"grid", m.grid},           {"lower", m.lower},
                         {"upper", m.upper},         {"iso_sigma", m.iso_sigma},
                         {"line_sigma", m.line_sigma}, {"qd_offset", m.qd_offset}};
  }
  return out;
}

Config configFromJson(const json& j) {
  Config c;
  checkObject(j, "",
              {"algorithm", "seed", "run", "stream", "generations", "pso", "novelty", "species", "hybrid", "map_elites"});
  if (j.contains("algorithm")) {
    if (!j.at("algorithm").is_string()) bad("algorithm", "must be a string");
    c.algorithm = parseAlgorithm(j.at("algorithm").get<std::string>());
  }
  read(j, "", "seed", c.seed);
  read(j, "", "run", c.run);
  read(j, "", "stream", c.stream);
  read(j, "", "generations", c.generations);

  if (j.contains("pso")) {
    const json& s = j.at("pso");
    checkObject(s, "pso", {"particles", "inertia", "cognitive", "social", "velocity_fraction"});
    read(s, "pso", "particles", c.pso.particles);
    read(s, "pso", "inertia", c.pso.inertia);
    read(s, "pso", "cognitive", c.pso.cognitive);
    read(s, "pso", "social", c.pso.social);
    read(s, "pso", "velocity_fraction", c.pso.velocity_fraction);
  }
  if (j.contains("novelty")) {
    const json& s = j.at("novelty");
    checkObject(s, "novelty", {"rule", "k", "initial_threshold", "window_evaluations", "stall_windows",
                                "stall_generations", "lower_factor", "add_limit", "raise_factor",
                                "threshold_floor", "random_add_probability"});
    if (s.contains("rule")) {
      if (!s.at("rule").is_string()) bad("novelty.rule", "must be a string");
      c.novelty.rule = parseNoveltyRule(s.at("rule").get<std::string>());
    }
    read(s, "novelty", "k", c.novelty.k);
    read(s, "novelty", "initial_threshold", c.novelty.initial_threshold);
    read(s, "novelty", "window_evaluations", c.novelty.window_evaluations);
    read(s, "novelty", "stall_windows", c.novelty.stall_windows);
    read(s, "novelty", "stall_generations", c.novelty.stall_generations);
    read(s, "novelty", "lower_factor", c.novelty.lower_factor);
    read(s, "novelty", "add_limit", c.novelty.add_limit);
    read(s, "novelty", "raise_factor", c.novelty.raise_factor);
    read(s, "novelty", "threshold_floor", c.novelty.threshold_floor);
    read(s, "novelty", "random_add_probability", c.novelty.random_add_probability);
  }
  if (j.contains("species")) {
    const json& s = j.at("species");
    checkObject(s, "species", {"radius", "radius_fraction"});
    read(s, "species", "radius", c.species.radius);
    read(s, "species", "radius_fraction", c.species.radius_fraction);
  }
  if (j.contains("hybrid")) {
    const json& s = j.at("hybrid");
    checkObject(s, "hybrid", {"novelty_generations", "objective_generations"});
    read(s, "hybrid", "novelty_generations", c.hybrid.novelty_generations);
    read(s, "hybrid", "objective_generations", c.hybrid.objective_generations);
  }
  if (j.contains("map_elites")) {
    const json& s = j.at("map_elites");
    checkObject(s, "map_elites", {"grid", "lower", "upper", "iso_sigma", "line_sigma", "qd_offset"});
    readArray(s, "map_elites", "grid", c.map_elites.grid);
    readArray(s, "map_elites", "lower", c.map_elites.lower);
    readArray(s, "map_elites", "upper", c.map_elites.upper);
    read(s, "map_elites", "iso_sigma", c.map_elites.iso_sigma);
    read(s, "map_elites", "line_sigma", c.map_elites.line_sigma);
    read(s, "map_elites", "qd_offset", c.map_elites.qd_offset);
  }
  validate(c);
  return c;
}

}  // namespace ubot::search
