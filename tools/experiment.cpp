#include "experiment.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_files.hpp"
#include "ubot/catalogue.hpp"

#ifndef UBOT_VERSION
#define UBOT_VERSION "unknown"
#endif

namespace tools {
namespace {

using nlohmann::json;
namespace search = ubot::search;

[[noreturn]] void bad(const std::string& message) { throw ubot::InputError(message); }

template <class T>
void requireRange(const std::string& option, T value, T lo, T hi) {
  if (value < lo || value > hi)
    bad(option + " " + std::to_string(value) + ": allowed " + std::to_string(lo) + " .. " + std::to_string(hi));
}

std::string absolute(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

search::Algorithm algorithmFrom(const std::string& name) {
  if (name.empty()) bad("--algorithm is required; allowed: ob-pso, bsb-pso, spso, hybrid");
  try {
    return search::parse_algorithm(name);
  } catch (const std::invalid_argument&) {
    bad("--algorithm: unknown '" + name + "'; allowed: ob-pso, bsb-pso, spso, hybrid");
  }
}

}  // namespace

std::string fnv1a64Hex(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string readWholeFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) bad(what + " " + path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

search::Config Experiment::runConfig(std::size_t run) const {
  search::Config c = search;
  c.run = run;
  return c;
}

std::size_t Experiment::totalGenerations() const { return search::total_generations(search); }

Experiment resolveExperiment(const EvolveOptions& given) {
  Experiment e;
  EvolveOptions& o = e.options;
  o = given;
  const search::Algorithm algorithm = algorithmFrom(o.algorithm);
  const bool novelty = search::uses_novelty(algorithm);
  if (o.behaviour < 1 || o.behaviour > 4) bad("--behaviour " + std::to_string(o.behaviour) + ": allowed 1, 2, 3, 4");
  requireRange<long>("--particles", o.particles, novelty ? 2 : 1, 100000);
  requireRange<long>("--generations", o.generations, 1, 1000000);
  requireRange<long>("--runs", o.runs, 1, kMaxRuns);
  if (o.k != -1 && !novelty) bad("--k: only for --algorithm bsb-pso or hybrid (novelty search)");
  if (o.radius >= 0 && algorithm != search::Algorithm::spso) bad("--radius: only for --algorithm spso");
  if (o.novelty_generations != -1 && algorithm != search::Algorithm::hybrid)
    bad("--novelty-generations: only for --algorithm hybrid");

  search::Config& c = e.search;
  c.algorithm = algorithm;
  c.seed = o.seed;
  c.run = 0;
  c.generations = static_cast<std::size_t>(o.generations);
  c.pso.particles = static_cast<std::size_t>(o.particles);
  if (novelty) {
    if (o.k == -1) o.k = static_cast<long>(c.novelty.k);
    requireRange<long>("--k", o.k, 1, 100000);
    c.novelty.k = static_cast<std::size_t>(o.k);
  }
  if (algorithm == search::Algorithm::spso) {
    if (o.radius < 0) o.radius = c.species.radius;
    if (!(o.radius > 0 && std::isfinite(o.radius)))
      bad("--radius " + std::to_string(o.radius) + ": allowed > 0 (normalised gene space, each gene in [0, 1])");
    c.species.radius = o.radius;
  }
  if (algorithm == search::Algorithm::hybrid) {
    if (o.novelty_generations == -1) o.novelty_generations = o.generations / 2;
    requireRange<long>("--novelty-generations", o.novelty_generations, 0, o.generations);
    c.hybrid.novelty_generations = static_cast<std::size_t>(o.novelty_generations);
    c.hybrid.objective_generations = static_cast<std::size_t>(o.generations - o.novelty_generations);
  }
  try {
    search::validate(c);
  } catch (const std::invalid_argument& err) {
    bad(std::string("search configuration: ") + err.what());
  }

  o.module_file = absolute(o.module_file.empty() ? ubot::defaultModuleFile() : o.module_file);
  e.module_path = o.module_file;
  e.module_hash = fnv1a64Hex(readWholeFile(e.module_path, "--module"));
  const ubot::ModuleDescription d = ubot::loadModuleDescription(e.module_path);
  if (o.seconds < 0) o.seconds = d.episode_seconds;
  if (!(o.seconds >= d.sample_period && o.seconds <= 3600))
    bad("--seconds " + std::to_string(o.seconds) + ": allowed " + std::to_string(d.sample_period) +
        " (the module file's sample period) .. 3600");

  ubot::Robot robot = ubot::buildNamedRobot(d, o.robot);
  if (!robot.config.file.empty()) {
    e.robot_file = absolute(robot.config.file);
    e.robot_hash = fnv1a64Hex(readWholeFile(e.robot_file, "--robot"));
  }
  const ubot::ControllerType controller =
      o.controller.empty() ? robot.config.controller : ubot::parseController(o.controller);
  o.controller = ubot::controllerName(controller);
  e.oracle = std::make_unique<ubot::FitnessOracle>(std::move(robot), controller,
                                                   ubot::EpisodeSettings{o.seconds, d.sample_period});
  e.behaviour = o.behaviour;
  e.behaviour_dim = static_cast<std::size_t>(ubot::behaviourSize(o.behaviour, e.oracle->samples()));
  return e;
}

json givenOptionsJson(const EvolveOptions& o) {
  // null: a parameter the algorithm does not use.
  const auto orNull = [](auto value, bool unused) { return unused ? json(nullptr) : json(value); };
  return json{{"robot", o.robot},
              {"controller", o.controller},
              {"algorithm", o.algorithm},
              {"behaviour", o.behaviour},
              {"particles", o.particles},
              {"generations", o.generations},
              {"runs", o.runs},
              {"seed", o.seed},
              {"k", orNull(o.k, o.k == -1)},
              {"radius", orNull(o.radius, o.radius < 0)},
              {"novelty-generations", orNull(o.novelty_generations, o.novelty_generations == -1)},
              {"seconds", o.seconds},
              {"module", o.module_file.empty() ? std::string() : absolute(o.module_file)}};
}

EvolveOptions optionsFromJson(const json& j, const std::string& file) {
  EvolveOptions o;
  try {
    o.robot = j.at("robot").get<std::string>();
    o.controller = j.at("controller").get<std::string>();
    o.algorithm = j.at("algorithm").get<std::string>();
    o.behaviour = j.at("behaviour").get<int>();
    o.particles = j.at("particles").get<long>();
    o.generations = j.at("generations").get<long>();
    o.runs = j.at("runs").get<long>();
    o.seed = j.at("seed").get<std::uint64_t>();
    o.k = j.at("k").is_null() ? -1 : j.at("k").get<long>();
    o.radius = j.at("radius").is_null() ? -1.0 : j.at("radius").get<double>();
    o.novelty_generations = j.at("novelty-generations").is_null() ? -1 : j.at("novelty-generations").get<long>();
    o.seconds = j.at("seconds").get<double>();
    o.module_file = j.at("module").get<std::string>();
  } catch (const json::exception& err) {
    bad(file + ": field 'options' is not what ubot evolve writes: " + err.what());
  }
  return o;
}

json experimentJson(const Experiment& e) {
  const EvolveOptions& o = e.options;
  const ubot::FitnessOracle& oracle = *e.oracle;
  json genes = json::array();
  for (const ubot::GeneRange& g : oracle.geneRanges()) genes.push_back({{"name", g.name}, {"lo", g.lo}, {"hi", g.hi}});
  static const char* kBehaviourNames[] = {"centre trajectory", "speed projection", "end position", "distance"};
  json runs = json::array();
  for (std::size_t r = 0; r < static_cast<std::size_t>(o.runs); ++r) {
    const RunFiles f = runFiles("", r);
    runs.push_back({{"run", r},
                    {"seed", o.seed},
                    {"rng", "mt19937_64 seeded with seed_seq{lo32(seed), hi32(seed), lo32(run), hi32(run)}"},
                    {"state", f.state},
                    {"generations", f.generations},
                    {"results", f.results}});
  }
  json options = givenOptionsJson(o);
  options["module"] = o.module_file;
  return json{
      {"format", kExperimentFormat},
      {"version", kExperimentVersion},
      {"ubot_version", UBOT_VERSION},
      {"options", options},
      {"robot",
       {{"name", oracle.robot().name},
        {"modules", oracle.robot().modules},
        {"file", e.robot_file},
        {"file_fnv1a64", e.robot_hash}}},
      {"controller", ubot::controllerName(oracle.controller())},
      {"genes", genes},
      {"module_file", {{"path", e.module_path}, {"fnv1a64", e.module_hash}}},
      {"episode",
       {{"seconds", oracle.settings().seconds},
        {"sample_period", oracle.settings().sample_period},
        {"samples", oracle.samples()},
        {"dt", oracle.robot().model.options.dt}}},
      {"behaviour", {{"index", e.behaviour}, {"name", kBehaviourNames[e.behaviour - 1]}, {"dimension", e.behaviour_dim}}},
      {"objective", "distance (m) between the COG at t = 0 and at the end of the episode; larger is better"},
      {"search", search::config_to_json(e.search)},
      {"generations_per_run", e.totalGenerations()},
      {"runs", runs},
  };
}

}  // namespace tools
