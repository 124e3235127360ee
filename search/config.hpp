#pragma once
// Run configuration: which algorithm, its parameters, the seed. Every default
// is explained in docs/search.md.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace ubot::search {

enum class Algorithm {
  ob_pso,   // objective-based PSO: fitness = objective
  bsb_pso,  // behaviour-sparseness-based PSO (novelty search)
  spso,     // species-based PSO (Li 2004), fitness = objective
  hybrid,   // BSB-PSO, then OB-PSO seeded from the archive's best
  random,   // random search: every generation a new uniform sample, the baseline
  map_elites,  // MAP-Elites (Mouret & Clune 2015): a grid of elites over the behaviour space
};

// "ob-pso", "bsb-pso", "spso", "hybrid", "random", "map-elites". Throws std::invalid_argument naming
// the field and the allowed values for anything else.
Algorithm parseAlgorithm(std::string_view name);
std::string_view to_string(Algorithm algorithm);

// The largest swarm validate() accepts (a state or config file cannot ask
// for an allocation without bound); `ubot evolve --particles` allows the same.
inline constexpr std::size_t kMaxParticles = 100000;

struct PsoParams {
  std::size_t particles = 30;
  double inertia = 0.7298;            // w, Clerc–Kennedy constriction
  double cognitive = 1.49618;         // c1
  double social = 1.49618;            // c2
  double velocity_fraction = 0.5;     // |v_j| <= fraction × (upper_j − lower_j)
};

// How the archive threshold adapts (docs/search.md, "Archive").
enum class NoveltyRule {
  // Lehman & Stanley (2011), as in Lehman's novelty-search-cpp: windows
  // counted in evaluations, a floor on the threshold.
  lehman_stanley_2011,
  // The window is one generation; no floor.
  per_generation,
};

// "lehman-stanley-2011", "per-generation"; throws std::invalid_argument otherwise.
NoveltyRule parseNoveltyRule(std::string_view name);
std::string_view to_string(NoveltyRule rule);

struct NoveltyParams {
  NoveltyRule rule = NoveltyRule::lehman_stanley_2011;
  std::size_t k = 15;                   // nearest neighbours in the sparseness mean
  double initial_threshold = 0.0;       // 0: mean sparseness of generation 0
  // lehman-stanley-2011: a window closes once it holds this many evaluations.
  std::size_t window_evaluations = 250;
  std::size_t stall_windows = 10;       // lower after this many windows without additions (2,500 evaluations)
  std::size_t stall_generations = 5;    // per-generation: lower after this many generations without additions
  double lower_factor = 0.95;           // threshold × this when stalled (−5 %)
  std::size_t add_limit = 4;            // raise when more than this are added in one window
  double raise_factor = 1.2;            // threshold × this when too many added (+20 %)
  // Lowest threshold. 0: lehman-stanley-2011 takes initial threshold × 0.25/6
  // (Lehman's floor 0.25 against his initial 6.0); per-generation has none.
  double threshold_floor = 0.0;
  // Chance that an individual below the threshold is archived anyway (one
  // draw from the run's stream per such individual, in index order; none when 0).
  double random_add_probability = 0.0;
};

struct SpeciesParams {
  // r_s, Euclidean, in normalised gene space (each gene mapped to [0, 1]).
  // 0: radius_fraction × √G, a fraction of the space's diameter (G genes).
  double radius = 0.0;
  double radius_fraction = 0.1;
};

struct HybridParams {
  std::size_t novelty_generations = 50;    // BSB-PSO phase
  std::size_t objective_generations = 50;  // OB-PSO phase, seeded from the archive
};

// The largest grid validate() accepts: a cell index per elite and a lookup
// table of this many entries at most.
inline constexpr std::size_t kMaxCells = 1000000;

// MAP-Elites (docs/search.md, "MAP-Elites"). Its batch is pso.particles, so
// that its budget per generation is the swarm's.
struct MapElitesParams {
  // Cells per behaviour dimension and the behaviour's bounds there; a
  // behaviour outside them falls in the edge cell. Empty unless map-elites.
  std::vector<std::size_t> grid;
  std::vector<double> lower, upper;
  // iso+line-DD (Vassiliades & Mouret 2018), in normalised gene space:
  // child = x + iso_sigma·N(0, I) + line_sigma·N(0, 1)·(y − x).
  double iso_sigma = 0.01;
  double line_sigma = 0.2;
  // QD-score = Σ over elites (objective − qd_offset): monotone whenever every
  // objective is >= qd_offset (0 suits a distance).
  double qd_offset = 0.0;
};

struct Config {
  Algorithm algorithm = Algorithm::ob_pso;
  std::uint64_t seed = 1;
  std::uint64_t run = 0;           // replicate number; (seed, run, stream) seeds the RNG
  // Experiments that share a seed but not a stream draw independent runs
  // (another initial swarm, another random sequence); 0 is the plain (seed, run) stream.
  std::uint64_t stream = 0;
  std::size_t generations = 100;   // budget for ob-pso, bsb-pso, spso (hybrid: its two phases)
  PsoParams pso;
  NoveltyParams novelty;
  SpeciesParams species;
  HybridParams hybrid;
  MapElitesParams map_elites;
};

// Total generations the run will take (hybrid: the sum of its phases).
std::size_t totalGenerations(const Config& config);
bool usesNovelty(Algorithm algorithm);
// Does the run keep a table of archive entries (run-NNN-archive.csv)? The
// novelty archive, or MAP-Elites' log of elites.
bool usesArchiveTable(Algorithm algorithm);
// Cells of the grid: the product of map_elites.grid (1 when empty).
std::size_t gridCells(const MapElitesParams& params);

// Throws std::invalid_argument naming the offending field and what is allowed.
void validate(const Config& config);

// JSON as written by a person: numbers as JSON numbers (nlohmann writes the
// shortest representation that round-trips, so save → load is exact). Missing
// keys take their defaults; unknown keys throw std::invalid_argument.
nlohmann::json configToJson(const Config& config);
Config configFromJson(const nlohmann::json& json);

}  // namespace ubot::search
