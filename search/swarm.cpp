#include "search/swarm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ubot::search {

std::vector<double> velocityLimits(std::span<const double> lower, std::span<const double> upper,
                                    double fraction) {
  std::vector<double> vmax(lower.size());
  for (std::size_t j = 0; j < lower.size(); ++j) vmax[j] = fraction * (upper[j] - lower[j]);
  return vmax;
}

Swarm makeSwarm(std::size_t particles, std::span<const double> lower,
                 std::span<const double> upper, double velocity_fraction, Rng& rng) {
  Swarm s;
  s.size = particles;
  s.genes = lower.size();
  s.position.resize(particles * s.genes);
  s.velocity.resize(particles * s.genes);
  s.pbest.assign(particles, Individual{});
  s.pbest_fitness.assign(particles, -std::numeric_limits<double>::infinity());
  redrawPositions(s, lower, upper, rng);
  randomiseVelocities(s, lower, upper, velocityLimits(lower, upper, velocity_fraction), rng);
  return s;
}

void redrawPositions(Swarm& swarm, std::span<const double> lower, std::span<const double> upper, Rng& rng) {
  for (std::size_t i = 0; i < swarm.size; ++i) {
    auto x = swarm.x(i);
    for (std::size_t j = 0; j < swarm.genes; ++j) x[j] = rng.uniform(lower[j], upper[j]);
  }
}

void randomiseVelocities(Swarm& swarm, std::span<const double> lower, std::span<const double> upper,
                         std::span<const double> vmax, Rng& rng) {
  for (std::size_t i = 0; i < swarm.size; ++i) {
    const auto x = swarm.x(i);
    auto v = swarm.v(i);
    for (std::size_t j = 0; j < swarm.genes; ++j)
      v[j] = std::clamp(rng.uniform(lower[j] - x[j], upper[j] - x[j]), -vmax[j], vmax[j]);
  }
}

double wrapPeriodic(double x, double lower, double upper) {
  const double range = upper - lower;
  double y = lower + std::fmod(x - lower, range);
  if (y < lower) y += range;
  if (y >= upper) y -= range;  // fmod's rounding can land exactly on upper
  return y;
}

void moveSwarm(Swarm& swarm, std::span<const double> lower, std::span<const double> upper,
                const PsoParams& params, std::span<const std::size_t> guide, Rng& rng,
                const std::vector<bool>& periodic) {
  const std::vector<double> vmax = velocityLimits(lower, upper, params.velocity_fraction);
  for (std::size_t i = 0; i < swarm.size; ++i) {
    const Individual& own = swarm.pbest[i];
    const Individual& best = swarm.pbest.at(guide[i]);
    if (own.empty() || best.empty())
      throw std::logic_error("move_swarm: a particle has no personal best yet");
    auto x = swarm.x(i);
    auto v = swarm.v(i);
    for (std::size_t j = 0; j < swarm.genes; ++j) {
      const double r1 = rng.uniform01();
      const double r2 = rng.uniform01();
      double vj = params.inertia * v[j] + params.cognitive * r1 * (own.genes[j] - x[j]) +
                  params.social * r2 * (best.genes[j] - x[j]);
      vj = std::clamp(vj, -vmax[j], vmax[j]);
      double xj = x[j] + vj;
      if (!periodic.empty() && periodic[j]) {
        xj = wrapPeriodic(xj, lower[j], upper[j]);
      } else if (xj < lower[j]) {
        xj = lower[j];
        vj = 0.0;
      } else if (xj > upper[j]) {
        xj = upper[j];
        vj = 0.0;
      }
      x[j] = xj;
      v[j] = vj;
    }
  }
}

std::size_t bestPbest(const Swarm& swarm) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < swarm.size; ++i)
    if (swarm.pbest_fitness[i] > swarm.pbest_fitness[best]) best = i;
  return best;
}

}  // namespace ubot::search
