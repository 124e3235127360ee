#include "ubot/coevolution.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <filesystem>
#include <thread>

#include "search/file_io.hpp"
#include "search/hexfloat.hpp"
#include "search/run_files.hpp"
#include "ubot/coevolution_files.hpp"
#include "ubot/configuration_json.hpp"
#include "ubot/controller.hpp"
#include "ubot/engine_laws.hpp"
#include "ubot/episode_engine.hpp"
#include "ubot/robot.hpp"

#ifndef UBOT_VERSION
#define UBOT_VERSION "unknown"
#endif

namespace ubot {
namespace {

using nlohmann::json;
namespace files = coevolution_files;

constexpr const char* kFormat = "ubot-coevolve";
constexpr const char* kStateFormat = "ubot-coevolve-state";
// Draws of a candidate before its generation goes on without it.
constexpr int kTries = 200;

[[noreturn]] void bad(const std::string& message) { throw InputError(message); }

void requireRange(const std::string& option, long value, long lo, long hi) {
  if (value < lo || value > hi)
    bad(option + " " + std::to_string(value) + ": allowed " + std::to_string(lo) + " .. " + std::to_string(hi));
}

bool given(const CoevolveOptions& o, const std::string& name) {
  return std::find(o.given.begin(), o.given.end(), name) != o.given.end();
}

json optionsJson(const CoevolveOptions& o) {
  return {{"generations", o.generations}, {"population", o.population},   {"offspring", o.offspring},
          {"particles", o.particles},     {"inner-generations", o.inner_generations},
          {"min-modules", o.min_modules}, {"max-modules", o.max_modules}, {"controller", o.controller},
          {"seconds", o.seconds},         {"seed", o.seed},               {"module", o.module_file},
          {"engine", o.engine}};
}

CoevolveOptions optionsFromJson(const json& j, const std::string& file) {
  CoevolveOptions o;
  try {
    o.generations = j.at("generations").get<long>();
    o.population = j.at("population").get<long>();
    o.offspring = j.at("offspring").get<long>();
    o.particles = j.at("particles").get<long>();
    o.inner_generations = j.at("inner-generations").get<long>();
    o.min_modules = j.at("min-modules").get<long>();
    o.max_modules = j.at("max-modules").get<long>();
    o.controller = j.at("controller").get<std::string>();
    o.seconds = j.at("seconds").get<double>();
    o.seed = j.at("seed").get<std::uint64_t>();
    o.module_file = j.at("module").get<std::string>();
    o.engine = j.at("engine").get<std::string>();
  } catch (const json::exception& e) {
    bad(file + ": field 'options' is not what ubot coevolve writes: " + e.what());
  }
  return o;
}

// The stored run's options, checked against those given again.
CoevolveOptions storedOptions(const CoevolveOptions& o) {
  const std::string file = o.resume + "/" + files::kRecord;
  if (!std::filesystem::exists(file)) bad("--resume " + o.resume + ": no coevolution.json there; not a directory written by ubot coevolve");
  const json record = search::readJsonFile(file, "--resume");
  if (!record.is_object() || record.value("format", "") != kFormat || !record.contains("options"))
    bad(file + ": not a run of ubot coevolve (format '" + std::string(kFormat) + "')");
  CoevolveOptions stored = optionsFromJson(record.at("options"), file);
  const json again = optionsJson(o), was = record.at("options");
  for (const std::string& name : o.given) {
    if (!again.contains(name) || name == "module") continue;
    if (again.at(name) != was.at(name))
      bad("--" + name + " " + (again.at(name).is_string() ? again.at(name).get<std::string>() : again.at(name).dump()) +
          " conflicts with the run in " + o.resume + " (" + name + " = " + was.at(name).dump() +
          "); leave it out to resume, or start a new run with --out");
  }
  stored.resume = o.resume;
  stored.threads = o.threads;
  stored.given = o.given;
  return stored;
}

ControllerType coevolvedController(const std::string& name) {
  if (name == "wave") return ControllerType::Wave;
  if (name == "two-joint-wave") return ControllerType::TwoJointWave;
  bad("--controller " + name +
      ": allowed wave, two-joint-wave (their genes do not depend on the configuration, so a child can inherit its "
      "parent's)");
}

// Best first; ties by id, so the order is total.
bool better(const Candidate& a, const Candidate& b) {
  return a.distance != b.distance ? a.distance > b.distance : a.id < b.id;
}

}  // namespace

Configuration candidateConfiguration(const Candidate& c, ControllerType controller) {
  return toConfiguration(c.genome, controller, "coevolved-" + std::to_string(c.id));
}

Coevolution::Coevolution(const CoevolveOptions& given_options, ControlSearch search) : rng_(0, 0) {
  const bool resuming = !given_options.resume.empty();
  if (resuming && !given_options.out.empty() &&
      std::filesystem::path(given_options.out).lexically_normal() !=
          std::filesystem::path(given_options.resume).lexically_normal())
    bad("--out " + given_options.out + " differs from --resume " + given_options.resume + "; give only --resume DIR");
  if (!resuming && given_options.out.empty()) bad("--out DIR is required (or --resume DIR)");
  options_ = resuming ? storedOptions(given_options) : given_options;
  CoevolveOptions& o = options_;
  dir_ = resuming ? o.resume : o.out;

  requireRange("--generations", o.generations, 0, 1000000);
  requireRange("--population", o.population, 1, 1000);
  requireRange("--offspring", o.offspring, 1, 1000);
  requireRange("--particles", o.particles, 1, 10000);
  requireRange("--inner-generations", o.inner_generations, 1, 100000);
  requireRange("--min-modules", o.min_modules, 1, kMaxModules);
  requireRange("--max-modules", o.max_modules, o.min_modules, kMaxModules);
  if (o.threads < 0 || o.threads > 1024 || (given(o, "threads") && o.threads == 0))
    bad("--threads " + std::to_string(o.threads) + ": allowed 1 .. 1024");
  controller_ = coevolvedController(o.controller);

  o.module_file = std::filesystem::absolute(o.module_file.empty() ? defaultModuleFile() : o.module_file)
                      .lexically_normal()
                      .string();
  module_hash_ = search::fnv1a64Hex(search::readWholeFile(o.module_file, "--module"));
  module_ = loadModuleDescription(o.module_file);
  const std::string record_path = dir_ + "/" + files::kRecord;
  json stored;
  if (resuming) {  // a record from before an engine law goes on with it off
    stored = search::readJsonFile(record_path, "--resume");
    switchLawsOff(module_.options, lawsNotRecorded(stored));
  }
  if (o.seconds < 0 && !given(o, "seconds")) o.seconds = module_.episode_seconds;
  if (!(o.seconds >= module_.sample_period && o.seconds <= 3600))
    bad("--seconds " + std::to_string(o.seconds) + ": allowed " + std::to_string(module_.sample_period) +
        " (the module file's sample period) .. 3600");
  settings_ = {o.seconds, module_.sample_period};
  rule_ = {&module_, controller_, static_cast<int>(o.min_modules), static_cast<int>(o.max_modules)};
  {
    // The gene names of the controller, from any robot it fits; the engine's
    // name checked on it.
    const Robot worm = buildRobot(module_, wormConfiguration(module_, 2));
    for (const GeneRange& g : geneRanges(controller_, worm)) gene_names_.push_back(g.name);
    makeEpisodeEngine(o.engine, worm, "--engine");
  }
  search_ = search ? std::move(search)
                   : psoControlSearch(module_, controller_, settings_, o.seed, o.particles, o.inner_generations,
                                      o.engine);
  threads_ = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  rng_ = search::Rng(o.seed, 0, search::fnv1a64("coevolve/outer"));

  json record{{"format", kFormat},
                    {"ubot_version", UBOT_VERSION},
                    {"options", optionsJson(o)},
                    {"module_file", {{"path", o.module_file}, {"fnv1a64", module_hash_}}},
                    {"controller", o.controller},
                    {"genes", gene_names_},
                    {"episode", {{"seconds", settings_.seconds}, {"sample_period", settings_.sample_period}}},
                    {"objective", "distance (m) of the best controller genes the inner OB-PSO found"}};
  recordEngineLaws(module_.options, record["episode"]);
  if (resuming) {
    if (stored.value("module_file", json::object()).value("fnv1a64", "") != module_hash_)
      bad(record_path + ": the module file " + o.module_file + " has changed since the run began");
    restore();
    return;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_))
    bad("--out " + dir_ + ": cannot create the directory (" + (ec ? ec.message() : "a file is in the way") + ")");
  if (std::filesystem::exists(record_path))
    bad("--out " + dir_ + " already holds a run (coevolution.json); continue it with --resume " + dir_ +
        " or choose another directory");
  search::writeFileAtomically(record_path, record.dump(2) + "\n");
}

Coevolution::~Coevolution() = default;

void Coevolution::restore() {
  const std::string path = dir_ + "/" + files::kState;
  if (!std::filesystem::exists(path)) return;  // killed before generation 0 was saved
  const json s = search::readJsonFile(path, "--resume");
  try {
    if (s.value("format", "") != kStateFormat) bad(path + ": not a state of ubot coevolve");
    next_generation_ = s.at("next_generation").get<std::size_t>();
    next_id_ = s.at("next_id").get<std::uint64_t>();
    episodes_ = s.at("episodes").get<std::uint64_t>();
    rng_.restore(s.at("rng").get<std::string>());
    for (const json& c : s.at("population")) population_.push_back(files::candidateFromJson(c, path));
    for (const json& h : s.at("history")) {
      CoevolutionGeneration g;
      g.generation = h.at("generation").get<std::size_t>();
      g.evaluated = h.at("evaluated").get<std::size_t>();
      g.rejected = h.at("rejected").get<std::size_t>();
      g.episodes = h.at("episodes").get<std::uint64_t>();
      g.best = files::candidateFromJson(h.at("best"), path);
      history_.push_back(g);
    }
  } catch (const json::exception& e) {
    bad(path + ": not what ubot coevolve writes: " + e.what());
  }
  for (const Candidate& c : population_)
    if (const std::string why = whyInvalid(rule_, c.genome); !why.empty())
      bad(path + ": candidate " + std::to_string(c.id) + " breaks this run's rule: " + why);
}

std::vector<Candidate> Coevolution::evaluate(std::vector<Candidate> drawn) const {
  std::vector<std::vector<double>> inherited(drawn.size());
  for (std::size_t i = 0; i < drawn.size(); ++i) inherited[i] = std::move(drawn[i].genes);
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads_));
  tbb::parallel_for(std::size_t{0}, drawn.size(), [&](std::size_t i) {
    Candidate& c = drawn[i];
    const ControlResult r = search_(candidateConfiguration(c, controller_), inherited[i], c.id);
    c.genes = r.genes;
    c.distance = r.distance;
  });
  return drawn;
}

bool Coevolution::step() {
  if (done()) return false;
  const std::size_t g = next_generation_;
  // Draws on one thread in a fixed order: the candidates do not depend on the threads.
  std::vector<Candidate> drawn;
  std::size_t rejected = 0;
  const std::size_t count = static_cast<std::size_t>(g == 0 ? options_.population : options_.offspring);
  for (std::size_t i = 0; i < count; ++i) {
    Candidate c;
    Drawn d;
    if (g == 0) {
      // A random body not drawn already in this generation.
      for (int t = 0; t < kTries; ++t) {
        const int refused = d.rejected;
        d = validRandomGenome(rule_, rng_, kTries);
        d.rejected += refused;
        if (!d.genome || std::none_of(drawn.begin(), drawn.end(),
                                      [&](const Candidate& k) { return k.genome == *d.genome; }))
          break;
        d.genome.reset();
      }
      if (!d.genome)
        bad("no valid configuration of " + std::to_string(options_.min_modules) + " .. " +
            std::to_string(options_.max_modules) + " modules in " + std::to_string(kTries) +
            " draws; widen --min-modules .. --max-modules");
    } else {
      // Binary tournament: the better of two parents drawn at random.
      const std::size_t a = static_cast<std::size_t>(rng_.uniform01() * static_cast<double>(population_.size()));
      const std::size_t b = static_cast<std::size_t>(rng_.uniform01() * static_cast<double>(population_.size()));
      const Candidate& parent = population_[std::min({a, b, population_.size() - 1})];
      // Not a body the population or this generation already holds.
      std::vector<const ConfigurationGenome*> known;
      for (const Candidate& p : population_) known.push_back(&p.genome);
      for (const Candidate& k : drawn) known.push_back(&k.genome);
      d = validMutation(parent.genome, rule_, rng_, kTries, known);
      c.parent = parent.id;
      c.genes = parent.genes;
    }
    rejected += static_cast<std::size_t>(d.rejected);
    if (!d.genome) continue;  // every draw refused: this child is not born
    c.id = next_id_++;
    c.generation = g;
    c.op = d.op;
    c.genome = std::move(*d.genome);
    drawn.push_back(std::move(c));
  }
  std::vector<Candidate> evaluated = evaluate(std::move(drawn));
  episodes_ += static_cast<std::uint64_t>(evaluated.size()) * static_cast<std::uint64_t>(options_.particles) *
               static_cast<std::uint64_t>(options_.inner_generations);

  // (mu + lambda): the best mu of parents and children.
  std::vector<Candidate> pool = population_;
  pool.insert(pool.end(), evaluated.begin(), evaluated.end());
  std::stable_sort(pool.begin(), pool.end(), better);
  pool.resize(std::min(pool.size(), static_cast<std::size_t>(options_.population)));
  population_ = std::move(pool);
  std::vector<bool> kept(evaluated.size(), false);
  for (std::size_t i = 0; i < evaluated.size(); ++i)
    for (const Candidate& p : population_) kept[i] = kept[i] || p.id == evaluated[i].id;

  CoevolutionGeneration h;
  h.generation = g;
  h.evaluated = evaluated.size();
  h.rejected = rejected;
  h.episodes = episodes_;
  h.best = population_.front();
  history_.push_back(h);
  ++next_generation_;
  save(evaluated, kept);
  return true;
}

void Coevolution::save(const std::vector<Candidate>& evaluated, const std::vector<bool>& kept) const {
  // The tables and configurations first, the state last: a kill in between
  // leaves the previous state, and redoing the generation rewrites the same bytes.
  const std::string d = dir_ + "/";
  search::writeFileAtomically(d + files::generationFile(next_generation_ - 1),
                              files::generationCsv(evaluated, kept, gene_names_));
  for (std::size_t r = 0; r < population_.size(); ++r) {
    const Candidate& c = population_[r];
    std::string genes;
    for (std::size_t k = 0; k < c.genes.size(); ++k) {
      if (k > 0) genes += ',';
      genes += search::exactNumber(c.genes[k]);
    }
    const std::string about = "ubot coevolve, seed " + std::to_string(options_.seed) + ": rank " +
                              std::to_string(r + 1) + ", candidate " + std::to_string(c.id) + " of generation " +
                              std::to_string(c.generation) + ", distance " + search::exactNumber(c.distance) +
                              " m in " + search::exactNumber(options_.seconds) + " s with " + options_.controller +
                              " genes " + genes;
    search::writeFileIfChanged(d + files::bestFile(r + 1),
                               configurationJson(module_, candidateConfiguration(c, controller_), about));
  }
  search::writeFileIfChanged(d + files::kBest, files::bestCsv(population_, gene_names_));
  search::writeFileAtomically(d + files::kGenerations, files::generationsCsv(history_));
  json population = json::array(), history = json::array();
  for (const Candidate& c : population_) population.push_back(files::candidateJson(c));
  for (const CoevolutionGeneration& h : history_)
    history.push_back({{"generation", h.generation},
                       {"evaluated", h.evaluated},
                       {"rejected", h.rejected},
                       {"episodes", h.episodes},
                       {"best", files::candidateJson(h.best)}});
  const json state{{"format", kStateFormat}, {"next_generation", next_generation_}, {"next_id", next_id_},
                   {"episodes", episodes_},  {"rng", rng_.state()},                 {"population", population},
                   {"history", history}};
  search::writeFileAtomically(d + files::kState, state.dump(1) + "\n");
}

void Coevolution::evolve(const std::function<bool()>& stop,
                         const std::function<void(const CoevolutionGeneration&)>& saved) {
  while (!done()) {
    step();
    if (saved) saved(history_.back());
    if (stop && stop()) return;
  }
}

}  // namespace ubot
