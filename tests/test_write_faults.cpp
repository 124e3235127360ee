// ubot evolve on a disk that fills up or is read-only, with the faults
// injected into the real program by tests/fault/write_faults.cpp (LD_PRELOAD):
// a clear error naming the file, exit 1, every run's last complete generation
// kept, and --resume once the disk takes writes again giving the files of an
// uninterrupted run.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_process.hpp"
#include "same_files.hpp"
#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using cli::contains;

const std::string kArgs =
    "evolve --robot worm-2 --controller wave --seconds 1 --particles 6 --seed 5 --algorithm bsb-pso --behaviour 1 "
    "--generations 8 --runs 2 --threads 1 ";

std::string freshDir(const std::string& name) {
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/fault-tests/" + name;
  fs::remove_all(dir);
  fs::create_directories(fs::path(dir).parent_path());
  return dir;
}

// The environment that preloads the fault library onto `dir`. (An
// address-sanitized ubot wants its runtime first; the library does not mind.)
std::string faultEnv(const std::string& dir, const std::string& extra) {
  return "ASAN_OPTIONS=verify_asan_link_order=0 LD_PRELOAD=" + std::string(UBOT_WRITE_FAULTS) +
         " UBOT_FAULT_DIR=" + dir + " " + extra;
}

long long bytesWritten(const std::string& file) { return std::stoll(cli::readFile(file)); }

TEST(WriteFaults, FullDiskStopsNamingTheFileAndResumeEndsLikeAnUninterruptedRun) {
  const std::string whole = freshDir("enospc-whole"), count = freshDir("enospc-count.txt");
  // The whole run through the library, unlimited: it counts what is written.
  const cli::Result w = cli::run(kArgs + "--out " + whole, faultEnv(whole, "UBOT_FAULT_WRITTEN=" + count));
  ASSERT_EQ(w.code, 0) << w.out;
  const long long total = bytesWritten(count);
  ASSERT_GT(total, 10000) << "the library saw no writes";
  for (int k = 1; k <= 4; ++k) {
    SCOPED_TRACE("space for " + std::to_string(k) + "/5 of the run's writes");
    const std::string cut = freshDir("enospc-cut-" + std::to_string(k));
    const cli::Result full = cli::run(kArgs + "--out " + cut, faultEnv(cut, "UBOT_FAULT_SPACE=" + std::to_string(total * k / 5)));
    EXPECT_EQ(full.code, 1) << full.out;
    EXPECT_TRUE(contains(full.out, "ubot: error: " + cut + "/")) << full.out;
    EXPECT_TRUE(contains(full.out, "No space left on device")) << full.out;
    EXPECT_TRUE(contains(full.out, "ubot evolve --resume " + cut)) << full.out;
    // Every run's state is whole and at most one generation ahead of its table.
    for (const char* run : {"run-000", "run-001"}) {
      const std::string state = cut + "/" + run + "-state.json";
      if (!fs::exists(state)) continue;
      const nlohmann::json s = nlohmann::json::parse(cli::readFile(state));
      const int rows = cli::csvRows(cut + "/" + run + "-generations.csv");
      EXPECT_GE(rows + 1, s["generation"].get<int>()) << run;
      EXPECT_LE(rows, s["generation"].get<int>()) << run;
    }
    const cli::Result resumed = cli::run("evolve --resume " + cut);
    ASSERT_EQ(resumed.code, 0) << resumed.out;
    cli::expectSameFiles(whole, cut);
  }
}

TEST(WriteFaults, ReadOnlyOutputDirectoryIsRefusedNamingTheFile) {
  const std::string dir = freshDir("readonly");
  fs::create_directories(dir);
  const cli::Result r = cli::run(kArgs + "--out " + dir, faultEnv(dir, "UBOT_FAULT_READONLY=1"));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(contains(r.out, dir + "/experiment.json: cannot write: Read-only file system")) << r.out;
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(WriteFaults, ResumeOnAReadOnlyDiskWritesNothingWhenFinishedAndRefusesOtherwise) {
  const std::string dir = freshDir("readonly-resume");
  ASSERT_EQ(cli::run(kArgs + "--out " + dir).code, 0);
  const auto before = cli::filesOf(dir);
  const cli::Result finished = cli::run("evolve --resume " + dir, faultEnv(dir, "UBOT_FAULT_READONLY=1"));
  EXPECT_EQ(finished.code, 0) << finished.out;
  EXPECT_TRUE(before == cli::filesOf(dir));
  // Run 1 without its state: it must start again, and cannot.
  fs::remove(dir + "/run-001-state.json");
  const auto cut = cli::filesOf(dir);
  const cli::Result unfinished = cli::run("evolve --resume " + dir, faultEnv(dir, "UBOT_FAULT_READONLY=1"));
  EXPECT_EQ(unfinished.code, 1) << unfinished.out;
  EXPECT_TRUE(contains(unfinished.out, "cannot write: Read-only file system")) << unfinished.out;
  EXPECT_TRUE(cut == cli::filesOf(dir));
}

}  // namespace
