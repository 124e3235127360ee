// Resumable runs (save mid-run, restore, continue → bit-identical), exact
// number round-trips, and the errors bad configurations raise.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "deceptive_maze.hpp"
#include "search/hexfloat.hpp"
#include "search/run.hpp"
#include "test_problems.hpp"

namespace ubot::search {
namespace {

using nlohmann::json;

auto rastriginWithBehaviour() {
  return testing::makeProblem(3, -5.12, 5.12, 3, [](auto x) {
    EvalResult r = testing::withGeneBehaviour(x, -testing::rastrigin(x));
    r.failed = x[0] > 4.0;  // some failures, so −inf fitness goes through the state too
    return r;
  });
}

Config configFor(Algorithm algorithm) {
  Config c;
  c.algorithm = algorithm;
  c.seed = 11;
  c.run = 5;
  c.pso.particles = 16;
  c.generations = 30;
  c.hybrid.novelty_generations = 12;  // the switch falls between save and the end
  c.hybrid.objective_generations = 18;
  if (algorithm == Algorithm::map_elites) {
    c.map_elites.grid = {3, 4, 5};
    c.map_elites.lower = {-5.12, -5.12, -5.12};
    c.map_elites.upper = {5.12, 5.12, 5.12};
  }
  return c;
}

class SaveRestore : public ::testing::TestWithParam<Algorithm> {};

TEST_P(SaveRestore, ContinuingARestoredRunIsBitIdentical) {
  const Config c = configFor(GetParam());
  auto problem = rastriginWithBehaviour();
  SearchRun whole(c, problem);
  whole.runToEnd();

  for (std::size_t cut : {std::size_t{0}, std::size_t{1}, std::size_t{9}, std::size_t{12}, std::size_t{29}}) {
    SearchRun first(c, problem);
    for (std::size_t g = 0; g < cut; ++g) first.step();
    const std::string saved = first.save().dump();
    auto fresh_problem = rastriginWithBehaviour();  // as after a restart
    SearchRun resumed = SearchRun::restore(json::parse(saved), fresh_problem);
    EXPECT_EQ(resumed.save().dump(), saved) << "restore(save()) must reproduce the state";
    resumed.runToEnd();
    EXPECT_EQ(resumed.save().dump(), whole.save().dump()) << "cut at " << cut;
    EXPECT_EQ(resumed.best().objective, whole.best().objective);
  }
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, SaveRestore,
                         ::testing::Values(Algorithm::ob_pso, Algorithm::bsb_pso, Algorithm::spso,
                                           Algorithm::hybrid, Algorithm::map_elites),
                         [](const auto& info) {
                           std::string name(to_string(info.param));
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

// The archive's window counters, floor and random additions go through the
// state too: short windows so they straddle the cuts.
TEST(SaveRestore, ArchiveRulesMidWindowAreBitIdentical) {
  for (NoveltyRule rule : {NoveltyRule::lehman_stanley_2011, NoveltyRule::per_generation}) {
    Config c = configFor(Algorithm::bsb_pso);
    c.novelty.rule = rule;
    c.novelty.window_evaluations = 40;
    c.novelty.stall_windows = 2;
    c.novelty.stall_generations = 2;
    c.novelty.random_add_probability = 0.05;
    auto problem = rastriginWithBehaviour();
    SearchRun whole(c, problem);
    whole.runToEnd();
    for (std::size_t cut : {std::size_t{1}, std::size_t{7}, std::size_t{20}}) {
      SearchRun first(c, problem);
      for (std::size_t g = 0; g < cut; ++g) first.step();
      const std::string saved = first.save().dump();
      auto fresh_problem = rastriginWithBehaviour();
      SearchRun resumed = SearchRun::restore(json::parse(saved), fresh_problem);
      EXPECT_EQ(resumed.save().dump(), saved);
      resumed.runToEnd();
      EXPECT_EQ(resumed.save().dump(), whole.save().dump()) << to_string(rule) << ", cut at " << cut;
    }
  }
}

// A tail state holds neither the earlier generation records nor the archive:
// its size stays flat while the archive grows, and with both lists given back
// it restores the whole run.
TEST(SaveRestore, TailStateStaysSmallAndRestoresWithItsLists) {
  const Config c = configFor(Algorithm::bsb_pso);
  auto problem = rastriginWithBehaviour();
  SearchRun run(c, problem);
  run.step();
  const std::size_t early = run.save(SearchRun::StateScope::tail).dump().size();
  const std::size_t early_entries = run.archive().entries().size();
  for (int g = 0; g < 20; ++g) run.step();
  ASSERT_GT(run.archive().entries().size(), early_entries + 10);  // each entry is > 200 bytes of JSON
  const json tail = run.save(SearchRun::StateScope::tail);
  EXPECT_TRUE(tail["archive"]["entries"].empty());
  EXPECT_EQ(tail["archive"]["entries_from"], run.archive().entries().size());
  EXPECT_LT(tail.dump().size(), early + 200) << "the state grew with the archive";
  std::vector<Individual> archived = run.archive().entries();
  archived.push_back(archived.front());  // extra entries (a kill after an append) are ignored
  auto fresh_problem = rastriginWithBehaviour();
  const SearchRun resumed = SearchRun::restore(tail, fresh_problem, run.history(), archived);
  EXPECT_EQ(resumed.save().dump(), run.save().dump());
  archived.resize(run.archive().entries().size() - 1);
  EXPECT_THROW(SearchRun::restore(tail, fresh_problem, run.history(), archived), std::invalid_argument);
}

TEST(RunState, RestoreRejectsAnotherProblemShape) {
  auto problem = rastriginWithBehaviour();
  SearchRun r(configFor(Algorithm::bsb_pso), problem);
  r.step();
  const json saved = r.save();
  auto other = testing::makeProblem(3, -5.0, 5.0, 3, [](auto x) { return testing::withGeneBehaviour(x, 0.0); });
  EXPECT_THROW(SearchRun::restore(saved, other), std::invalid_argument);
  json broken = saved;
  broken["format"] = "something else";
  EXPECT_THROW(SearchRun::restore(broken, problem), std::invalid_argument);
  broken = saved;
  broken["swarm"]["position"][0] = 1.5;  // a bare number, not a hex-float string
  EXPECT_THROW(SearchRun::restore(broken, problem), std::invalid_argument);
}

TEST(RunState, StepAfterTheEndThrows) {
  auto problem = rastriginWithBehaviour();
  Config c = configFor(Algorithm::ob_pso);
  c.generations = 2;
  SearchRun r(c, problem);
  r.runToEnd();
  EXPECT_TRUE(r.done());
  EXPECT_THROW(r.step(), std::logic_error);
}

TEST(HexFloat, RoundTripsExactlyIncludingSpecials) {
  const double values[] = {0.0, -0.0, 1.0, 0.1, -2.5e-310, 1.7976931348623157e308,
                           std::numeric_limits<double>::min(), 0.7298, 1.49618,
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  for (double v : values) {
    const double back = fromHexString(toHexString(v), "test");
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(v)) << toHexString(v);
  }
  EXPECT_TRUE(std::isnan(fromHexString(toHexString(std::nan("")), "test")));
  EXPECT_EQ(toHexString(3.0), "0x1.8p+1");
  EXPECT_THROW(fromHexString("1.5", "x"), std::invalid_argument);
  EXPECT_THROW(fromHexString("0x1.8p+1junk", "x"), std::invalid_argument);
}

TEST(ConfigJson, RoundTripsExactly) {
  Config c;
  c.algorithm = Algorithm::hybrid;
  c.seed = 18446744073709551615ull;
  c.run = 3;
  c.pso.inertia = 0.1 + 0.2;  // not a short decimal
  c.pso.velocity_fraction = 1.0 / 3.0;
  c.novelty.initial_threshold = 2.0 / 7.0;
  c.species.radius = std::nextafter(0.1, 1.0);
  c.novelty.rule = NoveltyRule::per_generation;
  c.novelty.threshold_floor = 1.0 / 3.0;
  c.novelty.random_add_probability = 0.1 + 0.2;
  const Config back = configFromJson(json::parse(configToJson(c).dump()));
  EXPECT_EQ(configToJson(back), configToJson(c));
  EXPECT_EQ(back.pso.inertia, c.pso.inertia);
  EXPECT_EQ(back.pso.velocity_fraction, c.pso.velocity_fraction);
  EXPECT_EQ(back.species.radius, c.species.radius);
  EXPECT_EQ(back.seed, c.seed);
}

TEST(ConfigJson, MissingKeysTakeDefaults) {
  const Config c = configFromJson(json::parse(R"({"algorithm": "bsb-pso", "novelty": {"k": 7}})"));
  EXPECT_EQ(c.algorithm, Algorithm::bsb_pso);
  EXPECT_EQ(c.novelty.k, 7u);
  EXPECT_EQ(c.pso.particles, 30u);
  EXPECT_EQ(c.pso.inertia, 0.7298);
  EXPECT_EQ(c.pso.cognitive, 1.49618);
  EXPECT_EQ(c.novelty.add_limit, 4u);
  EXPECT_EQ(c.novelty.rule, NoveltyRule::lehman_stanley_2011);
  EXPECT_EQ(c.novelty.window_evaluations, 250u);
  EXPECT_EQ(c.novelty.stall_windows, 10u);
  EXPECT_EQ(c.novelty.random_add_probability, 0.0);
  EXPECT_EQ(c.species.radius, 0.0);
  EXPECT_EQ(c.species.radius_fraction, 0.1);
  EXPECT_EQ(configFromJson(json::parse(R"({"novelty": {"rule": "per-generation"}})")).novelty.rule,
            NoveltyRule::per_generation);
}

// Runs f and checks it throws std::invalid_argument whose message contains every `parts`.
template <class F>
void expectInvalid(F f, std::initializer_list<const char*> parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    for (const char* part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(BadConfig, ZeroParticles) {
  Config c;
  c.pso.particles = 0;
  expectInvalid([&] { validate(c); }, {"pso.particles", "at least 1"});
  c.algorithm = Algorithm::bsb_pso;
  c.pso.particles = 1;
  expectInvalid([&] { validate(c); }, {"pso.particles", "at least 2"});
}

TEST(BadConfig, ASwarmBeyondTheLimit) {
  Config c;
  c.pso.particles = kMaxParticles + 1;
  expectInvalid([&] { validate(c); }, {"pso.particles", "at most 100000"});
  c.pso.particles = kMaxParticles;
  EXPECT_NO_THROW(validate(c));
}

TEST(BadConfig, ZeroNeighbours) {
  Config c;
  c.algorithm = Algorithm::bsb_pso;
  c.novelty.k = 0;
  expectInvalid([&] { validate(c); }, {"novelty.k", "at least 1"});
  auto problem = testing::DeceptiveMaze();
  expectInvalid([&] { SearchRun r(c, problem); }, {"novelty.k"});
}

TEST(BadConfig, UnknownAlgorithmName) {
  expectInvalid([] { parseAlgorithm("pso"); },
                 {"algorithm", "'pso'", "ob-pso", "bsb-pso", "spso", "hybrid"});
  expectInvalid([] { configFromJson(json::parse(R"({"algorithm": "novelty"})")); },
                 {"algorithm", "allowed values"});
  EXPECT_EQ(parseAlgorithm("spso"), Algorithm::spso);
}

TEST(BadConfig, UnknownOrMistypedKey) {
  expectInvalid([] { configFromJson(json::parse(R"({"pso": {"particle": 3}})")); },
                 {"pso.particle", "unknown key", "particles"});
  expectInvalid([] { configFromJson(json::parse(R"({"pso": {"particles": -3}})")); },
                 {"pso.particles", "non-negative integer"});
  expectInvalid([] { configFromJson(json::parse(R"({"novelty": {"raise_factor": 0.5}})")); },
                 {"novelty.raise_factor"});
  expectInvalid([] { configFromJson(json::parse(R"({"novelty": {"rule": "lehman"}})")); },
                 {"novelty.rule", "lehman-stanley-2011", "per-generation"});
  expectInvalid([] { configFromJson(json::parse(R"({"novelty": {"random_add_probability": 1.5}})")); },
                 {"novelty.random_add_probability"});
  expectInvalid([] { configFromJson(json::parse(R"({"novelty": {"stall_window": 3}})")); },
                 {"novelty.stall_window", "unknown key"});
}

TEST(BadConfig, BehaviourDimensionMismatch) {
  // Novelty needs a behaviour ...
  auto none = testing::makeProblem(2, -1, 1, 0, [](auto) { return EvalResult{{}, 0.0, false, {}}; });
  Config c;
  c.algorithm = Algorithm::bsb_pso;
  expectInvalid([&] { SearchRun r(c, none); }, {"behaviour_dim", "bsb-pso"});
  // ... and evaluations must deliver the declared dimension.
  auto wrong = testing::makeProblem(2, -1, 1, 3, [](auto x) { return testing::withGeneBehaviour(x, 0.0); });
  SearchRun r(c, wrong);
  expectInvalid([&] { r.step(); }, {"EvalResult.behaviour", "behaviour_dim", "3"});
}

TEST(BadConfig, ProblemBounds) {
  auto f = [](auto) { return EvalResult{}; };
  using P = testing::FunctionProblem<decltype(f)>;
  expectInvalid([&] { P p({}, {}, 0, f); }, {"Problem.lower"});
  expectInvalid([&] { P p({0.0, 0.0}, {1.0}, 0, f); }, {"Problem.upper"});
  expectInvalid([&] { P p({1.0}, {1.0}, 0, f); }, {"gene 0", "lower < upper"});
}

}  // namespace
}  // namespace ubot::search
