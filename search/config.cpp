#include "search/config.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ubot::search {
namespace {

constexpr std::array<std::pair<Algorithm, std::string_view>, 6> kAlgorithmNames{{
    {Algorithm::ob_pso, "ob-pso"},
    {Algorithm::bsb_pso, "bsb-pso"},
    {Algorithm::spso, "spso"},
    {Algorithm::hybrid, "hybrid"},
    {Algorithm::random, "random"},
    {Algorithm::map_elites, "map-elites"},
}};

std::string allowedAlgorithms() {
  std::string out;
  for (const auto& [algorithm, name] : kAlgorithmNames) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

[[noreturn]] void bad(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + ": " + what);
}

std::string num(double value) { return std::to_string(value); }

void requirePositiveCount(const std::string& field, std::size_t value, std::size_t minimum) {
  if (value < minimum)
    bad(field, "must be at least " + std::to_string(minimum) + " (got " + std::to_string(value) + ")");
}

void requireFiniteAtLeast(const std::string& field, double value, double minimum, bool strict) {
  const bool ok = std::isfinite(value) && (strict ? value > minimum : value >= minimum);
  if (!ok)
    bad(field, std::string("must be finite and ") + (strict ? "> " : ">= ") + num(minimum) +
                   " (got " + num(value) + ")");
}

constexpr std::array<std::pair<NoveltyRule, std::string_view>, 2> kRuleNames{{
    {NoveltyRule::lehman_stanley_2011, "lehman-stanley-2011"},
    {NoveltyRule::per_generation, "per-generation"},
}};

void validateMapElites(const MapElitesParams& me, bool chosen) {
  const std::size_t dims = me.grid.size();
  if (chosen && dims == 0) bad("map_elites.grid", "map-elites needs at least one dimension (got none)");
  if (me.lower.size() != dims || me.upper.size() != dims)
    bad("map_elites.lower", "map_elites.lower and map_elites.upper need one bound per grid dimension (" +
                                std::to_string(dims) + "; got " + std::to_string(me.lower.size()) + " and " +
                                std::to_string(me.upper.size()) + ")");
  for (std::size_t d = 0; d < dims; ++d) {
    // Appended, not "[" + ...: GCC 12 warns falsely (-Wrestrict) on the latter.
    std::string at(1, '[');
    at += std::to_string(d);
    at += ']';
    requirePositiveCount("map_elites.grid" + at, me.grid[d], 1);
    if (!(std::isfinite(me.lower[d]) && std::isfinite(me.upper[d]) && me.lower[d] < me.upper[d]))
      bad("map_elites.lower" + at, "must be finite and below map_elites.upper" + at + " (got " + num(me.lower[d]) +
                                       " and " + num(me.upper[d]) + ")");
  }
  // A product over kMaxCells is refused before it could overflow.
  std::size_t cells = 1;
  for (std::size_t n : me.grid) {
    if (n > kMaxCells / cells)
      bad("map_elites.grid", "must have at most " + std::to_string(kMaxCells) + " cells in all");
    cells *= n;
  }
  requireFiniteAtLeast("map_elites.iso_sigma", me.iso_sigma, 0.0, false);
  requireFiniteAtLeast("map_elites.line_sigma", me.line_sigma, 0.0, false);
  if (!std::isfinite(me.qd_offset)) bad("map_elites.qd_offset", "must be finite (got " + num(me.qd_offset) + ")");
}

}  // namespace

NoveltyRule parseNoveltyRule(std::string_view name) {
  for (const auto& [rule, text] : kRuleNames)
    if (text == name) return rule;
  bad("novelty.rule", "unknown '" + std::string(name) + "'; allowed values: lehman-stanley-2011, per-generation");
}

std::string_view to_string(NoveltyRule rule) {
  for (const auto& [value, text] : kRuleNames)
    if (value == rule) return text;
  bad("novelty.rule", "invalid enum value " + std::to_string(static_cast<int>(rule)) +
                          "; allowed values: lehman-stanley-2011, per-generation");
}

Algorithm parseAlgorithm(std::string_view name) {
  for (const auto& [algorithm, text] : kAlgorithmNames)
    if (text == name) return algorithm;
  bad("algorithm", "unknown '" + std::string(name) + "'; allowed values: " + allowedAlgorithms());
}

std::string_view to_string(Algorithm algorithm) {
  for (const auto& [value, text] : kAlgorithmNames)
    if (value == algorithm) return text;
  bad("algorithm", "invalid enum value " + std::to_string(static_cast<int>(algorithm)) +
                       "; allowed values: " + allowedAlgorithms());
}

bool usesNovelty(Algorithm algorithm) {
  return algorithm == Algorithm::bsb_pso || algorithm == Algorithm::hybrid;
}

bool usesArchiveTable(Algorithm algorithm) { return usesNovelty(algorithm) || algorithm == Algorithm::map_elites; }

std::size_t gridCells(const MapElitesParams& params) {
  std::size_t cells = 1;  // validate() keeps the product within kMaxCells
  for (std::size_t n : params.grid) cells *= n;
  return cells;
}

std::size_t totalGenerations(const Config& config) {
  if (config.algorithm == Algorithm::hybrid)
    return config.hybrid.novelty_generations + config.hybrid.objective_generations;
  return config.generations;
}

void validate(const Config& config) {
  (void)to_string(config.algorithm);  // rejects out-of-range enum values

  const PsoParams& pso = config.pso;
  requirePositiveCount("pso.particles", pso.particles, 1);
  if (pso.particles > kMaxParticles)
    bad("pso.particles",
        "must be at most " + std::to_string(kMaxParticles) + " (got " + std::to_string(pso.particles) + ")");
  if (usesNovelty(config.algorithm) && pso.particles < 2)
    bad("pso.particles", "must be at least 2 for " + std::string(to_string(config.algorithm)) +
                             ", so sparseness has a neighbour (got " + std::to_string(pso.particles) + ")");
  requireFiniteAtLeast("pso.inertia", pso.inertia, 0.0, false);
  requireFiniteAtLeast("pso.cognitive", pso.cognitive, 0.0, false);
  requireFiniteAtLeast("pso.social", pso.social, 0.0, false);
  requireFiniteAtLeast("pso.velocity_fraction", pso.velocity_fraction, 0.0, true);

  // Every section is checked, used by this algorithm or not, so a bad value
  // in a config file never waits silently for the day its algorithm is chosen.
  requirePositiveCount("generations", config.generations, 1);

  {
    const NoveltyParams& nov = config.novelty;
    (void)to_string(nov.rule);  // rejects out-of-range enum values
    requirePositiveCount("novelty.k", nov.k, 1);
    requireFiniteAtLeast("novelty.initial_threshold", nov.initial_threshold, 0.0, false);
    requirePositiveCount("novelty.window_evaluations", nov.window_evaluations, 1);
    requirePositiveCount("novelty.stall_windows", nov.stall_windows, 1);
    requirePositiveCount("novelty.stall_generations", nov.stall_generations, 1);
    requireFiniteAtLeast("novelty.threshold_floor", nov.threshold_floor, 0.0, false);
    if (!(nov.random_add_probability >= 0.0 && nov.random_add_probability <= 1.0))
      bad("novelty.random_add_probability", "must be in [0, 1] (got " + num(nov.random_add_probability) + ")");
    if (!(nov.lower_factor > 0.0 && nov.lower_factor < 1.0))
      bad("novelty.lower_factor", "must be in (0, 1) (got " + num(nov.lower_factor) + ")");
    if (!(nov.raise_factor > 1.0 && std::isfinite(nov.raise_factor)))
      bad("novelty.raise_factor", "must be finite and > 1 (got " + num(nov.raise_factor) + ")");
  }

  requireFiniteAtLeast("species.radius", config.species.radius, 0.0, false);
  requireFiniteAtLeast("species.radius_fraction", config.species.radius_fraction, 0.0, true);

  {
    requirePositiveCount("hybrid.novelty_generations", config.hybrid.novelty_generations, 1);
    requirePositiveCount("hybrid.objective_generations", config.hybrid.objective_generations, 1);
  }

  validateMapElites(config.map_elites, config.algorithm == Algorithm::map_elites);
}

}  // namespace ubot::search
