#pragma once
// Particle state and the PSO move:
//   v ← w·v + c1·r1·(pbest − x) + c2·r2·(guide − x),   x ← x + v
// with r1, r2 drawn per component, |v_j| clamped to velocity_fraction × range_j,
// and a particle that crosses a bound put on it with that velocity component
// zeroed, unless the gene is periodic (a phase): then it wraps round its
// range and keeps its velocity. "guide" is the swarm best (gbest) or the
// species seed (SPSO).
#include <cstddef>
#include <span>
#include <vector>

#include "search/config.hpp"
#include "search/individual.hpp"
#include "search/random.hpp"

namespace ubot::search {

struct Swarm {
  std::size_t size = 0;        // particles
  std::size_t genes = 0;       // G
  std::vector<double> position;  // size × genes, row-major: the next batch to evaluate
  std::vector<double> velocity;  // size × genes
  std::vector<Individual> pbest;       // per particle; empty() until first evaluated
  std::vector<double> pbest_fitness;   // what pbest was chosen by (objective or sparseness)

  std::span<double> x(std::size_t i) { return {position.data() + i * genes, genes}; }
  std::span<const double> x(std::size_t i) const { return {position.data() + i * genes, genes}; }
  std::span<double> v(std::size_t i) { return {velocity.data() + i * genes, genes}; }
};

// Per-gene velocity limit: fraction × (upper − lower).
std::vector<double> velocityLimits(std::span<const double> lower, std::span<const double> upper,
                                    double fraction);

// Positions uniform in the box, velocities by randomiseVelocities, empty
// pbests. Draws, in order: every position (particle-major), then every velocity.
Swarm makeSwarm(std::size_t particles, std::span<const double> lower,
                 std::span<const double> upper, double velocity_fraction, Rng& rng);

// Redraws every velocity as Standard PSO 2011 does (Clerc 2012, "Standard
// Particle Swarm Optimisation", §3.2): v_j uniform in [lower_j − x_j,
// upper_j − x_j], so the first move x + v lands uniformly in the box and never
// on a bound; then clamped to ±vmax_j (one draw per component, particle-major).
void randomiseVelocities(Swarm& swarm, std::span<const double> lower, std::span<const double> upper,
                         std::span<const double> vmax, Rng& rng);

// One PSO move of every particle toward its pbest and pbest[guide[i]].
// Draws r1 then r2 for each component, particle-major. `periodic`: one flag
// per gene, or empty for none.
void moveSwarm(Swarm& swarm, std::span<const double> lower, std::span<const double> upper,
                const PsoParams& params, std::span<const std::size_t> guide, Rng& rng,
                const std::vector<bool>& periodic = {});

// Random search's move: every position redrawn uniformly in the box
// (particle-major, one draw per component); velocities are left as they are.
void redrawPositions(Swarm& swarm, std::span<const double> lower, std::span<const double> upper, Rng& rng);

// x wrapped into [lower, upper) by whole ranges.
double wrapPeriodic(double x, double lower, double upper);

// Index of the highest pbest_fitness; the lowest index wins ties.
std::size_t bestPbest(const Swarm& swarm);

}  // namespace ubot::search
