// worm-8, batch 20, two-joint wave, the same genes (seed 1), one thread: one
// iteration steps all 20 robots once in our engine, in MuJoCo and in Bullet,
// so the three robot_steps/s (and their ratios) come from one run. Each
// starts from rest and is warmed up for a second of gait first. The 2-thread
// figures are `ubot bench --threads 2` (one whole episode per task there).
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <memory>

#include "bench_worms.hpp"
#include "engine/step.hpp"
#include "ubot/controller.hpp"
#ifdef UBOT_HAVE_MUJOCO
#include "bench/peers/mujoco_model.hpp"
#endif
#ifdef UBOT_HAVE_BULLET
#include "bench/peers/bullet_model.hpp"
#endif

namespace {

constexpr int kModules = 8, kBatch = 20;
constexpr double kWarm = 1.0;  // s
constexpr auto kController = ubot::ControllerType::TwoJointWave;

void count(benchmark::State& st) {
  st.counters["robot_steps/s"] = benchmark::Counter(static_cast<double>(st.iterations()) * kBatch,
                                                    benchmark::Counter::kIsRate);
}

void BM_Worm8Batch20_Ours(benchmark::State& st) {
  const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const ubot::Robot& r = bench::worm(kModules);
  const std::vector<double> genes = bench::wormGenes(r, kBatch);
  engine::BatchState s = bench::warmBatch(r, genes, kBatch, kWarm);
  for (auto _ : st) {
    bench::setTargets(r, genes, s);
    engine::step(r.model, s);
  }
  count(st);
}
BENCHMARK(BM_Worm8Batch20_Ours)->UseRealTime()->Unit(benchmark::kMillisecond);

// Steps every robot of a peer once per iteration, with the controller's
// targets at its own time; `Robot` has step(const double* targets).
template <class Robot>
void stepPeers(benchmark::State& st, std::vector<std::unique_ptr<Robot>>& robots) {
  const ubot::Robot& r = bench::worm(kModules);
  const std::vector<double> genes = bench::wormGenes(r, kBatch);
  const std::size_t G = genes.size() / kBatch;
  const double dt = r.model.options.dt;
  std::vector<double> targets(r.model.numJoints());
  long k = 0;
  auto stepAll = [&] {
    for (int i = 0; i < kBatch; ++i) {
      ubot::controllerTargets(kController, r, genes.data() + i * G, k * dt, targets.data());
      robots[i]->step(targets.data());
    }
    ++k;
  };
  while (k * dt < kWarm) stepAll();
  for (auto _ : st) stepAll();
  count(st);
}

#ifdef UBOT_HAVE_MUJOCO
void BM_Worm8Batch20_MuJoCo(benchmark::State& st) {
  const peers::MujocoModel model(bench::worm(kModules));
  std::vector<std::unique_ptr<peers::MujocoRobot>> robots;
  for (int i = 0; i < kBatch; ++i) robots.push_back(std::make_unique<peers::MujocoRobot>(model));
  stepPeers(st, robots);
}
BENCHMARK(BM_Worm8Batch20_MuJoCo)->UseRealTime()->Unit(benchmark::kMillisecond);
#endif

#ifdef UBOT_HAVE_BULLET
void BM_Worm8Batch20_Bullet(benchmark::State& st) {
  const ubot::Robot& r = bench::worm(kModules);
  std::vector<std::unique_ptr<peers::BulletModel>> robots;
  for (int i = 0; i < kBatch; ++i) {
    robots.push_back(std::make_unique<peers::BulletModel>(r.model));
    robots.back()->setState(r.rest);
  }
  stepPeers(st, robots);
}
BENCHMARK(BM_Worm8Batch20_Bullet)->UseRealTime()->Unit(benchmark::kMillisecond);
#endif

}  // namespace
