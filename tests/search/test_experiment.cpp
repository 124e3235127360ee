// Experiments through the library: replicate runs on a closed-form problem,
// saved every generation, stopped part-way and resumed to the same bytes as an
// uninterrupted experiment, read back and compared.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "search/experiment.hpp"
#include "search/experiment_comparison.hpp"
#include "search/experiment_reader.hpp"
#include "search/file_io.hpp"
#include "search/run_files.hpp"
#include "search/input_error.hpp"
#include "test_problems.hpp"

namespace ubot::search {
namespace {

namespace fs = std::filesystem;

// In memory where the machine has it: every generation is fsynced.
std::string freshDir(const std::string& name) {
  const fs::path base = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
  const fs::path dir = base / ("ubot-search-experiment-" + name);
  fs::remove_all(dir);
  return dir.string();
}

std::map<std::string, std::string> filesOf(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    files[e.path().filename().string()] = s.str();
  }
  return files;
}

// 10 - sphere in 3 genes on [-5, 5] (larger is better), behaviour = the genes.
ProblemFactory sphereFactory() {
  return [] {
    auto f = [](std::span<const double> x) { return testing::withGeneBehaviour(x, 10.0 - testing::sphere(x)); };
    using P = testing::FunctionProblem<decltype(f)>;
    return std::unique_ptr<Problem>(new P(std::vector<double>(3, -5.0), std::vector<double>(3, 5.0), 3, f));
  };
}

ExperimentPlan plan(Algorithm algorithm, std::size_t runs) {
  ExperimentPlan p;
  p.search.algorithm = algorithm;
  p.search.seed = 7;
  p.search.generations = 12;
  p.search.pso.particles = 8;
  if (algorithm == Algorithm::map_elites) p.search.map_elites = {{4, 4, 4}, {-5, -5, -5}, {5, 5, 5}};
  p.runs = runs;
  p.layout = {{"x", "y", "z"}, 3, {}};
  p.description = {{"options", {{"problem", "sphere"}}}, {"behaviour", {{"name", "genes"}}}};
  return p;
}

ExperimentRunner started(const ExperimentPlan& p, const std::string& dir) {
  createExperimentDirectory(dir, p);
  return ExperimentRunner(p, dir, sphereFactory(), ExperimentRunner::Mode::start);
}

TEST(Experiment, RunsEveryRunToTheEndAndWritesItsFiles) {
  const std::string dir = freshDir("files");
  ExperimentRunner runner = started(plan(Algorithm::bsb_pso, 3), dir);
  runner.evolve(2);
  const auto files = filesOf(dir);
  EXPECT_EQ(files.size(), 1u + 3u * 4u);  // experiment.json, and per run state, generations, results, archive
  for (const RunOutcome& o : runner.outcomes()) {
    EXPECT_TRUE(o.done);
    EXPECT_EQ(o.generations, 12u);
    ASSERT_TRUE(o.best.has_value());
    EXPECT_LE(*o.best, 10.0);
  }
  const nlohmann::json record = nlohmann::json::parse(files.at("experiment.json"));
  EXPECT_EQ(record["format"], kExperimentFormat);
  EXPECT_EQ(record["options"]["problem"], "sphere");
  EXPECT_EQ(record["behaviour"]["dimension"], 3);
  EXPECT_EQ(record["generations_per_run"], 12);
  EXPECT_EQ(record["runs"].size(), 3u);
  // The state keeps only the last generation record; the table has them all.
  const nlohmann::json state = nlohmann::json::parse(files.at("run-000-state.json"));
  EXPECT_EQ(state["history_from"], 11);
  EXPECT_EQ(state["history"].size(), 1u);
  EXPECT_EQ(generationsFromCsv(files.at("run-000-generations.csv"), "run 0").size(), 12u);
  // Nor the archive, which its table holds, exactly.
  EXPECT_TRUE(state["archive"]["entries"].empty());
  const std::vector<Individual> archived =
      archiveFromCsv(files.at("run-000-archive.csv"), "run 0", plan(Algorithm::bsb_pso, 3).layout);
  const std::vector<Individual>& entries = runner.run(0).archive().entries();
  ASSERT_EQ(archived.size(), entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    EXPECT_EQ(archived[i].id, entries[i].id);
    EXPECT_EQ(archived[i].genes, entries[i].genes);
    EXPECT_EQ(archived[i].behaviour, entries[i].behaviour);
    EXPECT_EQ(archived[i].objective, entries[i].objective);
  }
  EXPECT_EQ(record["runs"][0]["archive"], "run-000-archive.csv");
}

// A save costs the same late in a run as early: the state does not grow and
// the result list, which does, is written once, when the run ends.
TEST(Experiment, SavesDoNotGrowWithTheGenerations) {
  const std::string dir = freshDir("flat");
  ExperimentPlan p = plan(Algorithm::bsb_pso, 1);
  p.search.generations = 40;
  ExperimentRunner runner = started(p, dir);
  std::vector<std::size_t> state_bytes, entries;
  std::vector<bool> results_seen;
  ExperimentHooks hooks;
  hooks.generation_saved = [&](std::size_t, double) {
    state_bytes.push_back(fs::file_size(dir + "/run-000-state.json"));
    entries.push_back(runner.run(0).archive().entries().size());
    results_seen.push_back(fs::exists(dir + "/run-000-results.csv"));
  };
  runner.evolve(1, hooks);
  ASSERT_EQ(state_bytes.size(), 40u);
  ASSERT_GT(entries.back(), entries[1] + 10);  // each entry is > 200 bytes of JSON
  EXPECT_LT(state_bytes.back(), state_bytes[1] + 200);
  for (std::size_t g = 0; g + 1 < results_seen.size(); ++g) EXPECT_FALSE(results_seen[g]) << g;
  EXPECT_TRUE(results_seen.back());
}

TEST(Experiment, APoolOfExperimentsGivesTheBytesOfEachAlone) {
  const ExperimentPlan a = plan(Algorithm::bsb_pso, 3), b = plan(Algorithm::random, 2);
  const std::string alone_a = freshDir("alone-a"), alone_b = freshDir("alone-b");
  started(a, alone_a).evolve(1);
  started(b, alone_b).evolve(1);
  const std::string pool_a = freshDir("pool-a"), pool_b = freshDir("pool-b");
  {
    ExperimentRunner ra = started(a, pool_a), rb = started(b, pool_b);
    // Stopped part-way, then resumed as a pool of two.
    std::atomic<int> saved{0};
    PoolHooks hooks;
    std::map<std::size_t, int> per_experiment;
    std::mutex m;
    hooks.generation_saved = [&](std::size_t e, std::size_t, double) {
      const std::lock_guard<std::mutex> lock(m);
      ++per_experiment[e];
      ++saved;
    };
    hooks.stop_requested = [&] { return saved >= 7; };
    evolveTogether({&ra, &rb}, 2, hooks);
    EXPECT_LT(ra.generationsDone() + rb.generationsDone(), 60u);
  }
  ExperimentRunner ra(a, pool_a, sphereFactory(), ExperimentRunner::Mode::resume);
  ExperimentRunner rb(b, pool_b, sphereFactory(), ExperimentRunner::Mode::resume);
  std::map<std::size_t, int> per_experiment;
  std::mutex m;
  PoolHooks hooks;
  hooks.generation_saved = [&](std::size_t e, std::size_t, double) {
    const std::lock_guard<std::mutex> lock(m);
    ++per_experiment[e];
  };
  const std::size_t left = 60 - ra.generationsDone() - rb.generationsDone();
  evolveTogether({&ra, &rb}, 3, hooks);
  EXPECT_EQ(static_cast<std::size_t>(per_experiment[0] + per_experiment[1]), left);
  EXPECT_EQ(filesOf(pool_a), filesOf(alone_a));
  EXPECT_EQ(filesOf(pool_b), filesOf(alone_b));
}

// Batches of several runs evaluated as one (advanceRuns) and runs spread over
// threads give the bytes of one run at a time.
TEST(Experiment, MapElitesGivesTheSameBytesAloneAndPooled) {
  const ExperimentPlan p = plan(Algorithm::map_elites, 4);
  const std::string alone = freshDir("me-alone"), pooled = freshDir("me-pooled");
  started(p, alone).evolve(1);
  started(p, pooled).evolve(2, {}, 3);
  const auto files = filesOf(alone);
  EXPECT_EQ(filesOf(pooled), files);
  ASSERT_TRUE(files.count("run-003-archive.csv"));
  EXPECT_EQ(files.at("run-003-archive.csv").substr(0, 5), "cell,");
}

TEST(Experiment, RanksSharingAnExperimentWriteTheBytesOfOneProcess) {
  const ExperimentPlan p = plan(Algorithm::bsb_pso, 5);
  const std::string alone = freshDir("one-process"), shared = freshDir("three-ranks");
  started(p, alone).evolve(1);
  createExperimentDirectory(shared, p);
  {
    // Three ranks at once, each on its own thread, as three processes would;
    // rank 1 is stopped after 5 generations (a killed rank).
    std::vector<ExperimentRunner> ranks;
    for (std::size_t k = 0; k < 3; ++k)
      ranks.emplace_back(p, shared, sphereFactory(), k == 0 ? ExperimentRunner::Mode::start : ExperimentRunner::Mode::resume,
                         RunShare{k, 3, 0});
    EXPECT_TRUE(ranks[0].owns(0) && ranks[0].owns(3) && !ranks[0].owns(1));
    EXPECT_TRUE(ranks[1].runDone(0));  // another rank's run: nothing to do here
    EXPECT_THROW(ranks[1].run(0), std::logic_error);
    EXPECT_FALSE(ranks[1].outcomes()[0].here);
    std::atomic<int> saved_by_1{0};
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k < 3; ++k)
      threads.emplace_back([&, k] {
        ExperimentHooks hooks;
        if (k == 1) {
          hooks.generation_saved = [&](std::size_t, double) { ++saved_by_1; };
          hooks.stop_requested = [&] { return saved_by_1 >= 5; };
        }
        ranks[k].evolve(k == 1 ? 1 : 2, hooks);  // one at a time: stopped at exactly 5
      });
    for (std::thread& t : threads) t.join();
    EXPECT_EQ(ranks[1].generationsDone(), 5u);
  }
  EXPECT_NE(filesOf(shared), filesOf(alone));
  // The killed rank's runs resume in one process; the others are left as they are.
  ExperimentRunner(p, shared, sphereFactory(), ExperimentRunner::Mode::resume).evolve(2);
  EXPECT_EQ(filesOf(shared), filesOf(alone));
  EXPECT_THROW(ExperimentRunner(p, shared, sphereFactory(), ExperimentRunner::Mode::resume, RunShare{3, 3, 0}),
               std::invalid_argument);
}

TEST(Experiment, ARunShareSpreadsAGridsRunsRoundRobin) {
  // Two experiments of 3 and 2 runs over 2 ranks: runs 0..4 of the grid's list.
  const RunShare first{1, 2, 0}, second{1, 2, 3};
  EXPECT_FALSE(first.owns(0));
  EXPECT_TRUE(first.owns(1));
  EXPECT_FALSE(first.owns(2));
  EXPECT_TRUE(second.owns(0));  // the grid's run 3
  EXPECT_FALSE(second.owns(1));
}

TEST(Experiment, StoppedAndResumedGivesTheBytesOfAnUninterruptedOne) {
  for (const Algorithm a :
       {Algorithm::ob_pso, Algorithm::bsb_pso, Algorithm::spso, Algorithm::hybrid, Algorithm::random,
        Algorithm::map_elites}) {
    const ExperimentPlan p = plan(a, 3);
    const std::string whole = freshDir("whole"), cut = freshDir("cut");
    started(p, whole).evolve(1);
    {
      ExperimentRunner runner = started(p, cut);
      std::atomic<int> saved{0};
      ExperimentHooks hooks;
      hooks.generation_saved = [&](std::size_t, double) { ++saved; };
      hooks.stop_requested = [&] { return saved >= 5; };
      runner.evolve(2, hooks);
      EXPECT_LT(runner.generationsDone(), 36u) << to_string(a);
    }
    {
      // A kill may leave a temporary behind: resume removes it.
      std::ofstream(cut + "/run-000-state.json.tmp") << "partial";
      // A kill between the state and its table row leaves the row out; one
      // during the append leaves part of a row. Resume mends both.
      const std::string table0 = cut + "/run-000-generations.csv";
      std::string rows = readWholeFile(table0, "test");
      rows.erase(rows.rfind('\n', rows.size() - 2) + 1);
      std::ofstream(table0, std::ios::trunc) << rows;
      if (std::filesystem::exists(cut + "/run-001-generations.csv"))
        std::ofstream(cut + "/run-001-generations.csv", std::ios::app) << "9,120,-0.5";
      // A kill between an archive append and its state leaves rows the state
      // does not know, perhaps the last one cut short: resume drops them.
      const std::string archive0 = cut + "/run-000-archive.csv";
      if (std::filesystem::exists(archive0)) {
        const std::string text = readWholeFile(archive0, "test");
        std::ofstream(archive0, std::ios::app) << text.substr(text.rfind('\n', text.size() - 2) + 1) << "77,1.5,0.25";
      }
      const nlohmann::json stored = readExperimentRecord(cut);
      checkRecordMatches(stored, p, cut + "/experiment.json");
      ExperimentRunner resumed(p, cut, sphereFactory(), ExperimentRunner::Mode::resume);
      EXPECT_GT(resumed.generationsDone(), 0u);
      resumed.evolve(3);
    }
    EXPECT_EQ(filesOf(cut), filesOf(whole)) << to_string(a);
  }
}

TEST(Experiment, RefusesADirectoryThatHoldsOneAndARecordThatDiffers) {
  const std::string dir = freshDir("refuse");
  const ExperimentPlan p = plan(Algorithm::ob_pso, 2);
  started(p, dir);
  EXPECT_THROW(createExperimentDirectory(dir, p), InputError);
  ExperimentPlan other = p;
  other.search.pso.particles = 9;
  EXPECT_THROW(checkRecordMatches(readExperimentRecord(dir), other, dir + "/experiment.json"), InputError);
  EXPECT_THROW(readExperimentRecord(freshDir("missing")), InputError);
}

TEST(Experiment, ReadsBackWhatItWroteAndComparesExperiments) {
  const std::string a = freshDir("compare-ob"), b = freshDir("compare-bsb");
  ExperimentRunner ra = started(plan(Algorithm::ob_pso, 3), a);
  ra.evolve(1);
  started(plan(Algorithm::bsb_pso, 3), b).evolve(1);
  const ExperimentSummary s = readExperiment(a, 5);
  EXPECT_EQ(s.algorithm, "ob-pso");
  EXPECT_EQ(s.generations, 12u);
  ASSERT_EQ(s.runs.size(), 3u);
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_TRUE(s.runs[r].complete);
    EXPECT_EQ(s.runs[r].best_so_far.back(), *ra.outcomes()[r].best);  // exact numbers in the tables
    ASSERT_FALSE(s.runs[r].top_genes.empty());
    EXPECT_EQ(s.runs[r].top_genes[0].size(), 3u);
    // The best result's behaviour is its genes, its objective 10 - |x|^2.
    const std::vector<double>& x = s.runs[r].top_genes[0];
    EXPECT_EQ(s.runs[r].top_behaviours[0], x);
    EXPECT_DOUBLE_EQ(s.runs[r].top_objectives[0], 10.0 - (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]));
  }
  const ExperimentComparison c = compareExperiments({a, b}, 9.0, 5, {});
  ASSERT_EQ(c.pairs.size(), 1u);
  EXPECT_EQ(c.experiments[0].best.size(), 3u);
  EXPECT_GE(c.pairs[0].tests.welch.p, 0.0);
  EXPECT_LE(c.pairs[0].tests.welch.p, 1.0);
  const std::string csv = comparisonCsv(c);
  EXPECT_NE(csv.find(a + "," + b + ",,welch_p,"), std::string::npos);
  EXPECT_THROW(compareExperiments({a}, 0.0, 5, {}), InputError);
}

TEST(Experiment, DiversityInDifferentBehaviourSpacesIsRefusedAndOneSpaceIsNamed) {
  const std::string a = freshDir("space-a"), b = freshDir("space-b");
  started(plan(Algorithm::ob_pso, 2), a).evolve(1);
  ExperimentPlan other = plan(Algorithm::ob_pso, 2);
  other.description["behaviour"]["name"] = "something else";
  started(other, b).evolve(1);
  // Each in its own space: refused.
  EXPECT_THROW(compareExperiments({a, b}, 9.0, 5, {}), InputError);
  // A space that the results do not record: refused, naming it.
  try {
    compareExperiments({a, b}, 9.0, 5, {"beh1_", "behaviour 1"});
    FAIL() << "a space without columns was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("behaviour 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ubot::search
