// ubot under mpirun: the runs of an experiment and of a grid spread over
// ranks write the bytes of one process, a part-done experiment resumes under
// MPI to those bytes, and commands that do not share runs refuse several ranks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "cli_runner.hpp"
#include "cli_process.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return cli::freshTempDir("ubot-mpi-" + name); }

cli::Result mpirun(int ranks, const std::string& args) {
  return cli::runCommand(std::string(UBOT_MPIEXEC) + " --allow-run-as-root --oversubscribe -n " +
                         std::to_string(ranks) + " " + UBOT_BINARY_DIR + "/tools/ubot " + args);
}


const std::string kEvolve =
    "evolve --robot worm-2 --controller wave --seconds 1 --particles 4 --generations 4 --runs 5 --seed 3 "
    "--algorithm bsb-pso --threads 1";

TEST(MpiCli, ThreeRanksWriteTheBytesOfOneProcess) {
  const fs::path one = scratch("evolve-one"), three = scratch("evolve-three");
  const cli::Result alone = cli::run(kEvolve + " --out " + one.string());
  ASSERT_EQ(alone.code, 0) << alone.out;
  const cli::Result shared = mpirun(3, kEvolve + " --out " + three.string());
  ASSERT_EQ(shared.code, 0) << shared.out;
  EXPECT_EQ(cli::treeOf(three), cli::treeOf(one));
  // Rank 0 alone speaks, and its summary is of every run.
  const std::string summary = "5 of 5 runs complete";
  EXPECT_TRUE(cli::contains(shared.out, summary)) << shared.out;
  EXPECT_EQ(shared.out.find(summary), shared.out.rfind(summary)) << shared.out;
  // Rank 0 evolved its share alone: runs 0 and 3 of 5, 4 generations each.
  EXPECT_TRUE(cli::contains(shared.out, "evolve: 8/8 generations")) << shared.out;
}

TEST(MpiCli, APartDoneExperimentResumesUnderMpiToTheBytesOfOneProcess) {
  const fs::path one = scratch("resume-one"), part = scratch("resume-part");
  ASSERT_EQ(cli::run(kEvolve + " --out " + one.string()).code, 0);
  ASSERT_EQ(cli::run(kEvolve + " --out " + part.string()).code, 0);
  // Runs 1 and 3 as if their ranks were killed before their first save.
  for (const char* run : {"run-001-", "run-003-"})
    for (const char* file : {"state.json", "generations.csv", "results.csv", "archive.csv"})
      fs::remove(part / (std::string(run) + file));
  ASSERT_NE(cli::treeOf(part), cli::treeOf(one));
  const cli::Result resumed = mpirun(2, "evolve --resume " + part.string() + " --threads 1");
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_EQ(cli::treeOf(part), cli::treeOf(one));
}

TEST(MpiCli, AGridOnTwoRanksWritesTheBytesOfOneProcess) {
  const auto grid = [](const fs::path& dir) {
    fs::create_directories(dir);
    std::ofstream(dir / "grid.json") << R"({"format": "ubot-reproduction-grid", "version": 1, "title": "small",
      "threshold": 0.05, "top": 3,
      "defaults": {"particles": 4, "runs": 3, "generations": 3, "seed": 9, "seconds": 1},
      "experiments": [
        {"name": "ob", "robot": "worm-4", "controller": "wave", "algorithm": "ob-pso"},
        {"name": "b1", "robot": "worm-4", "controller": "wave", "algorithm": "bsb-pso", "behaviour": 1}],
      "claims": [{"id": "b1-same", "source": "s", "statement": "t", "paper": "p", "test": "no_difference",
                  "a": "b1", "b": "ob"}]})";
    return (dir / "grid.json").string();
  };
  const fs::path one = scratch("grid-one"), two = scratch("grid-two");
  const std::string g = grid(scratch("grid-file"));
  const cli::Result alone = cli::run("reproduce " + g + " --threads 1 --out " + one.string());
  ASSERT_EQ(alone.code, 0) << alone.out;
  const cli::Result shared = mpirun(2, "reproduce " + g + " --threads 1 --out " + two.string());
  ASSERT_EQ(shared.code, 0) << shared.out;
  EXPECT_EQ(cli::treeOf(two), cli::treeOf(one));
  EXPECT_TRUE(cli::contains(shared.out, "b1-same: ")) << shared.out;
  // Rank 0's share: the grid's runs 0, 2 and 4 of 6, 3 generations each.
  EXPECT_TRUE(cli::contains(shared.out, "9 run-generations")) << shared.out;
}

TEST(MpiCli, CommandsThatDoNotShareRunsRefuseSeveralRanks) {
  const cli::Result r = mpirun(2, "sim --robot worm-2 --controller wave --genes 0,0.5,0");
  EXPECT_NE(r.code, 0) << r.out;
  EXPECT_TRUE(cli::contains(r.out, "only evolve and reproduce run on several MPI ranks")) << r.out;
}

}  // namespace
