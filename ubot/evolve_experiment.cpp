#include "ubot/evolve_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <type_traits>

#include "search/file_io.hpp"
#include "search/json_integer.hpp"
#include "search/run_files.hpp"
#include "ubot/catalogue.hpp"
#include "ubot/engine_laws.hpp"
#include "ubot/map_elites_options.hpp"
#include "ubot/oracle_problem.hpp"
#include "ubot/precision.hpp"

#ifndef UBOT_VERSION
#define UBOT_VERSION "unknown"
#endif

namespace ubot {
namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& message) { throw InputError(message); }

template <class T>
void requireRange(const std::string& option, T value, T lo, T hi) {
  if (value < lo || value > hi)
    bad(option + " " + std::to_string(value) + ": allowed " + std::to_string(lo) + " .. " + std::to_string(hi));
}

void validateSearch(const search::Config& c) {
  try {
    search::validate(c);
  } catch (const std::invalid_argument& err) {
    bad(std::string("search configuration: ") + err.what());
  }
}

std::string absolute(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

constexpr const char* kAlgorithms = "ob-pso, bsb-pso, spso, hybrid, random, map-elites";

search::Algorithm algorithmFrom(const std::string& name) {
  if (name.empty()) bad(std::string("--algorithm is required; allowed: ") + kAlgorithms);
  try {
    return search::parseAlgorithm(name);
  } catch (const std::invalid_argument&) {
    bad("--algorithm: unknown '" + name + "'; allowed: " + kAlgorithms);
  }
}

// The options only MAP-Elites has: recorded in experiment.json for it alone,
// so that the other algorithms' records are what they were before it.
constexpr const char* kMapElitesOptions[] = {"grid", "grid-bounds", "iso-sigma", "line-sigma"};

// experiment.json's ubot fields (the search adds its own: experimentRecord).
json description(const Experiment& e) {
  const EvolveOptions& o = e.options;
  const FitnessOracle& oracle = *e.oracle;
  json genes = json::array();
  for (const GeneRange& g : oracle.geneRanges()) genes.push_back({{"name", g.name}, {"lo", g.lo}, {"hi", g.hi}, {"periodic", g.periodic}});
  static const char* kBehaviourNames[] = {"centre trajectory", "speed projection", "end position", "distance"};
  json options = givenOptionsJson(o);
  options["module"] = o.module_file;
  // A double experiment's record is what it was before float lanes existed.
  const bool in_float = oracle.robot().model.options.precision == engine::Precision::Float;
  if (!in_float) options.erase("precision");
  const bool in_reference = oracle.engineName() != kOwnEngine;
  if (!in_reference) options.erase("engine");
  if (e.plan.search.algorithm != search::Algorithm::map_elites)
    for (const char* name : kMapElitesOptions) options.erase(name);
  json record{
      {"ubot_version", UBOT_VERSION},
      {"options", options},
      {"robot",
       {{"name", oracle.robot().name},
        {"modules", oracle.robot().modules},
        {"file", e.robot_file},
        {"file_fnv1a64", e.robot_hash}}},
      {"controller", controllerName(oracle.controller())},
      {"genes", genes},
      {"module_file", {{"path", e.module_path}, {"fnv1a64", e.module_hash}}},
      {"episode",
       {{"seconds", oracle.settings().seconds},
        {"sample_period", oracle.settings().sample_period},
        {"samples", oracle.samples()},
        {"dt", oracle.robot().model.options.dt}}},
      {"behaviour", {{"index", e.behaviour}, {"name", kBehaviourNames[e.behaviour - 1]}}},
      {"objective", "distance (m) between the COG at t = 0 and at the end of the episode; larger is better"},
  };
  if (in_float) record["episode"]["precision"] = "float";
  if (in_reference) record["episode"]["engine"] = oracle.engineName();
  recordEngineLaws(oracle.robot().model.options, record["episode"]);
  return record;
}

}  // namespace

Experiment resolveExperiment(const EvolveOptions& given) {
  Experiment e;
  EvolveOptions& o = e.options;
  o = given;
  const search::Algorithm algorithm = algorithmFrom(o.algorithm);
  const bool novelty = search::usesNovelty(algorithm);
  if (o.behaviour < 1 || o.behaviour > 4) bad("--behaviour " + std::to_string(o.behaviour) + ": allowed 1, 2, 3, 4");
  requireRange<long>("--particles", o.particles, novelty ? 2 : 1, static_cast<long>(search::kMaxParticles));
  requireRange<long>("--generations", o.generations, 1, 1000000);
  requireRange<long>("--runs", o.runs, 1, static_cast<long>(search::kMaxRuns));
  // A value given on the command line is checked as given: -1 there is an
  // error, not the default it stands for in the struct.
  const auto gave = [&](const char* name) {
    return std::find(o.given.begin(), o.given.end(), name) != o.given.end();
  };
  const bool gave_k = gave("k"), gave_radius = gave("radius"), gave_split = gave("novelty-generations");
  if ((gave_k || o.k != -1) && !novelty) bad("--k: only for --algorithm bsb-pso or hybrid (novelty search)");
  if ((gave_radius || o.radius >= 0) && algorithm != search::Algorithm::spso) bad("--radius: only for --algorithm spso");
  if ((gave_split || o.novelty_generations != -1) && algorithm != search::Algorithm::hybrid)
    bad("--novelty-generations: only for --algorithm hybrid");
  const bool map_elites = algorithm == search::Algorithm::map_elites;
  if (!map_elites) {
    const bool set[] = {!o.grid.empty(), !o.grid_bounds.empty(), o.iso_sigma != -1, o.line_sigma != -1};
    for (std::size_t i = 0; i < std::size(kMapElitesOptions); ++i)
      if (gave(kMapElitesOptions[i]) || set[i])
        bad("--" + std::string(kMapElitesOptions[i]) + ": only for --algorithm map-elites");
  }

  search::Config& c = e.plan.search;
  c.algorithm = algorithm;
  c.seed = o.seed;
  // Each algorithm (and, for novelty, each behaviour) draws its own runs, so
  // experiments that share --seed are independent samples, as the unpaired
  // tests of `ubot stats` assume (docs/search.md, "Random numbers").
  c.stream = search::fnv1a64(o.algorithm +
                             (novelty || map_elites ? "/behaviour " + std::to_string(o.behaviour) : ""));
  c.run = 0;
  c.generations = static_cast<std::size_t>(o.generations);
  c.pso.particles = static_cast<std::size_t>(o.particles);
  if (novelty) {
    if (o.k == -1 && !gave_k) o.k = static_cast<long>(c.novelty.k);
    requireRange<long>("--k", o.k, 1, 100000);
    c.novelty.k = static_cast<std::size_t>(o.k);
  }
  if (algorithm == search::Algorithm::spso) {
    if (o.radius < 0 && !gave_radius) o.radius = c.species.radius;  // 0: the search's automatic radius
    if (!(o.radius >= 0 && std::isfinite(o.radius)))
      bad("--radius " + std::to_string(o.radius) +
          ": allowed >= 0 (normalised gene space, each gene in [0, 1]; 0: a tenth of its diameter, 0.1 × √genes)");
    c.species.radius = o.radius;
  }
  if (algorithm == search::Algorithm::hybrid) {
    if (o.novelty_generations == -1 && !gave_split) o.novelty_generations = o.generations / 2;
    requireRange<long>("--novelty-generations", o.novelty_generations, 0, o.generations);
    c.hybrid.novelty_generations = static_cast<std::size_t>(o.novelty_generations);
    c.hybrid.objective_generations = static_cast<std::size_t>(o.generations - o.novelty_generations);
  }
  // MAP-Elites' grid needs the behaviour's dimension, which the episode
  // gives: it is checked once the oracle is built.
  if (!map_elites) validateSearch(c);

  o.module_file = absolute(o.module_file.empty() ? defaultModuleFile() : o.module_file);
  e.module_path = o.module_file;
  e.module_hash = search::fnv1a64Hex(search::readWholeFile(e.module_path, "--module"));
  const ModuleDescription d = loadModuleDescription(e.module_path);
  if (o.seconds < 0 && !gave("seconds")) o.seconds = d.episode_seconds;
  if (!(o.seconds >= d.sample_period && o.seconds <= 3600))
    bad("--seconds " + std::to_string(o.seconds) + ": allowed " + std::to_string(d.sample_period) +
        " (the module file's sample period) .. 3600");

  Robot robot = buildNamedRobot(d, o.robot);
  robot.model.options.precision = parsePrecision(o.precision, "--precision");
  switchLawsOff(robot.model.options, o.laws_off);
  if (!robot.config.file.empty()) {
    e.robot_file = absolute(robot.config.file);
    e.robot_hash = search::fnv1a64Hex(search::readWholeFile(e.robot_file, "--robot"));
  }
  const Controller controller =
      o.controller.empty() ? robot.config.controller : parseController(o.controller);
  o.controller = controllerName(controller);
  std::shared_ptr<const EpisodeEngine> engine = makeEpisodeEngine(o.engine, robot, "--engine");
  e.oracle = std::make_unique<FitnessOracle>(std::move(robot), controller, EpisodeSettings{o.seconds, d.sample_period},
                                             std::move(engine));
  e.behaviour = o.behaviour;
  e.plan.runs = static_cast<std::size_t>(o.runs);
  for (const GeneRange& g : e.oracle->geneRanges()) e.plan.layout.gene_names.push_back(g.name);
  e.plan.layout.behaviour_dim = static_cast<std::size_t>(behaviourSize(o.behaviour, e.oracle->samples()));
  e.plan.layout.descriptor_names = OracleProblem(*e.oracle, e.behaviour).descriptorNames();
  if (map_elites) {
    const std::size_t dim = e.plan.layout.behaviour_dim;
    readGrid(o.grid, dim, o.behaviour, c.map_elites);
    readGridBounds(o.grid_bounds, dim, o.behaviour, c.map_elites);
    if (o.grid.empty() && !gave("grid")) o.grid = gridText(c.map_elites);
    if (o.iso_sigma == -1 && !gave("iso-sigma")) o.iso_sigma = c.map_elites.iso_sigma;
    if (o.line_sigma == -1 && !gave("line-sigma")) o.line_sigma = c.map_elites.line_sigma;
    for (const auto& [name, value] : {std::pair{"--iso-sigma", o.iso_sigma}, std::pair{"--line-sigma", o.line_sigma}})
      if (!(value >= 0 && value <= 10))
        bad(std::string(name) + " " + std::to_string(value) +
            ": allowed 0 .. 10 (a fraction of each gene's range; 0 turns the term off)");
    c.map_elites.iso_sigma = o.iso_sigma;
    c.map_elites.line_sigma = o.line_sigma;
    validateSearch(c);
  }
  e.plan.description = description(e);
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
              {"grid", o.grid},
              {"grid-bounds", o.grid_bounds},
              {"iso-sigma", orNull(o.iso_sigma, o.iso_sigma == -1)},
              {"line-sigma", orNull(o.line_sigma, o.line_sigma == -1)},
              {"seconds", o.seconds},
              {"module", o.module_file.empty() ? std::string() : absolute(o.module_file)},
              {"precision", o.precision},
              {"engine", o.engine}};
}

EvolveOptions optionsFromJson(const json& j, const std::string& file) {
  EvolveOptions o;
  // Integers checked before conversion: get<long>() of 1e77 is undefined.
  const auto integer = [&](const char* field, auto& out) {
    const auto n = search::integerFromJson<std::remove_reference_t<decltype(out)>>(j.at(field));
    if (!n) bad(file + ": field 'options." + field + "' must be an integer within range");
    out = *n;
  };
  try {
    for (const char* field : {"behaviour", "particles", "generations", "runs", "seed", "k", "novelty-generations"})
      if (!j.contains(field)) bad(file + ": field 'options." + field + "' is missing");
    o.robot = j.at("robot").get<std::string>();
    o.controller = j.at("controller").get<std::string>();
    o.algorithm = j.at("algorithm").get<std::string>();
    integer("behaviour", o.behaviour);
    integer("particles", o.particles);
    integer("generations", o.generations);
    integer("runs", o.runs);
    integer("seed", o.seed);
    if (j.at("k").is_null()) {
      o.k = -1;
    } else {
      integer("k", o.k);
    }
    o.radius = j.at("radius").is_null() ? -1.0 : j.at("radius").get<double>();
    if (j.at("novelty-generations").is_null()) {
      o.novelty_generations = -1;
    } else {
      integer("novelty-generations", o.novelty_generations);
    }
    o.seconds = j.at("seconds").get<double>();
    o.module_file = j.at("module").get<std::string>();
    // Experiments from before the float engine ran in double.
    o.precision = j.contains("precision") ? j.at("precision").get<std::string>() : std::string("double");
    // ... and in our engine.
    o.engine = j.contains("engine") ? j.at("engine").get<std::string>() : std::string(kOwnEngine);
    // Only MAP-Elites records its grid.
    if (j.contains("grid")) o.grid = j.at("grid").get<std::string>();
    if (j.contains("grid-bounds")) o.grid_bounds = j.at("grid-bounds").get<std::string>();
    if (j.contains("iso-sigma") && !j.at("iso-sigma").is_null()) o.iso_sigma = j.at("iso-sigma").get<double>();
    if (j.contains("line-sigma") && !j.at("line-sigma").is_null()) o.line_sigma = j.at("line-sigma").get<double>();
  } catch (const json::exception& err) {
    bad(file + ": field 'options' is not what ubot evolve writes: " + err.what());
  }
  return o;
}

EvolveOptions storedExperimentOptions(const json& record, const std::string& file) {
  if (!record.contains("options")) bad(file + ": no field 'options'");
  EvolveOptions o = optionsFromJson(record.at("options"), file);
  o.laws_off = lawsNotRecorded(record);
  return o;
}

Experiment experimentToResume(const EvolveOptions& given) {
  const std::string dir = given.resume;
  if (!given.out.empty() && std::filesystem::path(given.out).lexically_normal() !=
                                std::filesystem::path(dir).lexically_normal())
    bad("--out " + given.out + " differs from --resume " + dir + "; give only --resume DIR");
  const json stored = search::readExperimentRecord(dir);
  // Options given again must agree with the experiment's.
  EvolveOptions canonical = given;  // an expression as the record writes it
  if (!given.controller.empty()) canonical.controller = controllerName(parseController(given.controller));
  const json given_values = givenOptionsJson(canonical);
  const json& stored_values = stored.at("options");
  for (const std::string& name : given.given) {
    if (!given_values.contains(name)) continue;  // resume, out, threads, concurrent-runs
    const json& value = given_values.at(name);
    const bool stored_has = stored_values.is_object() && stored_values.contains(name);
    const std::string was = stored_has            ? stored_values.at(name).dump()
                            : name == "precision" ? std::string("\"double\"")
                            : name == "engine"    ? json(kOwnEngine).dump()
                                                  : std::string("missing");
    if (was != value.dump())
      bad("--" + name + " " + (value.is_string() ? value.get<std::string>() : value.dump()) +
          " conflicts with the experiment in " + dir + " (" + name + " = " + was +
          "); leave it out to resume, or start a new experiment with --out");
  }
  const std::string file = dir + "/experiment.json";
  Experiment e = resolveExperiment(storedExperimentOptions(stored, file));
  search::checkRecordMatches(stored, e.plan, file);
  return e;
}

Experiment experimentToStart(const EvolveOptions& given) {
  if (given.out.empty()) bad("--out DIR is required (or --resume DIR)");
  Experiment e = resolveExperiment(given);
  search::createExperimentDirectory(given.out, e.plan);
  return e;
}

}  // namespace ubot
