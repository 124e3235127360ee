#include "bench_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include <tbb/parallel_for.h>

namespace bench {

long BenchCase::steps() const { return std::lround(seconds / robot.model.options.dt); }

int BenchCase::geneCount() const { return static_cast<int>(ubot::geneRanges(controller, robot).size()); }

std::vector<double> uniformGenes(const ubot::Controller& c, const ubot::Robot& r, int count, std::uint64_t seed) {
  const std::vector<ubot::GeneRange> ranges = ubot::geneRanges(c, r);
  std::mt19937_64 rng(seed);
  std::vector<double> genes;
  genes.reserve(ranges.size() * count);
  for (int k = 0; k < count; ++k)
    for (const ubot::GeneRange& g : ranges) genes.push_back(std::uniform_real_distribution<double>(g.lo, g.hi)(rng));
  return genes;
}

const ubot::BodySpec* moduleBox(const ubot::ModuleDescription& d) {
  for (const std::string& name : d.body_order)
    if (d.bodies.at(name).collides) return &d.bodies.at(name);
  return nullptr;
}

void DepthStats::add(double depth) {
  ++points;
  sum += depth;
  max = std::max(max, depth);
}

void DepthStats::merge(const DepthStats& o) {
  points += o.points;
  sum += o.sum;
  max = std::max(max, o.max);
}

double median(std::vector<double> x) {
  std::erase_if(x, [](double v) { return !std::isfinite(v); });
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

Spread robotStepsPerSecond(const EngineResult& r) {
  std::vector<double> rate;
  for (double w : r.wall) rate.push_back(w > 0 ? r.robot_steps / w : 0.0);
  if (rate.empty()) return {};
  return {median(rate), *std::min_element(rate.begin(), rate.end()), *std::max_element(rate.begin(), rate.end())};
}

std::vector<double> timeRepetitions(int repetitions, const std::function<void(int)>& prepare,
                                    const std::function<void(int)>& run) {
  std::vector<double> wall;
  for (int k = 0; k < repetitions; ++k) {
    if (prepare) prepare(k);
    const auto t0 = std::chrono::steady_clock::now();
    run(k);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return wall;
}

// One task per robot: a peer's episodes share nothing, so each thread runs
// whole episodes with no synchronisation per step.
void forEachRobot(int batch, int threads, const std::function<void(int)>& f) {
  if (threads <= 1) {
    for (int i = 0; i < batch; ++i) f(i);
    return;
  }
  tbb::parallel_for(0, batch, [&](int i) { f(i); });
}

}  // namespace bench
