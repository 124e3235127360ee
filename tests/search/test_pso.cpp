// The PSO core: convergence on sphere and Rastrigin, the move's bounds and
// velocity limit, and determinism.
#include <cmath>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "search/run.hpp"
#include "search/swarm.hpp"
#include "test_problems.hpp"

namespace ubot::search {
namespace {

using testing::makeProblem;

EvalResult minimise(double f) { return EvalResult{{}, -f, false, {}}; }

Config obConfig(std::uint64_t run, std::size_t particles, std::size_t generations) {
  return testing::runConfig(Algorithm::ob_pso, 3, run, particles, generations);
}

TEST(Pso, FindsSphereMinimumIn4D) {
  auto sphere = makeProblem(4, -5.12, 5.12, 0, [](auto x) { return minimise(testing::sphere(x)); });
  int solved = 0;
  for (std::uint64_t run = 0; run < 10; ++run) {
    SearchRun r(obConfig(run, 30, 200), sphere);
    r.runToEnd();
    if (-r.best().objective < 1e-6) ++solved;
  }
  RecordProperty("solved_of_10", solved);
  EXPECT_GE(solved, 8);  // observed: 10 of 10
}

TEST(Pso, ReachesRastriginGlobalBasinIn4D) {
  // f < 0.5 is below the lowest local minima (≈ 0.995, one coordinate at ±1),
  // so it means the global basin, not just a neighbouring one.
  auto rastrigin = makeProblem(4, -5.12, 5.12, 0, [](auto x) { return minimise(testing::rastrigin(x)); });
  int solved = 0;
  for (std::uint64_t run = 0; run < 10; ++run) {
    SearchRun r(obConfig(run, 50, 300), rastrigin);
    r.runToEnd();
    if (-r.best().objective < 0.5) ++solved;
  }
  RecordProperty("solved_of_10", solved);
  EXPECT_GE(solved, 7);  // observed: 9 of 10
}

TEST(Pso, MoveClampsVelocityAndStopsAtBounds) {
  const std::vector<double> lower{0.0, -1.0}, upper{1.0, 1.0};
  Rng rng(1, 0);
  Swarm s = makeSwarm(1, lower, upper, 0.5, rng);
  // The pbest far outside the box pulls hard; the guide is the particle itself.
  s.pbest[0].id = 1;
  s.pbest[0].genes = {100.0, -100.0};
  s.position = {0.9, -0.9};
  s.velocity = {0.0, 0.0};
  PsoParams p;
  p.velocity_fraction = 0.05;
  const std::vector<std::size_t> guide{0};
  moveSwarm(s, lower, upper, p, guide, rng);
  EXPECT_DOUBLE_EQ(s.position[0], 0.95);   // 0.9 + vmax 0.05 (range 1)
  EXPECT_DOUBLE_EQ(s.position[1], -1.0);   // -0.9 - vmax 0.1 (range 2) = -1.0: at the bound
  EXPECT_DOUBLE_EQ(s.velocity[0], 0.05);
  moveSwarm(s, lower, upper, p, guide, rng);
  moveSwarm(s, lower, upper, p, guide, rng);
  EXPECT_EQ(s.position[0], 1.0);  // clamped onto the bound ...
  EXPECT_EQ(s.velocity[0], 0.0);  // ... with that velocity component zeroed
  EXPECT_EQ(s.position[1], -1.0);
  EXPECT_EQ(s.velocity[1], 0.0);
}

TEST(Pso, InitialSwarmRespectsBoundsAndVelocityLimit) {
  const std::vector<double> lower{-2.0, 10.0, 0.0}, upper{2.0, 20.0, 1e-3};
  Rng rng(9, 4);
  const Swarm s = makeSwarm(50, lower, upper, 0.5, rng);
  for (std::size_t i = 0; i < s.size; ++i)
    for (std::size_t j = 0; j < s.genes; ++j) {
      EXPECT_GE(s.position[i * 3 + j], lower[j]);
      EXPECT_LT(s.position[i * 3 + j], upper[j]);
      EXPECT_LE(std::fabs(s.velocity[i * 3 + j]), 0.5 * (upper[j] - lower[j]));
    }
}

TEST(Pso, OneBatchCallPerGeneration) {
  auto sphere = makeProblem(2, -1, 1, 0, [](auto x) { return minimise(testing::sphere(x)); });
  SearchRun r(obConfig(0, 7, 5), sphere);
  r.runToEnd();
  EXPECT_EQ(sphere.batches, 5u);
  EXPECT_EQ(r.history().back().evaluations, 35u);
}

TEST(Pso, SameSeedSameRunAndEvaluationOrderIrrelevant) {
  auto f = [](auto x) { return testing::withGeneBehaviour(x, -testing::rastrigin(x)); };
  auto forward = makeProblem(3, -5.12, 5.12, 3, f);
  auto backward = makeProblem(3, -5.12, 5.12, 3, f, /*reverse=*/true);
  for (Algorithm a : {Algorithm::ob_pso, Algorithm::bsb_pso, Algorithm::spso}) {
    Config c = obConfig(2, 12, 15);
    c.algorithm = a;
    SearchRun x(c, forward), y(c, backward);
    x.runToEnd();
    y.runToEnd();
    EXPECT_EQ(x.save().dump(), y.save().dump()) << to_string(a);
    c.run = 3;  // another replicate differs
    SearchRun z(c, forward);
    z.runToEnd();
    EXPECT_NE(x.save()["swarm"].dump(), z.save()["swarm"].dump()) << to_string(a);
  }
}

TEST(Pso, FailedIndividualsNeverBecomeBest) {
  // Everything with x0 > 0 "crashes" but would have the better objective.
  auto p = makeProblem(2, -1, 1, 2, [](auto x) {
    EvalResult r = testing::withGeneBehaviour(x, x[0]);
    r.failed = x[0] > 0.0;
    return r;
  });
  for (Algorithm a : {Algorithm::ob_pso, Algorithm::bsb_pso}) {
    Config c = obConfig(0, 10, 20);
    c.algorithm = a;
    SearchRun r(c, p);
    r.runToEnd();
    ASSERT_FALSE(r.best().empty());
    EXPECT_LE(r.best().genes[0], 0.0);
    for (const Individual& e : r.archive().entries()) EXPECT_FALSE(e.failed);
  }
}

TEST(Pso, NanObjectiveCountsAsFailure) {
  auto p = makeProblem(1, -1, 1, 0, [](auto x) {
    return EvalResult{{}, x[0] > 0 ? std::nan("") : x[0], false, {}};
  });
  SearchRun r(obConfig(0, 10, 10), p);
  r.runToEnd();
  EXPECT_LE(r.best().genes[0], 0.0);
  EXPECT_FALSE(std::isnan(r.best().objective));
}

}  // namespace
}  // namespace ubot::search
