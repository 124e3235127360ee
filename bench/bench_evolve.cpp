#include "bench_evolve.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>

#include "engine/batch_state.hpp"
#include "ubot/evolution.hpp"
#include "ubot/precision.hpp"

namespace bench {

namespace {

namespace fs = std::filesystem;

// A directory of our own under the system's temporary one, removed on scope exit.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("ubot-bench-evolve-" + std::to_string(rd()) + std::to_string(rd()));
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

EvolveBench runEvolveBench(const EvolveBenchCase& c) {
  EvolveBench b;
  const long particles = c.options.particles;
  b.episodes = c.options.runs * c.options.generations * particles;
  const long width = engine::BatchState::blockWidth(ubot::parsePrecision(c.options.precision, "--precision"));
  for (const int threads : c.threads) {
    const ScratchDir dir;
    ubot::EvolveOptions o = c.options;
    o.out = (dir.path / "experiment").string();
    o.threads = threads;
    fs::create_directories(dir.path);
    ubot::Evolution evolution(o);
    const auto start = std::chrono::steady_clock::now();
    evolution.evolve();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const long batch = static_cast<long>(evolution.pooledRuns()) * particles;
    int stepped = 0;
    // As ubot::runEpisodes plans the oracle's batches (no observer: sliced).
    for (const engine::PlannedBlock& p : engine::planBlocks(static_cast<int>(batch), static_cast<int>(width),
                                                            evolution.batchThreads(), engine::Stepping::Sliced)
                                             .blocks)
      stepped += p.width;
    const double lanes = static_cast<double>(stepped) / static_cast<double>(batch);
    b.rows.push_back(
        {threads, evolution.concurrentRuns(), evolution.pooledRuns(), lanes, wall, static_cast<double>(b.episodes) / wall});
  }
  return b;
}

std::string evolveBenchText(const EvolveBenchCase& c, const EvolveBench& b) {
  const ubot::EvolveOptions& o = c.options;
  std::ostringstream s;
  s << "ubot bench --evolve: " << o.robot << ", " << o.controller << " controller, OB-PSO, " << o.particles
    << " particles, " << o.runs << " runs x " << o.generations << " generations (" << b.episodes
    << " episodes per row), every generation saved\n";
  char line[160];
  std::snprintf(line, sizeof line, "%7s  %15s  %14s  %13s  %8s  %10s  %12s\n", "threads", "concurrent runs",
                "runs per batch", "lanes/episode", "wall s", "episodes/s", "vs first row");
  s << line;
  for (const EvolveBenchRow& r : b.rows) {
    std::snprintf(line, sizeof line, "%7d  %15zu  %14zu  %13.2f  %8.2f  %10.1f  %12.2f\n", r.threads,
                  r.concurrent_runs, r.pooled_runs, r.lanes_per_episode, r.wall_s, r.episodes_per_s,
                  r.episodes_per_s / b.rows.front().episodes_per_s);
    s << line;
  }
  std::snprintf(line, sizeof line,
                "(lanes/episode: SIMD lanes stepped per episode, in blocks of %d lanes and short ones of half or a "
                "quarter)\n",
                engine::BatchState::blockWidth(ubot::parsePrecision(c.options.precision, "--precision")));
  s << line;
  return s.str();
}

nlohmann::json evolveBenchJson(const EvolveBenchCase& c, const EvolveBench& b) {
  const ubot::EvolveOptions& o = c.options;
  nlohmann::json rows = nlohmann::json::array();
  for (const EvolveBenchRow& r : b.rows)
    rows.push_back({{"threads", r.threads},
                    {"concurrent_runs", r.concurrent_runs},
                    {"pooled_runs", r.pooled_runs},
                    {"lanes_per_episode", r.lanes_per_episode},
                    {"wall_s", r.wall_s},
                    {"episodes_per_s", r.episodes_per_s}});
  return {{"robot", o.robot},          {"controller", o.controller}, {"algorithm", "ob-pso"},
          {"particles", o.particles},  {"runs", o.runs},             {"generations", o.generations},
          {"episodes", b.episodes},    {"rows", rows}};
}

}  // namespace bench
