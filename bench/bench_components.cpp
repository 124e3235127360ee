// The parts of a block's step, on batches warmed into the gait: kinematics,
// articulated-body pass, contact detection and contact forces; worm-4/8/16 at
// batch 1 and 64. Each part runs on every block of the batch, on the
// intermediates the last step left in the block's workspace (so a part sees
// the contacts of a walking robot). Counted per robot: a batch of 1 still
// computes a whole block of kLaneWidth lanes, which is what it costs.
// This is the one file to adapt when the block functions change.
//   ground contacts  blockGroundContacts: vertex depths (detection) and the implicit force law
//   ground finish    blockFinishGroundContacts: every touching vertex's actual force after the ABA
//   box-box detect   bounding spheres (all lanes) + collideBoxes in the lanes that need it
//   box-box contacts blockSelfContacts: the detection above plus the impulses
#include <benchmark/benchmark.h>

#include <functional>

#include "bench_worms.hpp"
#include "engine/block_contacts.hpp"
#include "engine/block_dynamics.hpp"
#include "engine/tree.hpp"
#include "engine/box_box.hpp"

namespace {

using engine::BlockWorkspace;
using Part = std::function<void(const engine::Model&, BlockWorkspace&)>;
using engine::lanes::kLaneWidth;

void runPart(benchmark::State& st, const Part& part) {
  const int modules = static_cast<int>(st.range(0)), lanes = static_cast<int>(st.range(1));
  const ubot::Robot& r = bench::worm(modules);
  engine::BatchState s = bench::warmBatch(r, bench::wormGenes(r, lanes), lanes, bench::kWarmSeconds);
  for (auto _ : st) {
    for (BlockWorkspace& w : s.workspaces<engine::lanes::LanesD>()) part(r.model, w);
    benchmark::ClobberMemory();
  }
  st.counters["robot_calls/s"] = benchmark::Counter(static_cast<double>(st.iterations()) * lanes,
                                                    benchmark::Counter::kIsRate);
}

int boxBoxDetection(const engine::Model& m, BlockWorkspace& w) {
  engine::BoxContact out[engine::kMaxBoxContacts];
  int points = 0;
  auto& centre = w.box_centre;  // the block's own scratch: no allocation
  for (int b = 0; b < m.numBoxes(); ++b)
    centre[b] = engine::lanes::mul(w.R[m.boxes[b].body], m.boxes[b].pose.p) + w.p[m.boxes[b].body];
  for (const auto& [ia, ib] : m.box_pairs) {
    const engine::Box& A = m.boxes[ia];
    const engine::Box& B = m.boxes[ib];
    const double reach = A.half.norm() + B.half.norm();
    const auto near = engine::lanes::squaredNorm(centre[ia] - centre[ib]) <= reach * reach;
    for (int l = 0; l < kLaneWidth; ++l) {
      if (!near[l]) continue;
      const engine::BoxGeom ga{engine::lanes::lane(w.R[A.body], l) * A.pose.R, engine::lanes::lane(centre[ia], l), A.half};
      const engine::BoxGeom gb{engine::lanes::lane(w.R[B.body], l) * B.pose.R, engine::lanes::lane(centre[ib], l), B.half};
      points += engine::collideBoxes(ga, gb, out);
    }
  }
  return points;
}

void BM_Kinematics(benchmark::State& st) {
  runPart(st, [](const engine::Model& m, BlockWorkspace& w) {
    engine::computePositions(m, w);
    engine::computeVelocities(m, w);
  });
}
void BM_ArticulatedBody(benchmark::State& st) {
  runPart(st, [](const engine::Model& m, BlockWorkspace& w) { engine::articulatedBodyForward(m, w); });
}
void BM_GroundContacts(benchmark::State& st) {
  runPart(st, [](const engine::Model& m, BlockWorkspace& w) {
    engine::lanes::Lanes count(0.0);
    engine::blockGroundContacts(m, w, count);
    benchmark::DoNotOptimize(count);
  });
}
void BM_GroundFinish(benchmark::State& st) {
  runPart(st, [](const engine::Model& m, BlockWorkspace& w) {
    benchmark::DoNotOptimize(engine::blockFinishGroundContacts(m, w, false).slips);
  });
}
void BM_BoxBoxDetection(benchmark::State& st) {
  runPart(st, [](const engine::Model& m, BlockWorkspace& w) { benchmark::DoNotOptimize(boxBoxDetection(m, w)); });
}
void BM_BoxBoxContacts(benchmark::State& st) {
  runPart(st, [](const engine::Model& m, BlockWorkspace& w) {
    bool live[kLaneWidth];
    for (bool& b : live) b = true;
    engine::gravityForces(m, w, w.f_other);  // the contacts add to f_other: start it afresh
    engine::blockSelfContacts(m, w, live, w.f_other);
    benchmark::DoNotOptimize(w.contacts);
  });
}
void BM_Gravity(benchmark::State& st) {  // what BM_BoxBoxContacts includes besides the contacts
  runPart(st, [](const engine::Model& m, BlockWorkspace& w) { engine::gravityForces(m, w, w.f_other); });
}

#define UBOT_COMPONENT(f) \
  BENCHMARK(f)->ArgsProduct({{4, 8, 16}, {1, 64}})->ArgNames({"worm", "batch"})->Unit(benchmark::kMicrosecond)
UBOT_COMPONENT(BM_Kinematics);
UBOT_COMPONENT(BM_ArticulatedBody);
UBOT_COMPONENT(BM_GroundContacts);
UBOT_COMPONENT(BM_GroundFinish);
UBOT_COMPONENT(BM_BoxBoxDetection);
UBOT_COMPONENT(BM_BoxBoxContacts);
UBOT_COMPONENT(BM_Gravity);

}  // namespace
