// The whole step, engine::step on a batch (with the controller's targets set
// each step, as in an episode): worm-4/8/16 at batch 1, 8, 20, 64 and 256 on
// one thread, and worm-8 on two; BM_StepFloat the same with float lanes.
// BM_ControllerTargets is the targets alone; BM_ExpressionTargets the same
// controller typed as an expression (docs/controllers.md).
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <numeric>

#include "bench_worms.hpp"
#include "engine/step.hpp"
#include "ubot/controller.hpp"

namespace {

double contactSum(const engine::BatchState& s) {
  double sum = 0;
  for (int l = 0; l < s.lanes; ++l) sum += s.contactPoints(l);
  return sum;
}

void stepIn(benchmark::State& st, engine::Precision precision) {
  const int modules = static_cast<int>(st.range(0)), batch = static_cast<int>(st.range(1));
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, st.range(2));
  ubot::Robot r = bench::worm(modules);
  r.model.options.precision = precision;
  const std::vector<double> genes = bench::wormGenes(r, batch);
  engine::BatchState s = bench::warmBatch(r, genes, batch, bench::kWarmSeconds, static_cast<int>(st.range(2)));
  const double contacts0 = contactSum(s);
  const engine::PassCounts p0 = s.passCounts();
  for (auto _ : st) {
    bench::setTargets(r, genes, s);
    engine::step(r.model, s);
  }
  const double robot_steps = static_cast<double>(st.iterations()) * batch;
  st.counters["robot_steps/s"] = benchmark::Counter(robot_steps, benchmark::Counter::kIsRate);
  st.counters["contacts"] = (contactSum(s) - contacts0) / robot_steps;  // per robot-step
  // Per block-step: articulated-body passes, and the corrective ones by reason.
  const engine::PassCounts p1 = s.passCounts();
  const double block_steps = static_cast<double>(p1.steps - p0.steps);
  st.counters["passes"] = (p1.passes - p0.passes) / block_steps;
  st.counters["slips"] = (p1.slips - p0.slips) / block_steps;
  st.counters["limits"] = (p1.limits - p0.limits) / block_steps;
  st.counters["pushes"] = (p1.pushes - p0.pushes) / block_steps;
  st.counters["normals"] = (p1.normals - p0.normals) / block_steps;
  st.counters["landings"] = (p1.landings - p0.landings) / block_steps;
  st.counters["lanes_needing"] = (p1.lanes_needing - p0.lanes_needing) / block_steps;
}

void BM_Step(benchmark::State& st) { stepIn(st, engine::Precision::Double); }
void BM_StepFloat(benchmark::State& st) { stepIn(st, engine::Precision::Float); }
BENCHMARK(BM_Step)
    ->ArgsProduct({{4, 8, 16}, {1, 8, 20, 64, 256}, {1}})
    ->Args({8, 20, 2})
    ->Args({8, 64, 2})
    ->Args({8, 256, 2})
    ->ArgNames({"worm", "batch", "threads"})
    ->UseRealTime()  // wall time: the 2-thread cases work on more than the calling thread
    ->Unit(benchmark::kMicrosecond);
// Float lanes: twice the robots per block.
BENCHMARK(BM_StepFloat)
    ->ArgsProduct({{4, 8, 16}, {16, 32, 64, 256}, {1}})
    ->Args({8, 32, 2})
    ->ArgNames({"worm", "batch", "threads"})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

void BM_ControllerTargets(benchmark::State& st) {
  const int modules = static_cast<int>(st.range(0)), batch = static_cast<int>(st.range(1));
  const ubot::Robot& r = bench::worm(modules);
  const std::vector<double> genes = bench::wormGenes(r, batch);
  engine::BatchState s(r.model, batch);
  for (auto _ : st) {
    bench::setTargets(r, genes, s);
    s.time += r.model.options.dt;
    benchmark::ClobberMemory();
  }
  st.counters["robot_steps/s"] = benchmark::Counter(static_cast<double>(st.iterations()) * batch,
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ControllerTargets)->ArgsProduct({{4, 8, 16}, {20}})->ArgNames({"worm", "batch"});

void BM_ExpressionTargets(benchmark::State& st) {
  const int modules = static_cast<int>(st.range(0)), batch = static_cast<int>(st.range(1));
  const ubot::Robot& r = bench::worm(modules);
  const std::vector<double> genes = bench::wormGenes(r, batch);
  engine::BatchState s(r.model, batch);
  ubot::ControllerTargets controller(
      ubot::parseController("expr:J00 = p1 + p2*sin(w*t + i*p3); J10 = p1 + p2*sin(w*t + i*p3 + p4); "
                            "p1 in [-pi/2, pi/2]; p2 in [0, pi/2]; p3 in [-pi, pi] periodic; p4 in [-pi, pi] periodic"),
      r);
  std::vector<double> t(r.model.numJoints());
  const std::size_t G = genes.size() / batch;
  for (auto _ : st) {
    for (int l = 0; l < batch; ++l) {
      controller(genes.data() + l * G, s.time, t.data());
      for (int j = 0; j < r.model.numJoints(); ++j) s.target(j, l) = t[j];
    }
    s.time += r.model.options.dt;
    benchmark::ClobberMemory();
  }
  st.counters["robot_steps/s"] = benchmark::Counter(static_cast<double>(st.iterations()) * batch,
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ExpressionTargets)->ArgsProduct({{4, 8, 16}, {20}})->ArgNames({"worm", "batch"});

}  // namespace
