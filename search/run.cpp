#include "search/run.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "search/sparseness.hpp"
#include "search/species.hpp"
#include "search/variation.hpp"

namespace ubot::search {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void checkProblem(const Config& config, const Problem& problem) {
  if (usesNovelty(config.algorithm) && problem.behaviourDim() == 0)
    throw std::invalid_argument("Problem.behaviour_dim: " + std::string(to_string(config.algorithm)) +
                                " needs a behaviour vector, behaviour_dim >= 1 (got 0)");
  if (config.algorithm == Algorithm::map_elites && config.map_elites.grid.size() != problem.behaviourDim())
    throw std::invalid_argument("map_elites.grid: one dimension per behaviour value, " +
                                std::to_string(problem.behaviourDim()) + " (got " +
                                std::to_string(config.map_elites.grid.size()) + ")");
}

// A batch to evaluate and nothing else: positions uniform in the box.
Swarm uniformBatch(std::size_t n, std::span<const double> lower, std::span<const double> upper, Rng& rng) {
  Swarm s;
  s.size = n;
  s.genes = lower.size();
  s.position.resize(n * s.genes);
  redrawPositions(s, lower, upper, rng);
  return s;
}

bool allFinite(const std::vector<double>& values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

// Population (non-failed) plus archive: the neighbours sparseness is measured against.
std::vector<BehaviourRef> referenceSet(const std::vector<Individual>& current,
                                        const std::vector<Individual>& archive) {
  std::vector<BehaviourRef> refs;
  refs.reserve(current.size() + archive.size());
  for (const Individual& ind : current)
    if (!ind.failed) refs.push_back({ind.id, ind.behaviour});
  for (const Individual& ind : archive) refs.push_back({ind.id, ind.behaviour});
  return refs;
}

}  // namespace

SearchRun::SearchRun(const Config& config, Problem& problem) : SearchRun(Uninitialised{}, config, problem) {
  if (keepsSwarm())
    swarm_ = makeSwarm(config_.pso.particles, problem.lower(), problem.upper(), config_.pso.velocity_fraction, rng_);
  else
    swarm_ = uniformBatch(config_.pso.particles, problem.lower(), problem.upper(), rng_);
}

SearchRun::SearchRun(Uninitialised, const Config& config, Problem& problem)
    : config_(config), problem_(&problem), rng_(config.seed, config.run, config.stream), archive_(config.novelty) {
  validate(config_);
  checkProblem(config_, problem);
  if (config_.algorithm == Algorithm::map_elites) grid_ = EliteGrid(config_.map_elites);
}

bool SearchRun::noveltyPhase() const noexcept {
  switch (config_.algorithm) {
    case Algorithm::bsb_pso: return true;
    case Algorithm::hybrid: return generation_ < config_.hybrid.novelty_generations;
    default: return false;
  }
}

std::vector<Individual> SearchRun::individualsFrom(std::span<EvalResult> results) {
  const std::size_t n = swarm_.size;
  const std::size_t genes = swarm_.genes;
  const std::size_t dim = problem_->behaviourDim();
  if (results.size() != n)
    throw std::invalid_argument("SearchRun::tell: " + std::to_string(results.size()) + " results for " +
                                std::to_string(n) + " particles");

  std::vector<Individual> current(n);
  for (std::size_t i = 0; i < n; ++i) {
    EvalResult& r = results[i];
    Individual& ind = current[i];
    ind.id = next_id_++;
    ind.genes.assign(swarm_.position.begin() + static_cast<std::ptrdiff_t>(i * genes),
                     swarm_.position.begin() + static_cast<std::ptrdiff_t>((i + 1) * genes));
    if (!r.failed && r.behaviour.size() != dim)
      throw std::invalid_argument("EvalResult.behaviour: individual " + std::to_string(i) + " has " +
                                  std::to_string(r.behaviour.size()) +
                                  " values but Problem.behaviour_dim() is " + std::to_string(dim));
    // A NaN objective or non-finite behaviour (a simulation that blew up) is
    // a failure rather than a value that would poison every comparison.
    if (!r.failed && r.descriptors.size() != problem_->descriptorNames().size())
      throw std::invalid_argument("EvalResult.descriptors: individual " + std::to_string(i) + " has " +
                                  std::to_string(r.descriptors.size()) + " values but the problem names " +
                                  std::to_string(problem_->descriptorNames().size()));
    ind.failed = r.failed || !std::isfinite(r.objective) || !allFinite(r.behaviour) || !allFinite(r.descriptors);
    ind.objective = ind.failed ? kNegInf : r.objective;
    ind.behaviour = std::move(r.behaviour);
    ind.descriptors = std::move(r.descriptors);
  }
  return current;
}

void SearchRun::updatePbests(const std::vector<Individual>& current, const std::vector<double>& fitness) {
  for (std::size_t i = 0; i < swarm_.size; ++i) {
    if (swarm_.pbest[i].empty() || fitness[i] > swarm_.pbest_fitness[i]) {
      swarm_.pbest[i] = current[i];
      swarm_.pbest_fitness[i] = fitness[i];
    }
  }
}

void SearchRun::step() {
  if (done())
    throw std::logic_error("SearchRun::step: the run has finished its " +
                           std::to_string(totalGenerations(config_)) + " generations");
  std::vector<EvalResult> results(swarm_.size);
  problem_->evaluate(swarm_.position, swarm_.size, results);
  tell(results);
}

void SearchRun::tell(std::span<EvalResult> results) {
  if (done())
    throw std::logic_error("SearchRun::tell: the run has finished its " +
                           std::to_string(totalGenerations(config_)) + " generations");
  const bool novelty = noveltyPhase();
  const std::vector<Individual> current = individualsFrom(results);
  const std::size_t n = current.size();

  GenerationRecord record;
  record.generation = generation_;
  record.mean_sparseness = kNaN;
  record.threshold = kNaN;
  for (const Individual& ind : current) record.failed += ind.failed ? 1 : 0;

  std::vector<double> fitness(n);
  if (novelty) {
    // A particle's current position and its (older) pbest compete for the
    // pbest, so both are scored against the same others: this population and
    // the archive as it was before this generation's additions, without the
    // two of them. pbest scores are recomputed every generation because
    // novelty decays as the archive fills.
    SparsenessCalculator sparseness(referenceSet(current, archive_.entries()), config_.novelty.k);
    for (std::size_t i = 0; i < n; ++i) {
      const Individual& pb = swarm_.pbest[i];
      fitness[i] = current[i].failed ? kNegInf : sparseness(current[i].behaviour, current[i].id, pb.id);
      if (!pb.empty()) swarm_.pbest_fitness[i] = pb.failed ? kNegInf : sparseness(pb.behaviour, pb.id, current[i].id);
    }
    updatePbests(current, fitness);
    archive_.admit(current, fitness, rng_);
    record.mean_sparseness = meanOverNonFailed(current, fitness);
    record.threshold = archive_.threshold();
  } else {
    for (std::size_t i = 0; i < n; ++i) fitness[i] = current[i].objective;  // −inf if failed
    if (keepsSwarm()) updatePbests(current, fitness);
    if (problem_->behaviourDim() > 0) {
      // Reported for comparison only: diversity within this population.
      SparsenessCalculator sparseness(referenceSet(current, {}), config_.novelty.k);
      std::vector<double> rho(n, 0.0);
      for (std::size_t i = 0; i < n; ++i)
        if (!current[i].failed) rho[i] = sparseness(current[i].behaviour, current[i].id);
      record.mean_sparseness = meanOverNonFailed(current, rho);
    }
  }

  for (const Individual& ind : current)
    if (!ind.failed && (best_.empty() || ind.objective > best_.objective)) best_ = ind;

  if (config_.algorithm == Algorithm::map_elites) {
    for (const Individual& ind : current) grid_.offer(ind);  // in index order: ties keep the earlier
    record.filled = grid_.filled();
    record.coverage = grid_.coverage();
    record.qd_score = grid_.qdScore(config_.map_elites.qd_offset);
  }

  std::vector<std::size_t> guide(n, 0);
  if (config_.algorithm == Algorithm::spso) {
    const Species species =
        findSpecies(swarm_, problem_->lower(), problem_->upper(), speciesRadius(config_.species, swarm_.genes));
    guide = species.seed_of;
    species_seeds_ = species.seeds;
    record.species = species.seeds.size();
  } else if (keepsSwarm()) {  // MAP-Elites has no guide: it breeds from its grid
    guide.assign(n, bestPbest(swarm_));
  }

  record.evaluations = next_id_ - 1;
  record.best_objective = best_.empty() ? kNegInf : best_.objective;
  record.archive_size = keepsSwarm() ? archive_.entries().size() : grid_.log().size();
  history_.push_back(record);
  ++generation_;

  if (config_.algorithm == Algorithm::hybrid && generation_ == config_.hybrid.novelty_generations)
    startObjectivePhase();
  else if (!done() && config_.algorithm == Algorithm::random)
    redrawPositions(swarm_, problem_->lower(), problem_->upper(), rng_);
  else if (!done() && config_.algorithm == Algorithm::map_elites)
    breedNextBatch();
  else if (!done())
    moveSwarm(swarm_, problem_->lower(), problem_->upper(), config_.pso, guide, rng_, problem_->periodicFlags());
}

void SearchRun::startObjectivePhase() {
  // Particle i starts from the i-th best archive entry by objective; if the
  // archive is smaller than the swarm the rest start at random. Velocities are
  // redrawn and personal bests forgotten: fitness changes meaning here.
  const std::vector<Individual> top = archive_.byObjective();
  const auto lower = problem_->lower();
  const auto upper = problem_->upper();
  for (std::size_t i = 0; i < swarm_.size; ++i) {
    auto x = swarm_.x(i);
    for (std::size_t j = 0; j < swarm_.genes; ++j)
      x[j] = i < top.size() ? top[i].genes[j] : rng_.uniform(lower[j], upper[j]);
  }
  randomiseVelocities(swarm_, lower, upper, velocityLimits(lower, upper, config_.pso.velocity_fraction), rng_);
  swarm_.pbest.assign(swarm_.size, Individual{});
  swarm_.pbest_fitness.assign(swarm_.size, kNegInf);
}

void SearchRun::breedNextBatch() {
  // Until an evaluation succeeds the grid is empty: sample the box again.
  if (grid_.filled() == 0)
    redrawPositions(swarm_, problem_->lower(), problem_->upper(), rng_);
  else
    makeOffspring(grid_, swarm_.size, problem_->lower(), problem_->upper(), problem_->periodicFlags(),
                  config_.map_elites, rng_, swarm_.position);
}

void SearchRun::runToEnd() {
  while (!done()) step();
}

}  // namespace ubot::search
