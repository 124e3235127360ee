// The grid files of `ubot reproduce`: the shipped ones read and refer to what
// they should, and a bad grid is refused naming its field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "search/input_error.hpp"
#include "ubot/module_description.hpp"
#include "ubot/reproduction_grid.hpp"

namespace ubot {
namespace {

namespace fs = std::filesystem;

const std::string kGrids = std::string(UBOT_DATA_DIR) + "/grids/";

std::string writeGrid(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "ubot-grid-test";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file.string();
}

// A small valid grid; `extra` goes into the top-level object.
std::string grid(const std::string& experiments, const std::string& claims, const std::string& extra = "") {
  return R"({"format": "ubot-reproduction-grid", "version": 1,
    "defaults": {"particles": 4, "runs": 2, "generations": 2, "seed": 5, "seconds": 1},)" +
         extra + R"("experiments": [)" + experiments + R"(], "claims": [)" + claims + "]}";
}

const std::string kTwo =
    R"({"name": "ob", "robot": "worm-4", "controller": "wave", "algorithm": "ob-pso"},
       {"name": "rs", "robot": "worm-4", "controller": "wave", "algorithm": "random"})";

std::string errorOf(const std::string& text) {
  try {
    (void)readGrid(writeGrid("bad.json", text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ReproductionGrid, ThePapersGridHoldsEveryExperimentAndClaim) {
  const ReproductionGrid g = readGrid(kGrids + "paper.json");
  // Figure 7: 3 worms x 2 controllers x 6; typical: 4 x 6; Tables 2-3: 4.
  EXPECT_EQ(g.experiments.size(), 36u + 24u + 4u);
  std::set<std::string> seeds_seen;
  for (const GridExperiment& e : g.experiments) {
    EXPECT_EQ(e.options.particles, 20);
    EXPECT_EQ(e.options.runs, 30);
    EXPECT_EQ(e.options.generations, 500);
    EXPECT_TRUE(seeds_seen.insert(std::to_string(e.options.seed)).second) << e.name;
  }
  std::map<ClaimTest, int> tests;
  for (const GridClaim& c : g.claims) {
    ++tests[c.test];
    if (c.test != ClaimTest::rolling && c.test != ClaimTest::reach) {
      EXPECT_FALSE(c.baseline.empty()) << c.id << ": every comparison is read against random search";
    }
    if (!c.baseline.empty()) {
      EXPECT_EQ(gridExperiment(g, c.baseline).options.algorithm, "random") << c.id;
    }
  }
  EXPECT_EQ(tests[ClaimTest::better], 4);          // worm-8 wave b1, b2; snake-like b1, b2
  EXPECT_EQ(tests[ClaimTest::no_advantage], 10);   // worm-8 wave b3, b4; four-legged and long-cross b1-4
  EXPECT_EQ(tests[ClaimTest::no_difference], 20);  // worm-4, worm-16 wave; every worm independent
  EXPECT_EQ(tests[ClaimTest::reach], 5);
  EXPECT_EQ(tests[ClaimTest::sooner], 2);
  EXPECT_EQ(tests[ClaimTest::more_diverse], 2);
  EXPECT_EQ(tests[ClaimTest::more_pattern_runs], 2);
  EXPECT_EQ(tests[ClaimTest::rolling], 1);
}

TEST(ReproductionGrid, TheSensitivityGridsVariantsAreModuleFilesWithTheirFieldsChanged) {
  const ReproductionGrid g = readGrid(kGrids + "sensitivity.json");
  EXPECT_EQ(g.experiments.size(), 36u);
  ASSERT_EQ(g.modules.size(), 8u);
  const ModuleDescription reference = loadModuleDescription(std::string(UBOT_DATA_DIR) + "/ubot-module.json");
  for (const ModuleVariant& v : g.modules) {
    const ModuleDescription m = parseModuleDescription(moduleVariantText(v, g.file), v.name);
    const auto want = [&](const char* field, double fallback) {
      return v.set.contains(field) ? (v.set.at(field).is_string() ? INFINITY : v.set.at(field).get<double>()) : fallback;
    };
    EXPECT_EQ(m.servo.stall_torque, want("servo.stall_torque", reference.servo.stall_torque)) << v.name;
    EXPECT_EQ(m.servo.no_load_speed, want("servo.no_load_speed", reference.servo.no_load_speed)) << v.name;
    EXPECT_EQ(m.options.contact.ground_friction, want("world.ground_friction", reference.options.contact.ground_friction)) << v.name;
    EXPECT_EQ(m.servo.kp, reference.servo.kp) << v.name;  // nothing else moves
    EXPECT_EQ(m.options.dt, reference.options.dt) << v.name;
  }
}

TEST(ReproductionGrid, ScaleOnTheCommandLineReplacesTheGrids) {
  const ReproductionGrid g = readGrid(kGrids + "paper.json", {10, 100, 8});
  for (const GridExperiment& e : g.experiments) {
    EXPECT_EQ(e.options.runs, 10);
    EXPECT_EQ(e.options.generations, 100);
    EXPECT_EQ(e.options.particles, 8);
  }
}

TEST(ReproductionGrid, OnlyKeepsTheSelectedExperimentsAndTheClaimsOnThemAlone) {
  const ReproductionGrid g = selectExperiments(readGrid(kGrids + "paper.json"), {"fig7-worm8-wave-*"});
  EXPECT_EQ(g.experiments.size(), 6u);
  // Figure 7's worm-8 wave claims (4), Figure 8's (7) and the rolling one.
  EXPECT_EQ(g.claims.size(), 12u);
  EXPECT_EQ(g.claims.size() + g.claims_left_out.size(), 46u);
  for (const GridClaim& c : g.claims) {
    std::vector<std::string> uses = c.experiments;
    for (const std::string& x : {c.a, c.b, c.baseline})
      if (!x.empty()) uses.push_back(x);
    for (const std::string& x : uses) EXPECT_EQ(x.rfind("fig7-worm8-wave-", 0), 0u) << c.id << " uses " << x;
  }
  EXPECT_THROW((void)selectExperiments(g, {"nothing-*"}), InputError);
}

TEST(ReproductionGrid, SeedsComeFromTheNameNotThePosition) {
  const ReproductionGrid a = readGrid(writeGrid("a.json", grid(kTwo, "")));
  const ReproductionGrid b = readGrid(writeGrid("b.json", grid(
      R"({"name": "rs", "robot": "worm-4", "controller": "wave", "algorithm": "random"},
         {"name": "ob", "robot": "worm-4", "controller": "wave", "algorithm": "ob-pso"})", "")));
  EXPECT_EQ(gridExperiment(a, "ob").options.seed, gridExperiment(b, "ob").options.seed);
  EXPECT_NE(gridExperiment(a, "ob").options.seed, gridExperiment(a, "rs").options.seed);
  EXPECT_EQ(gridExperiment(a, "ob").options.seed, experimentSeed(5, "ob"));
}

TEST(ReproductionGrid, BadGridsAreRefusedNamingTheField) {
  const std::string claim = R"({"id": "c", "source": "s", "statement": "t", "paper": "p", )";
  struct Case {
    std::string text, expect;
  };
  const Case cases[] = {
      {grid(kTwo, claim + R"("test": "bigger", "a": "ob", "b": "rs"})"), "unknown test 'bigger'"},
      {grid(kTwo, claim + R"("test": "better", "a": "ob", "b": "nobody", "alpha": 0.01})"),
       "claims[0].b': no experiment named 'nobody'"},
      {grid(kTwo, claim + R"("test": "better", "a": "ob", "b": "rs", "alpha": 2})"), "expected 0 < alpha < 1"},
      {grid(kTwo, claim + R"("test": "reach", "a": "ob"})"), "claims[0].paper_mean' is missing"},
      {grid(kTwo + "," + kTwo, ""), "'ob' is used twice"},
      {grid(R"({"name": "x", "robot": "worm-4", "algorithm": "pso"})", ""), "--algorithm: unknown 'pso'"},
      {grid(R"({"name": "../x", "robot": "worm-4", "algorithm": "random"})", ""), "a name is 1 to 80 letters"},
      {grid(R"({"name": "x", "robot": "worm-4", "algorithm": "random", "behavior": 2})", ""),
       "experiments[0].behavior': unknown field"},
      {grid(R"({"name": "x", "robot": "worm-4", "algorithm": "random", "module_variant": "m"})", ""),
       "no module variant 'm'"},
      {grid(kTwo, "", R"("modules": {"m": {"set": {"servo.stall_torgue": 1}}},)"),
       "no field 'servo.stall_torgue' in the base module file"},
      {grid(kTwo, "", R"("modules": {"m": {"set": {"servo.stall_torque": -1}}},)"), "servo.stall_torque"},
      {grid(kTwo, "", R"("modules": {"m": {"set": {"world.dt": 1.0}}},)"), "world.dt"},
      {R"({"format": "ubot-evolve-experiment", "version": 1, "experiments": []})", "expected \"ubot-reproduction-grid\""},
  };
  for (const Case& c : cases) {
    const std::string error = errorOf(c.text);
    EXPECT_NE(error.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << error;
    EXPECT_NE(error.find("bad.json"), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace ubot
