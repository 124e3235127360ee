// ubot evolve and ubot stats end to end on tiny budgets: the files, the same
// bits at 1 and 2 threads, kill -9 and Ctrl-C then --resume giving the files
// of an uninterrupted run, and one-line errors with exit code 2.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_process.hpp"
#include "same_files.hpp"
#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using cli::contains;

// worm-2, 1 s episodes: a generation of 6 particles takes some 20 ms.
const std::string kRobot = "evolve --robot worm-2 --controller wave --seconds 1 ";
const std::string kTiny = kRobot + "--particles 6 --seed 3 ";

std::string freshDir(const std::string& name) {
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/evolve-tests/" + name;
  fs::remove_all(dir);
  fs::create_directories(fs::path(dir).parent_path());
  return dir;
}

void expectUsageError(const std::string& args, const std::string& message) {
  const cli::Result r = cli::run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
  EXPECT_TRUE(contains(r.out, message)) << args << "\n" << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one line: " << r.out;
}

nlohmann::json readJson(const std::string& path) { return nlohmann::json::parse(cli::readFile(path)); }

TEST(EvolveCli, WritesTheExperimentRunTablesResultsAndStates) {
  const std::string dir = freshDir("files");
  const cli::Result r = cli::run(kTiny + "--algorithm bsb-pso --behaviour 1 --generations 5 --runs 2 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto e = readJson(dir + "/experiment.json");
  EXPECT_EQ(e["format"], "ubot-evolve-experiment");
  EXPECT_EQ(e["options"]["algorithm"], "bsb-pso");
  EXPECT_EQ(e["options"]["particles"], 6);
  EXPECT_EQ(e["robot"]["name"], "worm-2");
  EXPECT_EQ(e["controller"], "wave");
  EXPECT_EQ(e["behaviour"]["dimension"], 2);  // behaviour 1 of one COG sample: x, y
  EXPECT_EQ(e["search"]["seed"], 3);
  ASSERT_EQ(e["runs"].size(), 2u);
  EXPECT_EQ(e["runs"][1]["run"], 1);
  EXPECT_TRUE(e["module_file"]["path"].get<std::string>().find("ubot-module.json") != std::string::npos);
  for (const char* run : {"run-000", "run-001"}) {
    const std::string base = dir + "/" + run;
    const std::string gens = cli::readFile(base + "-generations.csv");
    EXPECT_EQ(gens.substr(0, gens.find('\n')),
              "generation,evaluations,best_objective,archive_size,mean_sparseness,threshold,species,failed");
    EXPECT_EQ(cli::csvRows(base + "-generations.csv"), 5);
    const std::string results = cli::readFile(base + "-results.csv");
    // The search's behaviour, then every behaviour recorded (worm-2, 1 s: one COG sample).
    EXPECT_EQ(results.substr(0, results.find('\n')),
              "rank,id,generation,objective,p1,p2,p3,b1,b2,beh1_1,beh1_2,beh2_1,beh2_2,beh3_1,beh3_2,beh4_1");
    EXPECT_GE(cli::csvRows(base + "-results.csv"), 1);
    const auto state = readJson(base + "-state.json");
    EXPECT_EQ(state["generation"], 5);
  }
  EXPECT_NE(cli::readFile(dir + "/run-000-state.json"), cli::readFile(dir + "/run-001-state.json"));
  EXPECT_TRUE(contains(r.out, "2 of 2 runs complete"));
  // Every algorithm runs; the hybrid's results hold its archive and pbests.
  for (const char* algorithm : {"ob-pso", "spso", "hybrid"}) {
    const std::string d = freshDir(std::string("files-") + algorithm);
    const cli::Result a = cli::run(kTiny + "--algorithm " + algorithm + " --behaviour 3 --generations 4 --runs 1 --out " + d);
    ASSERT_EQ(a.code, 0) << algorithm << "\n" << a.out;
    EXPECT_EQ(cli::csvRows(d + "/run-000-generations.csv"), 4) << algorithm;
    EXPECT_GE(cli::csvRows(d + "/run-000-results.csv"), 1) << algorithm;
  }
}

TEST(EvolveCli, SameFilesAtOneAndTwoThreads) {
  const std::string one = freshDir("threads-1"), two = freshDir("threads-2");
  const std::string args = kTiny + "--algorithm hybrid --behaviour 2 --generations 6 --runs 3 ";
  ASSERT_EQ(cli::run(args + "--threads 1 --out " + one).code, 0);
  ASSERT_EQ(cli::run(args + "--threads 2 --concurrent-runs 2 --out " + two).code, 0);
  cli::expectSameFiles(one, two);
}

// Runs evaluated as one batch (--pool-runs): the files of runs evaluated
// alone, in pools of all the runs and in pools of 2 and 1.
TEST(EvolveCli, PooledRunsGiveTheFilesOfRunsEvaluatedAlone) {
  const std::string alone = freshDir("pool-1"), all = freshDir("pool-3"), mixed = freshDir("pool-2");
  const std::string args = kTiny + "--algorithm hybrid --behaviour 2 --generations 6 --runs 3 ";
  ASSERT_EQ(cli::run(args + "--threads 1 --out " + alone).code, 0);
  const cli::Result r = cli::run(args + "--threads 2 --concurrent-runs 3 --pool-runs 3 --out " + all);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "3 per batch")) << r.out;
  ASSERT_EQ(cli::run(args + "--threads 1 --concurrent-runs 3 --pool-runs 2 --out " + mixed).code, 0);
  cli::expectSameFiles(alone, all);
  cli::expectSameFiles(alone, mixed);
}

// Float lanes: recorded in the experiment, the same files whatever the
// threads or the pooling (16 lanes a block: 6 particles in pools of 1 and 3),
// resumed in float, and not to be resumed in double.
TEST(EvolveCli, FloatExperimentsAreRecordedDeterministicAndKeptFloat) {
  const std::string one = freshDir("float-1"), two = freshDir("float-2"), dbl = freshDir("float-double");
  const std::string args = kTiny + "--algorithm bsb-pso --behaviour 2 --generations 4 --runs 3 ";
  ASSERT_EQ(cli::run(args + "--precision float --threads 1 --pool-runs 1 --out " + one).code, 0);
  const cli::Result r = cli::run(args + "--precision float --threads 2 --concurrent-runs 3 --pool-runs 3 --out " + two);
  ASSERT_EQ(r.code, 0) << r.out;
  cli::expectSameFiles(one, two);
  const auto e = readJson(one + "/experiment.json");
  EXPECT_EQ(e["options"]["precision"], "float");
  EXPECT_EQ(e["episode"]["precision"], "float");
  // A double experiment's record has no precision field: it is as before.
  ASSERT_EQ(cli::run(args + "--out " + dbl).code, 0);
  const auto d = readJson(dbl + "/experiment.json");
  EXPECT_FALSE(d["options"].contains("precision"));
  EXPECT_FALSE(d["episode"].contains("precision"));
  // Float and double give different bits, though the same search.
  EXPECT_NE(cli::readFile(one + "/run-000-results.csv"), cli::readFile(dbl + "/run-000-results.csv"));
  expectUsageError("evolve --resume " + one + " --precision double", "--precision double conflicts with");
  expectUsageError("evolve --resume " + dbl + " --precision float", "--precision float conflicts with");
  expectUsageError(args + "--precision half --out " + freshDir("float-bad"), "--precision half: allowed double, float");
  EXPECT_EQ(cli::run("evolve --resume " + one + " --precision float").code, 0);
}

// Waits until run 0 has saved at least `rows` generations; false if the
// process ended first.
bool waitForGenerations(pid_t pid, const std::string& dir, int rows) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (cli::csvRows(dir + "/run-000-generations.csv") < rows) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

TEST(EvolveCli, KilledTwiceThenResumedGivesTheFilesOfAnUninterruptedRun) {
  const std::string whole = freshDir("kill-whole"), cut = freshDir("kill-cut");
  const std::string args = kTiny + "--algorithm bsb-pso --behaviour 1 --generations 14 --runs 2 ";
  ASSERT_EQ(cli::run(args + "--out " + whole).code, 0);

  const pid_t first = cli::spawn(args + "--out " + cut, cut + ".log");
  ASSERT_TRUE(waitForGenerations(first, cut, 3)) << "finished before it could be killed";
  kill(first, SIGKILL);
  const cli::Ended a = cli::wait(first);
  ASSERT_FALSE(a.exited);
  EXPECT_EQ(a.code, SIGKILL);
  ASSERT_LT(cli::csvRows(cut + "/run-001-generations.csv"), 14) << "the kill came too late to test anything";

  const pid_t second = cli::spawn("evolve --resume " + cut, cut + ".log");
  ASSERT_TRUE(waitForGenerations(second, cut, 9)) << "finished before it could be killed";
  kill(second, SIGKILL);
  EXPECT_FALSE(cli::wait(second).exited);

  const cli::Result r = cli::run("evolve --resume " + cut);
  ASSERT_EQ(r.code, 0) << r.out;
  cli::expectSameFiles(whole, cut);
}

TEST(EvolveCli, CtrlCStopsAfterSavingAGenerationWithExitCode130) {
  const std::string whole = freshDir("int-whole"), cut = freshDir("int-cut");
  const std::string args = kTiny + "--algorithm spso --behaviour 3 --generations 20 --runs 1 ";
  ASSERT_EQ(cli::run(args + "--out " + whole).code, 0);
  const pid_t pid = cli::spawn(args + "--out " + cut, cut + ".log");
  ASSERT_TRUE(waitForGenerations(pid, cut, 2));
  kill(pid, SIGINT);
  const cli::Ended ended = cli::wait(pid);
  ASSERT_TRUE(ended.exited) << "signal " << ended.code;
  EXPECT_EQ(ended.code, 130) << cli::readFile(cut + ".log");
  EXPECT_TRUE(contains(cli::readFile(cut + ".log"), "ubot evolve --resume")) << cli::readFile(cut + ".log");
  // The state and the table agree: the generation in progress was saved.
  const int rows = cli::csvRows(cut + "/run-000-generations.csv");
  EXPECT_LT(rows, 20);
  EXPECT_EQ(readJson(cut + "/run-000-state.json")["generation"], rows);
  const cli::Result r = cli::run("evolve --resume " + cut + " --threads 1");
  ASSERT_EQ(r.code, 0) << r.out;
  cli::expectSameFiles(whole, cut);
}

TEST(EvolveCli, SigtermStopsLikeCtrlCWithExitCode143) {
  const std::string whole = freshDir("term-whole"), cut = freshDir("term-cut");
  const std::string args = kTiny + "--algorithm bsb-pso --behaviour 2 --generations 20 --runs 1 ";
  ASSERT_EQ(cli::run(args + "--out " + whole).code, 0);
  const pid_t pid = cli::spawn(args + "--out " + cut, cut + ".log");
  ASSERT_TRUE(waitForGenerations(pid, cut, 2));
  kill(pid, SIGTERM);
  const cli::Ended ended = cli::wait(pid);
  ASSERT_TRUE(ended.exited) << "killed by signal " << ended.code << " instead of stopping";
  EXPECT_EQ(ended.code, 143) << cli::readFile(cut + ".log");
  EXPECT_TRUE(contains(cli::readFile(cut + ".log"), "stopped by SIGTERM")) << cli::readFile(cut + ".log");
  const int rows = cli::csvRows(cut + "/run-000-generations.csv");
  EXPECT_LT(rows, 20);
  EXPECT_EQ(readJson(cut + "/run-000-state.json")["generation"], rows);
  const cli::Result r = cli::run("evolve --resume " + cut);
  ASSERT_EQ(r.code, 0) << r.out;
  cli::expectSameFiles(whole, cut);
}

TEST(EvolveCli, ResumingAFinishedExperimentChangesNothing) {
  const std::string dir = freshDir("finished");
  ASSERT_EQ(cli::run(kTiny + "--algorithm ob-pso --generations 3 --runs 1 --out " + dir).code, 0);
  const auto before = cli::filesOf(dir);
  const cli::Result r = cli::run("evolve --resume " + dir + " --algorithm ob-pso --particles 6");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(before == cli::filesOf(dir));
}

TEST(EvolveCli, BadArgumentsGetOneLineNamingTheOptionAndExitCode2) {
  const std::string dir = freshDir("bad");
  expectUsageError(kTiny + "--algorithm pso --out " + dir, "--algorithm: unknown 'pso'; allowed: ob-pso, bsb-pso, spso, hybrid, random");
  expectUsageError(kTiny + "--out " + dir, "--algorithm is required");
  expectUsageError(kTiny + "--algorithm bsb-pso --behaviour 5 --out " + dir, "--behaviour 5: allowed 1, 2, 3, 4");
  expectUsageError(kRobot + "--algorithm ob-pso --particles 0 --out " + dir, "--particles 0: allowed 1 .. 100000");
  expectUsageError(kRobot + "--algorithm bsb-pso --particles 1 --out " + dir, "--particles 1: allowed 2 .. 100000");
  expectUsageError(kTiny + "--algorithm ob-pso --generations 0 --out " + dir, "--generations 0: allowed 1 ..");
  expectUsageError(kTiny + "--algorithm ob-pso --runs 0 --out " + dir, "--runs 0: allowed 1 .. 1000");
  expectUsageError(kTiny + "--algorithm ob-pso --k 5 --out " + dir, "--k: only for --algorithm bsb-pso or hybrid");
  expectUsageError(kTiny + "--algorithm ob-pso --radius 0.2 --out " + dir, "--radius: only for --algorithm spso");
  expectUsageError(kTiny + "--algorithm hybrid --generations 4 --novelty-generations 5 --out " + dir,
                   "--novelty-generations 5: allowed 0 .. 4");
  expectUsageError(kTiny + "--algorithm ob-pso --threads 0 --out " + dir, "--threads 0: allowed 1 ..");
  expectUsageError(kTiny + "--algorithm ob-pso --pool-runs 0 --out " + dir, "--pool-runs 0: allowed 1 .. 1000");
  expectUsageError("evolve --robot worm-2 --algorithm ob-pso --seconds 0.5 --out " + dir, "--seconds 0.5");
  expectUsageError(kTiny + "--algorithm ob-pso", "--out DIR is required");
  EXPECT_FALSE(fs::exists(dir)) << "nothing written for bad arguments";
  // A directory that cannot be made: its parent is a file.
  const std::string file = freshDir("a-file");
  { std::ofstream(file) << "x"; }
  expectUsageError(kTiny + "--algorithm ob-pso --out " + file + "/sub", "--out " + file + "/sub: cannot create the directory");

  // An experiment directory is never overwritten, and resuming checks it is one.
  ASSERT_EQ(cli::run(kTiny + "--algorithm ob-pso --generations 2 --runs 1 --out " + dir).code, 0);
  const auto before = cli::filesOf(dir);
  expectUsageError(kTiny + "--algorithm ob-pso --generations 2 --runs 1 --out " + dir, "already holds an experiment");
  expectUsageError("evolve --resume " + dir + " --particles 7", "--particles 7 conflicts with the experiment in " + dir);
  expectUsageError("evolve --resume " + dir + " --algorithm spso", "--algorithm spso conflicts with the experiment");
  expectUsageError("evolve --resume " + file, "no experiment.json there");
  EXPECT_TRUE(before == cli::filesOf(dir)) << "a refused command must not touch the experiment";
  // A state file from another experiment.
  const std::string other = freshDir("bad-other");
  ASSERT_EQ(cli::run(kRobot + "--particles 6 --algorithm ob-pso --generations 2 --runs 1 --seed 4 --out " + other).code, 0);
  fs::copy_file(other + "/run-000-state.json", dir + "/run-000-state.json", fs::copy_options::overwrite_existing);
  expectUsageError("evolve --resume " + dir, "run-000-state.json: saved by another experiment");
  fs::copy_file(other + "/experiment.json", dir + "/experiment.json", fs::copy_options::overwrite_existing);
  // Its result list is not the one the copied state gives.
  expectUsageError("evolve --resume " + dir, "run-000-results.csv: not the result list its run's state gives");
  fs::copy_file(other + "/run-000-results.csv", dir + "/run-000-results.csv", fs::copy_options::overwrite_existing);
  EXPECT_EQ(cli::run("evolve --resume " + dir).code, 0) << "a consistent copy resumes";
}

TEST(StatsCli, ComparesTwoExperimentsOnTheTerminalAndInCsv) {
  const std::string a = freshDir("stats-a"), b = freshDir("stats-b"), csv = freshDir("stats.csv");
  ASSERT_EQ(cli::run(kTiny + "--algorithm bsb-pso --behaviour 3 --generations 4 --runs 3 --out " + a).code, 0);
  ASSERT_EQ(cli::run(kTiny + "--algorithm ob-pso --behaviour 3 --generations 4 --runs 3 --out " + b).code, 0);
  const cli::Result r = cli::run("stats " + a + " " + b + " --threshold 0.01 --csv " + csv);
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* part : {"best distance", "Student t", "Welch t", "Mann-Whitney U", "diversity"})
    EXPECT_TRUE(contains(r.out, part)) << part << "\n" << r.out;
  // The CSV's mean best distance is the mean of the runs' last best_objective.
  double sum = 0;
  for (int run = 0; run < 3; ++run) {
    std::ifstream in(a + "/run-00" + std::to_string(run) + "-generations.csv");
    std::string line, last;
    while (std::getline(in, line)) last = line;
    std::vector<std::string> cells;
    std::stringstream s(last);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    sum += std::stod(cells[2]);
  }
  const std::string table = cli::readFile(csv);
  EXPECT_EQ(table.substr(0, table.find('\n')), "experiment,other,run,statistic,value");
  const std::string key = a + ",,,best_mean,";
  const std::size_t at = table.find(key);
  ASSERT_NE(at, std::string::npos) << table;
  EXPECT_NEAR(std::stod(table.substr(at + key.size())), sum / 3, 1e-12);
  EXPECT_TRUE(contains(table, a + "," + b + ",,welch_p,"));
  EXPECT_TRUE(contains(table, a + ",,2,generations_to_threshold,"));
  expectUsageError("stats " + a + " /nonexistent-dir", "/nonexistent-dir: no experiment.json");
  // A run that has not finished is left out, and said to be.
  const std::string gens = cli::readFile(b + "/run-002-generations.csv");
  std::ofstream(b + "/run-002-generations.csv") << gens.substr(0, gens.find('\n', gens.find('\n') + 1) + 1);
  fs::remove(b + "/run-002-results.csv");
  const cli::Result partial = cli::run("stats " + a + " " + b);
  ASSERT_EQ(partial.code, 0) << partial.out;
  EXPECT_TRUE(contains(partial.out, "(1 of 3 runs incomplete, left out)")) << partial.out;
  // No run reached the threshold: their mean is not known, not 0.
  const cli::Result unreached = cli::run("stats " + a + " --threshold 1000");
  ASSERT_EQ(unreached.code, 0) << unreached.out;
  const std::string row = unreached.out.substr(unreached.out.find('\n') + 1);
  EXPECT_TRUE(contains(row.substr(0, row.find('\n')), " 0/3 ")) << unreached.out;
  EXPECT_TRUE(contains(row.substr(0, row.find('\n')), " n/a ")) << unreached.out;
}

}  // namespace

namespace {

// The default module file with engine.`key` set to `value`, written beside dir.
std::string moduleWithEngine(const std::string& dir, const std::string& key, const std::string& value) {
  nlohmann::json m = readJson(std::string(UBOT_DATA_DIR) + "/ubot-module.json");
  m["engine"][key] = value;
  const std::string path = dir + "-module-" + value + ".json";
  std::ofstream(path) << m.dump(2);
  return path;
}
std::string moduleWithRootStep(const std::string& dir, const std::string& step) {
  return moduleWithEngine(dir, "root_step", step);
}

// Makes dir's experiment one recorded before episode.`key` existed, its run not begun.
void recordFromBefore(const std::string& dir, const std::string& key) {
  nlohmann::json record = readJson(dir + "/experiment.json");
  record["episode"].erase(key);
  std::ofstream(dir + "/experiment.json") << record.dump(2);
  for (const auto& f : fs::directory_iterator(dir))
    if (f.path().filename().string().rfind("run-000-", 0) == 0) fs::remove(f.path());
}

}  // namespace

// An experiment recorded before the COM-following root step (no
// episode.root_step in its record) resumes with the plain step, so its runs
// keep the bits they began with; a module file may ask for either step.
TEST(EvolveCli, ExperimentsFromBeforeTheComStepResumeWithThePlainStep) {
  const std::string now = freshDir("root-now"), old = freshDir("root-old"), plain = freshDir("root-plain");
  const std::string args = kTiny + "--algorithm ob-pso --generations 3 --runs 1 ";
  ASSERT_EQ(cli::run(args + "--out " + now).code, 0);
  EXPECT_EQ(readJson(now + "/experiment.json")["episode"]["root_step"], "com-follows-momentum");
  ASSERT_EQ(cli::run(args + "--module " + moduleWithRootStep(plain, "plain") + " --out " + plain).code, 0);
  EXPECT_FALSE(readJson(plain + "/experiment.json")["episode"].contains("root_step"));
  EXPECT_NE(cli::readFile(now + "/run-000-results.csv"), cli::readFile(plain + "/run-000-results.csv"));
  // An old record: a new experiment's with the field taken out, its run not begun.
  ASSERT_EQ(cli::run(args + "--out " + old).code, 0);
  recordFromBefore(old, "root_step");
  const cli::Result r = cli::run("evolve --resume " + old);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(cli::readFile(old + "/run-000-results.csv"), cli::readFile(plain + "/run-000-results.csv"));
  EXPECT_EQ(cli::readFile(old + "/run-000-generations.csv"), cli::readFile(plain + "/run-000-generations.csv"));
  expectUsageError(args + "--module " + moduleWithRootStep(freshDir("root-bad"), "bogus") + " --out " +
                       freshDir("root-bad"),
                   "unknown root step 'bogus'; allowed: com-follows-momentum, plain");
}

namespace {

// The same for the later default laws: an experiment recorded before one (no
// episode.`key`) resumes with it off (engine.`key` = `off`).
void expectARecordFromBeforeTheLawResumesWithItOff(const std::string& key, const std::string& on,
                                                   const std::string& off, const std::string& error) {
  const std::string now = freshDir(key + "-now"), old = freshDir(key + "-old"), before = freshDir(key + "-before");
  const std::string args = kTiny + "--algorithm ob-pso --generations 3 --runs 1 ";
  ASSERT_EQ(cli::run(args + "--out " + now).code, 0);
  EXPECT_EQ(readJson(now + "/experiment.json")["episode"][key], on);
  ASSERT_EQ(cli::run(args + "--module " + moduleWithEngine(before, key, off) + " --out " + before).code, 0);
  EXPECT_FALSE(readJson(before + "/experiment.json")["episode"].contains(key));
  EXPECT_NE(cli::readFile(now + "/run-000-results.csv"), cli::readFile(before + "/run-000-results.csv"));
  ASSERT_EQ(cli::run(args + "--out " + old).code, 0);
  recordFromBefore(old, key);
  const cli::Result r = cli::run("evolve --resume " + old);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(cli::readFile(old + "/run-000-results.csv"), cli::readFile(before + "/run-000-results.csv"));
  expectUsageError(args + "--module " + moduleWithEngine(freshDir(key + "-bad"), key, "bogus") + " --out " +
                       freshDir(key + "-bad"),
                   error);
}

}  // namespace

TEST(EvolveCli, ExperimentsFromBeforeTheSlipOnsetResumeWithTheOldOnset) {
  expectARecordFromBeforeTheLawResumesWithItOff("slip_onset", "breaking-force", "slip-velocity",
                                                "unknown slip onset 'bogus'; allowed: breaking-force, slip-velocity");
}

TEST(EvolveCli, ExperimentsFromBeforeTheLandingSwitchResumeWithoutIt) {
  expectARecordFromBeforeTheLawResumesWithItOff("landing", "new-velocity", "start-of-step",
                                                "unknown landing 'bogus'; allowed: new-velocity, start-of-step");
}

// Sliding friction with this step's normal force is a module file's choice
// (engine.sliding_normal), recorded in the experiment; a record without it
// resumes with the last step's normal force, the default.
TEST(EvolveCli, TheSlidingNormalIsRecordedAndARecordWithoutItResumesWithTheDefault) {
  const std::string now = freshDir("normal-now"), old = freshDir("normal-old"), plain = freshDir("normal-plain");
  const std::string args = kTiny + "--algorithm ob-pso --generations 3 --runs 1 ";
  const std::string module = moduleWithEngine(now, "sliding_normal", "this-step");
  ASSERT_EQ(cli::run(args + "--module " + module + " --out " + now).code, 0);
  EXPECT_EQ(readJson(now + "/experiment.json")["episode"]["sliding_normal"], "this-step");
  ASSERT_EQ(cli::run(args + "--out " + plain).code, 0);
  EXPECT_FALSE(readJson(plain + "/experiment.json")["episode"].contains("sliding_normal"));
  EXPECT_NE(cli::readFile(now + "/run-000-results.csv"), cli::readFile(plain + "/run-000-results.csv"));
  ASSERT_EQ(cli::run(args + "--module " + module + " --out " + old).code, 0);
  recordFromBefore(old, "sliding_normal");
  const cli::Result r = cli::run("evolve --resume " + old);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(cli::readFile(old + "/run-000-results.csv"), cli::readFile(plain + "/run-000-results.csv"));
  expectUsageError(args + "--module " + moduleWithEngine(freshDir("normal-bad"), "sliding_normal", "bogus") +
                       " --out " + freshDir("normal-bad"),
                   "unknown sliding normal 'bogus'; allowed: this-step, last-step");
}
