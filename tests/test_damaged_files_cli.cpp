// ubot evolve --resume on an experiment whose files were damaged after they
// were written (truncated, edited, emptied): refused with exit 2, the file
// named, and every file of the experiment left exactly as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "cli_process.hpp"
#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using cli::contains;

const std::string kArgs =
    "evolve --robot worm-2 --controller wave --seconds 1 --particles 6 --seed 9 --algorithm bsb-pso --behaviour 1 "
    "--generations 6 --runs 3 --threads 1 ";

// A finished experiment, made once and copied for each damage.
const std::string& finished() {
  static const std::string dir = [] {
    const std::string d = std::string(UBOT_BINARY_DIR) + "/damage-tests/finished";
    fs::remove_all(d);
    fs::create_directories(fs::path(d).parent_path());
    const cli::Result r = cli::run(kArgs + "--out " + d);
    EXPECT_EQ(r.code, 0) << r.out;
    return d;
  }();
  return dir;
}

// Bytes and modification times of every file.
std::map<std::string, std::pair<std::string, fs::file_time_type>> snapshot(const std::string& dir) {
  std::map<std::string, std::pair<std::string, fs::file_time_type>> files;
  for (const auto& e : fs::directory_iterator(dir))
    files[e.path().filename().string()] = {cli::readFile(e.path()), fs::last_write_time(e.path())};
  return files;
}

// Copies the finished experiment, lets `damage` edit `file` in the copy,
// resumes it and checks the refusal.
template <class Damage>
void expectRefused(const std::string& name, const std::string& file, Damage damage, const std::string& message) {
  SCOPED_TRACE(name);
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/damage-tests/" + name;
  fs::remove_all(dir);
  fs::copy(finished(), dir);
  const std::string path = dir + "/" + file;
  std::string bytes = cli::readFile(path);
  damage(bytes);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  const auto before = snapshot(dir);
  const cli::Result r = cli::run("evolve --resume " + dir);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "ubot: error: " + path)) << r.out;
  EXPECT_TRUE(contains(r.out, message)) << r.out;
  EXPECT_TRUE(before == snapshot(dir)) << "a refused resume must leave every file as it was";
}

TEST(DamagedFiles, ResumeRefusesThemByNameAndTouchesNothing) {
  expectRefused("state-truncated", "run-001-state.json", [](std::string& b) { b.resize(b.size() / 2); },
                "not valid JSON");
  expectRefused("state-empty", "run-002-state.json", [](std::string& b) { b.clear(); }, "not valid JSON");
  expectRefused("state-edited", "run-001-state.json",
                [](std::string& b) { b.replace(b.find("\"generation\":6"), 14, "\"generation\":\"6\""); },
                "generation");
  expectRefused("results-edited", "run-002-results.csv",
                [](std::string& b) { b[b.find('\n') + 1] = '7'; }, "not the result list its run's state gives");
  expectRefused("results-truncated", "run-000-results.csv", [](std::string& b) { b.resize(b.size() - 20); },
                "not the result list its run's state gives");
  expectRefused("generations-cut", "run-001-generations.csv",
                [](std::string& b) { b.resize(b.find('\n', b.find('\n') + 1) + 1); }, "holds 1 generations");
  expectRefused("generations-garbled", "run-000-generations.csv",
                [](std::string& b) { b[b.find('\n') + 1] = 'x'; }, "is not a number");
  expectRefused("archive-cut", "run-002-archive.csv", [](std::string& b) { b.resize(b.find('\n') + 1); },
                "archive entries");
  expectRefused("experiment-truncated", "experiment.json", [](std::string& b) { b.resize(b.size() - 3); },
                "not valid JSON");
}

}  // namespace
