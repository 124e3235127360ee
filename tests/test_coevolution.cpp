// Co-evolution's genome, operators and validity rule, and the outer loop with
// a stand-in for the inner search: every configuration handed to the control
// search passes the checks on its own, refused draws are counted and never
// searched, the written configuration files read back to the same robots.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

#include "test_models.hpp"
#include "ubot/catalogue.hpp"
#include "ubot/coevolution.hpp"
#include "ubot/configuration_json.hpp"
#include "ubot/configuration_mutation.hpp"
#include "ubot/fitness_oracle.hpp"
#include "ubot/robot.hpp"

namespace {

namespace fs = std::filesystem;

const ubot::ModuleDescription& desc() {
  static const ubot::ModuleDescription d = testing_models::moduleDescription();
  return d;
}

ubot::ValidityRule rule(int lo, int hi, ubot::ControllerType c = ubot::ControllerType::Wave) {
  return {&desc(), c, lo, hi};
}

ubot::ConfigurationGenome fromCode(const std::string& code) { return ubot::genomeFromCode(code, "test"); }

std::string freshDir(const std::string& name) {
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/coevolution-tests/" + name;
  fs::remove_all(dir);
  fs::create_directories(fs::path(dir).parent_path());
  return dir;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ConfigurationJson, CatalogueConfigurationsReadBackEqual) {
  for (const std::string& name : ubot::catalogueNames()) {
    const ubot::Configuration c = ubot::findConfiguration(desc(), name);
    const ubot::Configuration back = ubot::parseConfiguration(desc(), ubot::configurationJson(desc(), c), "back.json");
    EXPECT_TRUE(ubot::sameConfiguration(c, back)) << name;
    EXPECT_EQ(back.name, c.name);
    // A negative control: one turn changed is another configuration.
    ubot::Configuration turned = c;
    if (!turned.connections.empty()) {
      turned.connections.back().turn_deg = (turned.connections.back().turn_deg + 90) % 360;
      EXPECT_FALSE(ubot::sameConfiguration(c, turned)) << name;
    }
  }
}

TEST(ConfigurationJson, RandomGenomesReadBackEqualWithTheirPoses) {
  ubot::search::Rng rng(7, 0);
  for (ubot::ControllerType type : {ubot::ControllerType::Wave, ubot::ControllerType::TwoJointWave}) {
    for (int i = 0; i < 40; ++i) {
      const ubot::Drawn d = ubot::validRandomGenome(rule(1, 10, type), rng, 200);
      ASSERT_TRUE(d.genome);
      ubot::Configuration c = ubot::toConfiguration(*d.genome, type, "random");
      ubot::checkConfiguration(desc(), c);
      const ubot::Configuration back =
          ubot::parseConfiguration(desc(), ubot::configurationJson(desc(), c, "about"), "back.json");
      ASSERT_TRUE(ubot::sameConfiguration(c, back)) << ubot::genomeCode(*d.genome);
      ASSERT_EQ(back.module_pose.size(), c.module_pose.size());
      for (std::size_t m = 0; m < c.module_pose.size(); ++m) {
        EXPECT_EQ(back.module_pose[m].p, c.module_pose[m].p);
        EXPECT_EQ(back.module_pose[m].R, c.module_pose[m].R);
      }
      EXPECT_EQ(ubot::genomeFromCode(ubot::genomeCode(*d.genome), "code"), *d.genome);
    }
  }
}

TEST(ConfigurationGenome, CodeReadsBackAndBadCodesAreRefused) {
  const std::string worm3 = "2 0:P10.end>P00.end@0/2 1:P10.end>P00.end@90/1";
  const ubot::ConfigurationGenome g = fromCode(worm3);
  ASSERT_EQ(g.modules.size(), 3u);
  EXPECT_EQ(g.modules[2].parent, 1);
  EXPECT_EQ(g.modules[2].turn_deg, 90);
  EXPECT_EQ(ubot::locomotiveJoints(g), 5);
  EXPECT_EQ(ubot::genomeCode(g), worm3);
  EXPECT_THROW(fromCode(""), ubot::InputError);
  EXPECT_THROW(fromCode("3"), ubot::InputError);
  EXPECT_THROW(fromCode("1 1:P10.end>P00.end@0/1"), ubot::InputError);  // parent not earlier
  EXPECT_THROW(fromCode("1 0:P10.end-P00.end@0/1"), ubot::InputError);
}

TEST(ValidityRule, RefusesEachWayAGenomeCanBeWrong) {
  EXPECT_EQ(ubot::whyInvalid(rule(1, 4), fromCode("1 0:P10.end>P00.end@0/0")), "");
  EXPECT_EQ(ubot::whyInvalid(rule(3, 4), fromCode("1 0:P10.end>P00.end@0/0")), "2 modules; allowed 3 .. 4");
  EXPECT_EQ(ubot::whyInvalid(rule(1, 1), fromCode("1 0:P10.end>P00.end@0/0")), "2 modules; allowed 1 .. 1");
  EXPECT_EQ(ubot::whyInvalid(rule(1, 4), fromCode("0 0:P10.end>P00.end@0/0")), "no locomotive joint");
  EXPECT_EQ(ubot::whyInvalid(rule(1, 4), fromCode("1 0:P10.end>P00.end@45/0")),
            "module 1: turn 45; allowed 0, 90, 180, 270");
  EXPECT_EQ(ubot::whyInvalid(rule(1, 4), fromCode("1 0:P10.top>P00.end@0/0")), "module 1: unknown face");
  // The configuration checks: a face used twice, boxes overlapping, a controller that does not fit.
  EXPECT_NE(ubot::whyInvalid(rule(1, 4), fromCode("1 0:P10.end>P00.end@0/0 0:P10.end>P00.end@0/0"))
                .find("is already used"),
            std::string::npos);
  EXPECT_NE(ubot::whyInvalid(rule(1, 6), fromCode("1 0:P10.end>P00.end@0/1 1:P10.side>P00.end@0/1 "
                                                  "2:P10.side>P00.end@0/1 3:P10.side>P00.end@0/1"))
                .find("overlaps"),
            std::string::npos);
  EXPECT_NE(ubot::whyInvalid(rule(1, 4, ubot::ControllerType::TwoJointWave), fromCode("1 0:P10.end>P00.end@0/1"))
                .find("no module has a locomotive J10"),
            std::string::npos);
}

TEST(ConfigurationMutation, OperatorsDoWhatTheySay) {
  ubot::search::Rng rng(3, 0);
  const ubot::ConfigurationGenome worm3 = fromCode("2 0:P10.end>P00.end@0/2 1:P10.end>P00.end@0/2");
  std::map<std::string, int> seen;
  for (int i = 0; i < 400; ++i) {
    const ubot::Mutation m = ubot::mutate(worm3, rule(2, 4), rng);
    ++seen[m.op];
    const std::size_t n = m.genome.modules.size();
    const std::size_t expected = m.op == "add-module" ? 4 : m.op == "remove-leaf" ? 2 : 3;
    EXPECT_EQ(n, expected) << m.op;
    if (m.op == "locomotion") {
      int changed = 0;
      for (std::size_t k = 0; k < n; ++k) changed += m.genome.modules[k].locomotion != worm3.modules[k].locomotion;
      EXPECT_EQ(changed, 1);
    }
    for (std::size_t k = 1; k < n; ++k) EXPECT_LT(m.genome.modules[k].parent, static_cast<int>(k));
  }
  EXPECT_EQ(seen.size(), 4u);
  // At the budget's edges the operators that would leave it do not apply.
  for (int i = 0; i < 100; ++i) {
    EXPECT_NE(ubot::mutate(worm3, rule(3, 3), rng).op, "add-module");
    EXPECT_NE(ubot::mutate(worm3, rule(3, 3), rng).op, "remove-leaf");
  }
}

// Scores a configuration without physics, and checks on its own every
// configuration it is given: rebuilt from its file text (parseConfiguration
// runs checkConfiguration), within the budget, with a locomotive joint.
struct CheckingSearch {
  int lo, hi;
  std::mutex mutex;
  int calls = 0, failures = 0;

  ubot::ControlResult operator()(const ubot::Configuration& c, const std::vector<double>& inherited, std::uint64_t) {
    bool ok = true;
    try {
      const ubot::Configuration back = ubot::parseConfiguration(desc(), ubot::configurationJson(desc(), c), "x.json");
      const int n = static_cast<int>(back.modules.size());
      int loco = 0;
      for (const ubot::ConfigModule& m : back.modules) loco += m.loco00 + m.loco10;
      ok = n >= lo && n <= hi && loco >= 1;
    } catch (const ubot::InputError&) {
      ok = false;
    }
    int loco = 0;
    for (const ubot::ConfigModule& m : c.modules) loco += m.loco00 + m.loco10;
    const std::lock_guard lock(mutex);
    ++calls;
    failures += !ok;
    // More modules and joints walk further; inherited genes are passed on.
    return {inherited.empty() ? std::vector<double>{0, 0.5, 1} : inherited,
            static_cast<double>(c.modules.size()) + 0.125 * loco, 1};
  }
};

TEST(Coevolution, EveryConfigurationSearchedPassesTheChecksAndRefusalsAreCounted) {
  std::size_t rejected = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const std::string dir = freshDir("checked-" + std::to_string(seed));
    ubot::CoevolveOptions o;
    o.generations = 15;
    o.population = 4;
    o.offspring = 8;
    o.min_modules = 2;
    o.max_modules = 7;
    o.seconds = 1;
    o.seed = seed;
    o.controller = seed % 2 ? "wave" : "two-joint-wave";
    o.out = dir;
    o.threads = 2;
    auto checking = std::make_shared<CheckingSearch>();
    checking->lo = 2;
    checking->hi = 7;
    ubot::Coevolution co(o, [checking](const ubot::Configuration& c, const std::vector<double>& g, std::uint64_t id) {
      return (*checking)(c, g, id);
    });
    co.evolve();
    ASSERT_TRUE(co.done());
    EXPECT_EQ(checking->failures, 0) << "seed " << seed;
    std::size_t evaluated = 0;
    double best = -1;
    for (const ubot::CoevolutionGeneration& h : co.history()) {
      evaluated += h.evaluated;
      rejected += h.rejected;
      EXPECT_GE(h.best.distance, best) << "(mu + lambda) keeps its best";
      best = h.best.distance;
    }
    EXPECT_EQ(static_cast<std::size_t>(checking->calls), evaluated) << "one search per evaluated candidate";
    // Every file written: the configurations load, every code in the tables passes the rule.
    const ubot::ValidityRule r = rule(2, 7, o.controller == "wave" ? ubot::ControllerType::Wave
                                                                  : ubot::ControllerType::TwoJointWave);
    for (std::size_t k = 1; k <= 4; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "/best-%03zu.json", k);
      EXPECT_NO_THROW(ubot::loadConfiguration(desc(), dir + name)) << name;
    }
    std::size_t rows = 0;
    for (std::size_t g = 0; g <= 15; ++g) {
      char name[32];
      std::snprintf(name, sizeof name, "/generation-%03zu.csv", g);
      std::istringstream csv(readFile(dir + name));
      std::string line;
      std::getline(csv, line);
      std::set<std::string> codes;
      while (std::getline(csv, line)) {
        std::vector<std::string> cells;
        std::stringstream s(line);
        for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
        ASSERT_GE(cells.size(), 9u);
        EXPECT_EQ(ubot::whyInvalid(r, ubot::genomeFromCode(cells[8], name)), "") << cells[8];
        EXPECT_TRUE(codes.insert(cells[8]).second) << name << ": a body evaluated twice in one generation";
        ++rows;
      }
    }
    EXPECT_EQ(rows, evaluated);
    std::istringstream best_csv(readFile(dir + "/best.csv"));
    std::set<std::string> bodies;
    std::string line;
    for (std::getline(best_csv, line); std::getline(best_csv, line);) {
      std::stringstream s(line);
      std::string code;
      for (int k = 0; k <= 7; ++k) std::getline(s, code, ',');
      EXPECT_TRUE(bodies.insert(code).second) << "the population holds " << code << " twice";
    }
    EXPECT_EQ(bodies.size(), 4u);
  }
  EXPECT_GT(rejected, 0u) << "the operators do propose invalid configurations, which were refused";
}

// The inner search's particle 0 starts on the inherited genes: one particle
// for one generation evaluates exactly them; a larger search never ends
// below them.
TEST(Coevolution, InnerSearchStartsOnTheInheritedGenes) {
  const ubot::EpisodeSettings settings{1.0, desc().sample_period};
  ubot::Configuration worm3 = ubot::toConfiguration(
      fromCode("2 0:P10.end>P00.end@0/2 1:P10.end>P00.end@0/2"), ubot::ControllerType::Wave, "worm3");
  ubot::checkConfiguration(desc(), worm3);
  const std::vector<double> inherited{-0.2, 1.1, 0.7};
  const ubot::FitnessOracle oracle(ubot::buildRobot(desc(), worm3), ubot::ControllerType::Wave, settings);
  const double alone = oracle.evaluate(inherited, 1).front().distance;
  const ubot::ControlResult one =
      ubot::psoControlSearch(desc(), ubot::ControllerType::Wave, settings, 1, 1, 1)(worm3, inherited, 5);
  EXPECT_EQ(one.genes, inherited);
  EXPECT_EQ(one.distance, alone);
  EXPECT_EQ(one.episodes, 1u);
  const ubot::ControlResult more =
      ubot::psoControlSearch(desc(), ubot::ControllerType::Wave, settings, 1, 4, 3)(worm3, inherited, 5);
  EXPECT_GE(more.distance, alone);
  EXPECT_EQ(more.episodes, 12u);
  // Without inherited genes the swarm is the run's own random draw.
  const ubot::ControlResult fresh =
      ubot::psoControlSearch(desc(), ubot::ControllerType::Wave, settings, 1, 1, 1)(worm3, {}, 5);
  EXPECT_NE(fresh.genes, inherited);
}

TEST(Coevolution, RefusesOptionsOutsideTheirRanges) {
  const auto error = [](auto change) {
    ubot::CoevolveOptions o;
    o.out = freshDir("refused");
    change(o);
    try {
      ubot::Coevolution co(o);
    } catch (const ubot::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(error([](auto& o) { o.controller = "independent"; }),
            "--controller independent: allowed wave, two-joint-wave (their genes do not depend on the "
            "configuration, so a child can inherit its parent's)");
  EXPECT_EQ(error([](auto& o) { o.min_modules = 0; }), "--min-modules 0: allowed 1 .. 64");
  EXPECT_EQ(error([](auto& o) { o.min_modules = 5, o.max_modules = 4; }), "--max-modules 4: allowed 5 .. 64");
  EXPECT_EQ(error([](auto& o) { o.population = 0; }), "--population 0: allowed 1 .. 1000");
  EXPECT_EQ(error([](auto& o) { o.seconds = 0.5; }),
            "--seconds 0.500000: allowed 1.000000 (the module file's sample period) .. 3600");
  EXPECT_FALSE(fs::exists(freshDir("refused") + "/coevolution.json"));
}

}  // namespace
