// MAP-Elites: the grid's cells and replacement rule, the iso+line-DD
// variation, a run whose archive is known in closed form, and its
// determinism; resume is tested with the other algorithms (test_run_state,
// test_experiment).
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "search/elite_grid.hpp"
#include "search/input_error.hpp"
#include "search/run.hpp"
#include "search/run_files.hpp"
#include "search/variation.hpp"
#include "test_problems.hpp"

namespace ubot::search {
namespace {

MapElitesParams gridOf(std::vector<std::size_t> cells, std::vector<double> lower, std::vector<double> upper) {
  MapElitesParams p;
  p.grid = std::move(cells);
  p.lower = std::move(lower);
  p.upper = std::move(upper);
  return p;
}

Individual at(std::uint64_t id, std::vector<double> behaviour, double objective) {
  Individual ind;
  ind.id = id;
  ind.genes = behaviour;
  ind.behaviour = std::move(behaviour);
  ind.objective = objective;
  ind.failed = false;
  return ind;
}

TEST(EliteGrid, CellsAreRowMajorWithTheEdgeCellsTakingWhatFallsOutside) {
  const EliteGrid grid(gridOf({4, 5}, {0.0, 0.0}, {1.0, 2.0}));
  EXPECT_EQ(grid.cells(), 20u);
  EXPECT_EQ(grid.cellOf(std::vector{0.3, 1.9}), 1u * 5 + 4);   // floor(1.2), floor(4.75)
  EXPECT_EQ(grid.cellOf(std::vector{0.0, 0.0}), 0u);
  EXPECT_EQ(grid.cellOf(std::vector{0.25, 0.4}), 1u * 5 + 1);  // a lower cell edge belongs to its cell
  EXPECT_EQ(grid.cellOf(std::vector{1.0, 2.0}), 19u);          // the upper bound: the last cell
  EXPECT_EQ(grid.cellOf(std::vector{-7.0, 9.0}), 0u * 5 + 4);  // outside: clamped
  EXPECT_EQ(grid.cellOf(std::vector{1e300, -1e300}), 3u * 5 + 0);
  EXPECT_THROW((void)grid.cellOf(std::vector{0.5}), std::invalid_argument);
}

TEST(EliteGrid, AnEliteIsReplacedOnlyByAStrictlyBetterOne) {
  EliteGrid grid(gridOf({2}, {0.0}, {1.0}));
  EXPECT_TRUE(grid.offer(at(1, {0.1}, 1.0)));
  EXPECT_FALSE(grid.offer(at(2, {0.2}, 1.0)));  // a tie keeps the elite
  EXPECT_FALSE(grid.offer(at(3, {0.3}, 0.5)));
  Individual failed = at(4, {0.9}, 100.0);
  failed.failed = true;
  EXPECT_FALSE(grid.offer(failed));
  EXPECT_TRUE(grid.offer(at(5, {0.8}, -2.0)));  // an empty cell takes anything that did not fail
  EXPECT_TRUE(grid.offer(at(6, {0.4}, 3.0)));
  ASSERT_EQ(grid.filled(), 2u);
  EXPECT_DOUBLE_EQ(grid.coverage(), 1.0);
  EXPECT_EQ(grid.elite(0).id, 6u);  // cell 0, filled first
  EXPECT_EQ(grid.elite(1).id, 5u);
  EXPECT_EQ(grid.log().size(), 3u);  // ids 1, 5, 6
  EXPECT_EQ(grid.logCell(2), 0u);
  EXPECT_EQ(grid.qdScore(0.0), 3.0 + -2.0);
  EXPECT_EQ(grid.qdScore(-2.0), 5.0 + 0.0);
  EXPECT_EQ(grid.byObjective().front().id, 6u);

  EliteGrid again(gridOf({2}, {0.0}, {1.0}));
  again.restore(grid.log());
  EXPECT_EQ(again.elite(0).id, 6u);
  EXPECT_EQ(again.elite(1).id, 5u);
  // A log whose later entry does not beat its cell is not one the grid wrote.
  std::vector<Individual> forged = grid.log();
  std::swap(forged[0], forged[2]);
  EXPECT_THROW(again.restore(forged), std::invalid_argument);
  forged = grid.log();
  forged[1].behaviour[0] = std::numeric_limits<double>::quiet_NaN();  // a state's null read back
  EXPECT_THROW(again.restore(forged), std::invalid_argument);
}

TEST(Variation, TheChildIsTheNextDrawsOfIsoPlusLineAndStaysInItsBox) {
  const std::vector<double> lower{0.0, -1.0, 0.0}, upper{1.0, 1.0, 2.0 * std::numbers::pi};
  const std::vector<bool> periodic{false, false, true};
  MapElitesParams p;
  p.iso_sigma = 0.05;
  p.line_sigma = 0.3;
  const std::vector<double> x{0.5, 0.2, 6.0}, y{0.7, -0.4, 0.1};
  Rng rng(3, 0), same(3, 0);
  std::vector<double> child(3);
  isoLineChild(x, y, lower, upper, periodic, p, rng, child);
  const double line = p.line_sigma * same.normal();
  const double twoPi = 2.0 * std::numbers::pi;
  // Gene 2 is a phase: from 6.0 the short way to 0.1 is +0.1 + 2π − 6.0, not −5.9.
  const double towards[] = {0.2, -0.6, 0.1 + twoPi - 6.0};
  for (std::size_t j = 0; j < 3; ++j) {
    double z = x[j] + p.iso_sigma * (upper[j] - lower[j]) * same.normal() + line * towards[j];
    if (j == 2) z = wrapPeriodic(z, lower[j], upper[j]);
    EXPECT_NEAR(child[j], z, 1e-15) << "gene " << j;
  }
  // Without noise the child is its first parent.
  MapElitesParams still;
  still.iso_sigma = 0.0;
  still.line_sigma = 0.0;
  isoLineChild(x, y, lower, upper, periodic, still, rng, child);
  EXPECT_EQ(child, x);
  // Far beyond the bounds: a plain gene is clamped, a phase wraps.
  MapElitesParams wild;
  wild.iso_sigma = 50.0;
  for (int i = 0; i < 200; ++i) {
    isoLineChild(x, y, lower, upper, periodic, wild, rng, child);
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_GE(child[j], lower[j]);
      EXPECT_LE(child[j], upper[j]);
    }
    EXPECT_LT(child[2], upper[2]);
  }
}

TEST(Variation, NormalDrawsHaveUnitVarianceAndZeroMean) {
  Rng rng(5, 1);
  const int n = 200000;
  double sum = 0.0, squares = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    sum += z;
    squares += z * z;
  }
  // Standard errors: 1/√n for the mean, √(2/n) for the variance.
  EXPECT_NEAR(sum / n, 0.0, 4.0 / std::sqrt(n));
  EXPECT_NEAR(squares / n, 1.0, 4.0 * std::sqrt(2.0 / n));
}

// Behaviour = the genes on [0, 1]², objective x + y: the best point of a cell
// is its upper-right corner, so the cell's true maximum is known.
auto plane(bool reverse = false) {
  return testing::makeProblem(2, 0.0, 1.0, 2, [](auto x) { return testing::withGeneBehaviour(x, x[0] + x[1]); },
                              reverse);
}

Config mapElitesConfig(std::size_t cells, std::size_t batch, std::size_t generations) {
  Config c = testing::runConfig(Algorithm::map_elites, 9, 0, batch, generations);
  c.map_elites = gridOf({cells, cells}, {0.0, 0.0}, {1.0, 1.0});
  return c;
}

TEST(MapElites, EveryCellFillsWithAnEliteNearTheCellsMaximum) {
  constexpr std::size_t kCells = 5, kBatch = 25, kGenerations = 200;
  constexpr double kWidth = 1.0 / kCells;
  // The gap between a cell's maximum and its elite. Uniform sampling of the
  // same budget, 200 points a cell, leaves a mean gap of about
  // ∫ exp(−200 t² / (2 w²)) dt = (w/2)·√(2π/200) ≈ 0.0177; MAP-Elites must
  // climb to half of that on average, and no cell may be left far behind.
  constexpr double kMeanGap = 0.009, kWorstGap = 0.04;
  auto problem = plane();
  SearchRun run(mapElitesConfig(kCells, kBatch, kGenerations), problem);
  run.runToEnd();
  const EliteGrid& grid = run.grid();
  ASSERT_EQ(grid.filled(), kCells * kCells);
  double qd = 0.0, gaps = 0.0;
  for (std::size_t i = 0; i < grid.filled(); ++i) {
    const Individual& e = grid.elite(i);
    const std::size_t cell = grid.eliteCell(i);
    const double top = static_cast<double>(cell / kCells + 1) * kWidth + static_cast<double>(cell % kCells + 1) * kWidth;
    EXPECT_EQ(grid.cellOf(e.behaviour), cell);
    EXPECT_LE(e.objective, top + 1e-12) << "cell " << cell;
    EXPECT_LT(top - e.objective, kWorstGap) << "cell " << cell;
    gaps += top - e.objective;
    qd += e.objective;
  }
  EXPECT_LT(gaps / static_cast<double>(grid.filled()), kMeanGap);

  // The negative control: the same budget drawn uniformly misses the bound.
  EliteGrid uniform(run.config().map_elites);
  Rng rng(9, 0);
  for (std::uint64_t id = 1; id <= kBatch * kGenerations; ++id) {
    const double x = rng.uniform01(), y = rng.uniform01();
    uniform.offer(at(id, {x, y}, x + y));
  }
  double uniform_gaps = 0.0;
  for (std::size_t i = 0; i < uniform.filled(); ++i) {
    const std::size_t cell = uniform.eliteCell(i);
    uniform_gaps += static_cast<double>(cell / kCells + cell % kCells + 2) * kWidth - uniform.elite(i).objective;
  }
  EXPECT_GT(uniform_gaps / static_cast<double>(uniform.filled()), kMeanGap);
  const GenerationRecord& last = run.history().back();
  EXPECT_EQ(last.filled, 25u);
  EXPECT_EQ(last.coverage, 1.0);
  EXPECT_NEAR(last.qd_score, qd, 1e-12);
  EXPECT_EQ(last.best_objective, run.best().objective);
  EXPECT_GE(run.best().objective, 2.0 - kWorstGap);
  EXPECT_EQ(last.evaluations, kBatch * kGenerations);
  EXPECT_EQ(last.archive_size, grid.log().size());
  // The QD metrics never fall.
  for (std::size_t g = 1; g < run.history().size(); ++g) {
    EXPECT_GE(run.history()[g].filled, run.history()[g - 1].filled);
    EXPECT_GE(run.history()[g].qd_score, run.history()[g - 1].qd_score);
  }
  // The result list is the grid, best first.
  const std::vector<Individual> results = resultList(run);
  ASSERT_EQ(results.size(), 25u);
  EXPECT_EQ(results.front().id, run.best().id);
}

TEST(MapElites, TheFirstBatchIsUniformAndTheRestAreChildrenOfElites) {
  auto problem = plane();
  const Config c = mapElitesConfig(4, 6, 3);
  SearchRun run(c, problem);
  Rng rng(c.seed, c.run, c.stream);
  for (double x : run.positions()) EXPECT_EQ(x, rng.uniform01());  // [0, 1): lo + 1·u
  run.step();
  // The next batch from the grid after generation 0, with the run's stream.
  std::vector<double> expected(6 * 2);
  makeOffspring(run.grid(), 6, problem.lower(), problem.upper(), {}, c.map_elites, rng, expected);
  EXPECT_EQ(std::vector<double>(run.positions().begin(), run.positions().end()), expected);
}

TEST(MapElites, UntilAnEvaluationSucceedsItSamplesTheBoxAgain) {
  std::size_t calls = 0;
  auto problem = testing::makeProblem(2, 0.0, 1.0, 2, [&](auto x) {
    EvalResult r = testing::withGeneBehaviour(x, 1.0);
    r.failed = calls++ < 8;  // the whole first generation
    return r;
  });
  SearchRun run(mapElitesConfig(3, 8, 3), problem);
  run.step();
  EXPECT_EQ(run.grid().filled(), 0u);
  EXPECT_EQ(run.history().back().qd_score, 0.0);
  run.runToEnd();
  EXPECT_GT(run.grid().filled(), 0u);
}

TEST(MapElites, TheSameSeedGivesTheSameBitsWhateverTheEvaluationOrder) {
  auto forward = plane(false), backward = plane(true);
  SearchRun a(mapElitesConfig(6, 10, 20), forward), b(mapElitesConfig(6, 10, 20), backward);
  a.runToEnd();
  b.runToEnd();
  EXPECT_EQ(a.save().dump(), b.save().dump());
  Config other = mapElitesConfig(6, 10, 20);
  other.run = 1;
  SearchRun c(other, forward);
  c.runToEnd();
  EXPECT_NE(a.save().dump(), c.save().dump());  // the test can fail: another run, other bits
}

// The tail state leaves out the log of elites (its table holds it) and
// restores from it with every cell and the first-fill order.
TEST(MapElites, TheTailStateHoldsNoElitesAndRestoresFromTheLog) {
  auto problem = plane();
  SearchRun run(mapElitesConfig(6, 10, 30), problem);
  run.step();
  const std::size_t early = run.save(SearchRun::StateScope::tail).dump().size();
  for (int g = 0; g < 15; ++g) run.step();
  ASSERT_GT(run.grid().log().size(), 30u);
  const nlohmann::json tail = run.save(SearchRun::StateScope::tail);
  EXPECT_TRUE(tail["grid"]["entries"].empty());
  EXPECT_EQ(tail["grid"]["entries_from"], run.grid().log().size());
  EXPECT_LT(tail.dump().size(), early + 200) << "the state grew with the grid";
  auto fresh = plane();
  SearchRun resumed = SearchRun::restore(tail, fresh, run.history(), run.grid().log());
  EXPECT_EQ(resumed.save().dump(), run.save().dump());
  resumed.runToEnd();
  run.runToEnd();
  EXPECT_EQ(resumed.save().dump(), run.save().dump());
  std::vector<Individual> short_log = run.grid().log();
  short_log.pop_back();
  EXPECT_THROW(SearchRun::restore(run.save(SearchRun::StateScope::tail), fresh, run.history(), short_log),
               std::invalid_argument);
}

TEST(MapElites, BadGridsAreRefusedNamingTheField) {
  auto problem = plane();
  const auto refused = [&](Config c, const std::string& field) {
    try {
      SearchRun run(c, problem);
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  Config c = mapElitesConfig(4, 5, 2);
  c.map_elites.grid = {};
  c.map_elites.lower = c.map_elites.upper = {};
  refused(c, "map_elites.grid");
  c = mapElitesConfig(4, 5, 2);
  c.map_elites.grid = {4, 4, 4};  // three dimensions for a two-value behaviour
  c.map_elites.lower = {0, 0, 0};
  c.map_elites.upper = {1, 1, 1};
  refused(c, "map_elites.grid");
  c = mapElitesConfig(4, 5, 2);
  c.map_elites.grid = {0, 4};
  refused(c, "map_elites.grid[0]");
  c = mapElitesConfig(4, 5, 2);
  c.map_elites.grid = {1001, 1000};
  refused(c, "map_elites.grid");
  c = mapElitesConfig(4, 5, 2);
  c.map_elites.upper = {1.0, -1.0};
  refused(c, "map_elites.lower[1]");
  c = mapElitesConfig(4, 5, 2);
  c.map_elites.lower = {0.0};
  refused(c, "map_elites.lower");
  c = mapElitesConfig(4, 5, 2);
  c.map_elites.iso_sigma = -0.1;
  refused(c, "map_elites.iso_sigma");
  c = mapElitesConfig(4, 5, 2);
  c.map_elites.line_sigma = std::numeric_limits<double>::infinity();
  refused(c, "map_elites.line_sigma");
}

TEST(MapElites, ItsConfigRoundTripsAndOnlyItWritesItsSection) {
  Config c = mapElitesConfig(7, 5, 2);
  c.map_elites.iso_sigma = 0.015;
  c.map_elites.qd_offset = -3.25;
  const nlohmann::json j = configToJson(c);
  ASSERT_TRUE(j.contains("map_elites"));
  EXPECT_EQ(configToJson(configFromJson(j)), j);
  EXPECT_EQ(configFromJson(j).map_elites.grid, (std::vector<std::size_t>{7, 7}));
  EXPECT_FALSE(configToJson(testing::runConfig(Algorithm::ob_pso, 1, 0, 5, 2)).contains("map_elites"));
  nlohmann::json bad = j;
  bad["map_elites"]["grid"] = {7, -1};
  EXPECT_THROW(configFromJson(bad), std::invalid_argument);
  bad = j;
  bad["map_elites"]["cells"] = 3;
  EXPECT_THROW(configFromJson(bad), std::invalid_argument);
}

TEST(MapElites, TablesHoldTheQualityDiversityColumnsAndReadBackExactly) {
  auto problem = plane();
  SearchRun run(mapElitesConfig(4, 6, 5), problem);
  run.runToEnd();
  const std::string csv = generationsCsv(run.history(), true);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "generation,evaluations,best_objective,archive_size,mean_sparseness,threshold,species,failed,"
            "filled,coverage,qd_score");
  const std::vector<GenerationRecord> back = generationsFromCsv(csv, "t", true);
  ASSERT_EQ(back.size(), 5u);
  EXPECT_EQ(back.back().qd_score, run.history().back().qd_score);
  EXPECT_EQ(back.back().coverage, run.history().back().coverage);
  EXPECT_EQ(back.back().filled, run.history().back().filled);
  const TableLayout layout{{"x", "y"}, 2, {}};
  const std::string log = eliteLogCsv(run.grid(), layout);
  EXPECT_EQ(log.substr(0, log.find('\n')), "cell,id,objective,x,y,b1,b2");
  const std::vector<Individual> entries = eliteLogFromCsv(log, "t", layout);
  ASSERT_EQ(entries.size(), run.grid().log().size());
  EliteGrid rebuilt(run.config().map_elites);
  rebuilt.restore(entries);
  EXPECT_EQ(rebuilt.qdScore(0.0), run.grid().qdScore(0.0));
  EXPECT_THROW(eliteLogFromCsv(archiveCsv(entries, layout), "t", layout), InputError);  // the novelty header
}

}  // namespace
}  // namespace ubot::search
