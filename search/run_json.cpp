// SearchRun ↔ JSON. Every double is a hex-float string (see hexfloat.hpp) so a
// restored run continues bit-identically; the RNG is saved as the engine's
// standard textual state.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "search/hexfloat.hpp"
#include "search/json_integer.hpp"
#include "search/run.hpp"

namespace ubot::search {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "ubot-search-run";
constexpr int kVersion = 4;  // 2: descriptors; 3: archive window counters, floor, history_from; 4: entries_from

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// A double as the state keeps it: a hex-float string, exact, or JSON null for
// no value (NaN or an infinity: a failed individual, an empty generation),
// which reads back as the field's `missing`, so the file holds no non-finite
// number.
json exactJson(double v) { return std::isfinite(v) ? json(toHexString(v)) : json(nullptr); }

double exactFrom(const json& value, double missing, const std::string& field) {
  if (value.is_null()) return missing;
  if (!value.is_string()) throw std::invalid_argument("run state: '" + field + "' must hold hex-float strings or null");
  return fromHexString(value.get<std::string>(), "run state: " + field);
}

json doublesToJson(const std::vector<double>& values) {
  json out = json::array();
  for (double v : values) out.push_back(exactJson(v));
  return out;
}

const json& at(const json& object, const char* key, const std::string& where) {
  if (!object.is_object() || !object.contains(key))
    throw std::invalid_argument("run state: missing '" + where + key + "'");
  return object.at(key);
}

double doubleAt(const json& object, const char* key, const std::string& where, double missing = kNaN) {
  return exactFrom(at(object, key, where), missing, where + key);
}

std::vector<double> doublesAt(const json& object, const char* key, const std::string& where,
                               std::size_t expected_size, double missing = kNaN) {
  const json& array = at(object, key, where);
  if (!array.is_array() || array.size() != expected_size)
    throw std::invalid_argument("run state: '" + where + key + "' must be an array of " +
                                std::to_string(expected_size) + " hex-float strings");
  std::vector<double> values;
  values.reserve(array.size());
  for (const json& v : array) values.push_back(exactFrom(v, missing, where + key));
  return values;
}

template <class T>
T valueAt(const json& object, const char* key, const std::string& where) {
  const json& value = at(object, key, where);
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    const std::optional<T> n = integerFromJson<T>(value);
    if (!n) throw std::invalid_argument("run state: '" + where + key + "' must be an integer within range");
    return *n;
  } else if constexpr (std::is_same_v<T, std::vector<std::size_t>>) {
    if (!value.is_array()) throw std::invalid_argument("run state: '" + where + key + "' must be an array");
    std::vector<std::size_t> out;
    for (const json& v : value) {
      const std::optional<std::size_t> n = integerFromJson<std::size_t>(v);
      if (!n) throw std::invalid_argument("run state: '" + where + key + "' must hold non-negative integers");
      out.push_back(*n);
    }
    return out;
  }
  try {
    return value.get<T>();
  } catch (const json::exception& e) {
    throw std::invalid_argument("run state: '" + where + key + "': " + e.what());
  }
}

json individualToJson(const Individual& ind) {
  return json{{"id", ind.id},
              {"genes", doublesToJson(ind.genes)},
              {"behaviour", doublesToJson(ind.behaviour)},
              {"descriptors", doublesToJson(ind.descriptors)},
              {"objective", exactJson(ind.objective)},
              {"failed", ind.failed}};
}

Individual individualFromJson(const json& j, const std::string& where, std::size_t genes,
                                std::size_t behaviour_dim, std::size_t descriptors) {
  Individual ind;
  ind.id = valueAt<std::uint64_t>(j, "id", where);
  ind.failed = valueAt<bool>(j, "failed", where);
  ind.objective = doubleAt(j, "objective", where, kNegInf);
  if (ind.empty()) return ind;
  ind.genes = doublesAt(j, "genes", where, genes);
  const json& behaviour = at(j, "behaviour", where);
  ind.behaviour = doublesAt(j, "behaviour", where, behaviour.is_array() ? behaviour.size() : 0);
  if (!ind.failed && ind.behaviour.size() != behaviour_dim)
    throw std::invalid_argument("run state: '" + where + "behaviour' must have " +
                                std::to_string(behaviour_dim) + " values");
  const json& saved = at(j, "descriptors", where);
  ind.descriptors = doublesAt(j, "descriptors", where, saved.is_array() ? saved.size() : 0);
  if (!ind.failed && ind.descriptors.size() != descriptors)
    throw std::invalid_argument("run state: '" + where + "descriptors' must have " + std::to_string(descriptors) +
                                " values");
  return ind;
}

json recordToJson(const GenerationRecord& r, bool quality_diversity) {
  json out{{"generation", r.generation},
           {"evaluations", r.evaluations},
           {"best_objective", exactJson(r.best_objective)},
           {"archive_size", r.archive_size},
           {"mean_sparseness", exactJson(r.mean_sparseness)},
           {"threshold", exactJson(r.threshold)},
           {"species", r.species},
           {"failed", r.failed}};
  if (quality_diversity) {
    out["filled"] = r.filled;
    out["coverage"] = exactJson(r.coverage);
    out["qd_score"] = exactJson(r.qd_score);
  }
  return out;
}

GenerationRecord recordFromJson(const json& j, const std::string& where, bool quality_diversity) {
  GenerationRecord r;
  r.generation = valueAt<std::size_t>(j, "generation", where);
  r.evaluations = valueAt<std::uint64_t>(j, "evaluations", where);
  r.best_objective = doubleAt(j, "best_objective", where, kNegInf);
  r.archive_size = valueAt<std::size_t>(j, "archive_size", where);
  r.mean_sparseness = doubleAt(j, "mean_sparseness", where);
  r.threshold = doubleAt(j, "threshold", where);
  r.species = valueAt<std::size_t>(j, "species", where);
  r.failed = valueAt<std::size_t>(j, "failed", where);
  if (quality_diversity) {
    r.filled = valueAt<std::size_t>(j, "filled", where);
    r.coverage = doubleAt(j, "coverage", where);
    r.qd_score = doubleAt(j, "qd_score", where);
  }
  return r;
}

std::string indexed(const char* name, std::size_t i) {
  return std::string(name) + "[" + std::to_string(i) + "].";
}

}  // namespace

json SearchRun::save(StateScope scope) const {
  json pbests = json::array();
  for (const Individual& ind : swarm_.pbest) pbests.push_back(individualToJson(ind));
  const std::size_t entries_from = scope == StateScope::tail ? archive_.entries().size() : 0;
  json archive = json::array();
  for (std::size_t i = entries_from; i < archive_.entries().size(); ++i)
    archive.push_back(individualToJson(archive_.entries()[i]));
  const std::size_t history_from = scope == StateScope::tail && !history_.empty() ? history_.size() - 1 : 0;
  json history = json::array();
  const bool qd = config_.algorithm == Algorithm::map_elites;
  for (std::size_t i = history_from; i < history_.size(); ++i) history.push_back(recordToJson(history_[i], qd));

  json state{
      {"format", kFormat},
      {"version", kVersion},
      {"config", configToJson(config_)},
      {"problem",
       {{"lower", doublesToJson({problem_->lower().begin(), problem_->lower().end()})},
        {"upper", doublesToJson({problem_->upper().begin(), problem_->upper().end()})},
        {"behaviour_dim", problem_->behaviourDim()},
        {"descriptors", problem_->descriptorNames()},
        {"periodic", problem_->periodicFlags()}}},
      {"generation", generation_},
      {"next_id", next_id_},
      {"rng", rng_.state()},
      {"swarm",
       {{"position", doublesToJson(swarm_.position)},
        {"velocity", doublesToJson(swarm_.velocity)},
        {"pbest", pbests},
        {"pbest_fitness", doublesToJson(swarm_.pbest_fitness)}}},
      {"archive",
       {{"entries_from", entries_from},
        {"entries", archive},
        {"threshold", exactJson(archive_.threshold())},
        {"floor", exactJson(archive_.floor())},
        {"threshold_set", archive_.thresholdSet()},
        {"stalled", archive_.counters().stalled},
        {"window_evaluations", archive_.counters().window_evaluations},
        {"window_added", archive_.counters().window_added}}},
      {"best", individualToJson(best_)},
      {"species_seeds", species_seeds_},
      {"history_from", history_from},
      {"history", history},
  };
  if (qd) {
    // The log of elites, as the archive's entries: a tail state leaves out
    // the earlier ones, which the caller keeps in its table.
    const std::size_t log_from = scope == StateScope::tail ? grid_.log().size() : 0;
    json log = json::array();
    for (std::size_t i = log_from; i < grid_.log().size(); ++i) log.push_back(individualToJson(grid_.log()[i]));
    state["grid"] = {{"entries_from", log_from}, {"entries", log}};
  }
  return state;
}

SearchRun SearchRun::restore(const json& state, Problem& problem, std::span<const GenerationRecord> earlier,
                             std::span<const Individual> earlier_entries) {
  if (!state.is_object() || state.value("format", std::string()) != kFormat)
    throw std::invalid_argument(std::string("run state: 'format' must be \"") + kFormat + "\"");
  if (valueAt<int>(state, "version", "") != kVersion)
    throw std::invalid_argument("run state: 'version' must be " + std::to_string(kVersion));

  SearchRun run(Uninitialised{}, configFromJson(at(state, "config", "")), problem);
  const std::size_t genes = problem.geneCount();
  const std::size_t dim = problem.behaviourDim();
  const json& saved_problem = at(state, "problem", "");
  const std::vector<double> lower = doublesAt(saved_problem, "lower", "problem.", genes);
  const std::vector<double> upper = doublesAt(saved_problem, "upper", "problem.", genes);
  if (!std::equal(lower.begin(), lower.end(), problem.lower().begin()) ||
      !std::equal(upper.begin(), upper.end(), problem.upper().begin()) ||
      valueAt<std::size_t>(saved_problem, "behaviour_dim", "problem.") != problem.behaviourDim() ||
      valueAt<std::vector<std::string>>(saved_problem, "descriptors", "problem.") != problem.descriptorNames() ||
      valueAt<std::vector<bool>>(saved_problem, "periodic", "problem.") != problem.periodicFlags())
    throw std::invalid_argument(
        "run state: 'problem' (bounds, behaviour_dim, descriptors, periodic genes) differs from the Problem given to restore");
  const std::size_t descriptors = problem.descriptorNames().size();

  run.generation_ = valueAt<std::size_t>(state, "generation", "");
  run.next_id_ = valueAt<std::uint64_t>(state, "next_id", "");
  run.rng_.restore(valueAt<std::string>(state, "rng", ""));

  const std::size_t n = run.config_.pso.particles;
  const std::size_t kept = run.keepsSwarm() ? n : 0;  // MAP-Elites: positions only
  const json& swarm = at(state, "swarm", "");
  run.swarm_.size = n;
  run.swarm_.genes = genes;
  run.swarm_.position = doublesAt(swarm, "position", "swarm.", n * genes);
  run.swarm_.velocity = doublesAt(swarm, "velocity", "swarm.", kept * genes);
  run.swarm_.pbest_fitness = doublesAt(swarm, "pbest_fitness", "swarm.", kept, kNegInf);
  const json& pbests = at(swarm, "pbest", "swarm.");
  if (!pbests.is_array() || pbests.size() != kept)
    throw std::invalid_argument("run state: 'swarm.pbest' must hold " + std::to_string(kept) + " entries");
  run.swarm_.pbest.clear();
  for (std::size_t i = 0; i < kept; ++i)
    run.swarm_.pbest.push_back(individualFromJson(pbests[i], indexed("swarm.pbest", i), genes, dim, descriptors));

  // The entries of `table` ("archive" or "grid"): the earlier ones given, then the state's own.
  const auto entriesOf = [&](const char* table) {
    const std::string where = std::string(table) + ".";
    const json& object = at(state, table, "");
    const json& entries = at(object, "entries", where);
    if (!entries.is_array()) throw std::invalid_argument("run state: '" + where + "entries' must be an array");
    const std::size_t entries_from = valueAt<std::size_t>(object, "entries_from", where);
    if (earlier_entries.size() < entries_from)
      throw std::invalid_argument("run state: its " + std::string(table) + " starts at entry " +
                                  std::to_string(entries_from) + " but only " +
                                  std::to_string(earlier_entries.size()) + " earlier entries were given");
    std::vector<Individual> out(earlier_entries.begin(),
                                earlier_entries.begin() + static_cast<std::ptrdiff_t>(entries_from));
    for (const Individual& ind : out)
      if (ind.failed || ind.genes.size() != genes || ind.behaviour.size() != dim ||
          ind.descriptors.size() != descriptors)
        throw std::invalid_argument("run state: an earlier " + std::string(table) +
                                    " entry has another shape than the problem's");
    for (std::size_t i = 0; i < entries.size(); ++i)
      out.push_back(individualFromJson(entries[i], indexed((where + "entries").c_str(), i), genes, dim, descriptors));
    return out;
  };
  const json& archive = at(state, "archive", "");
  std::vector<Individual> archived = run.keepsSwarm() ? entriesOf("archive") : std::vector<Individual>{};
  if (!run.keepsSwarm()) {
    try {
      run.grid_.restore(entriesOf("grid"));
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument(std::string("run state: ") + err.what());
    }
  }
  ArchiveCounters counters;
  counters.threshold = doubleAt(archive, "threshold", "archive.");
  counters.floor = doubleAt(archive, "floor", "archive.");
  counters.threshold_set = valueAt<bool>(archive, "threshold_set", "archive.");
  counters.stalled = valueAt<std::size_t>(archive, "stalled", "archive.");
  counters.window_evaluations = valueAt<std::size_t>(archive, "window_evaluations", "archive.");
  counters.window_added = valueAt<std::size_t>(archive, "window_added", "archive.");
  run.archive_.restore(std::move(archived), counters);

  run.best_ = individualFromJson(at(state, "best", ""), "best.", genes, dim, descriptors);
  run.species_seeds_ = valueAt<std::vector<std::size_t>>(state, "species_seeds", "");
  for (std::size_t seed : run.species_seeds_)
    if (seed >= n) throw std::invalid_argument("run state: 'species_seeds' holds an index >= particles");
  const std::size_t history_from = valueAt<std::size_t>(state, "history_from", "");
  if (earlier.size() < history_from)
    throw std::invalid_argument("run state: its history starts at generation " + std::to_string(history_from) +
                                " but only " + std::to_string(earlier.size()) + " earlier records were given");
  run.history_.assign(earlier.begin(), earlier.begin() + static_cast<std::ptrdiff_t>(history_from));
  const json& history = at(state, "history", "");
  if (!history.is_array()) throw std::invalid_argument("run state: 'history' must be an array");
  for (std::size_t i = 0; i < history.size(); ++i)
    run.history_.push_back(recordFromJson(history[i], indexed("history", i), !run.keepsSwarm()));
  if (run.history_.size() != run.generation_)
    throw std::invalid_argument("run state: " + std::to_string(run.history_.size()) + " generation records for " +
                                std::to_string(run.generation_) + " generations");
  for (std::size_t g = 0; g < run.history_.size(); ++g)
    if (run.history_[g].generation != g)
      throw std::invalid_argument("run state: generation record " + std::to_string(g) + " is numbered " +
                                  std::to_string(run.history_[g].generation));
  return run;
}

}  // namespace ubot::search
