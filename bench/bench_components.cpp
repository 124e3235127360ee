// The parts of one lane's step, on lanes warmed into the gait: kinematics,
// articulated-body pass, contact detection and contact forces; worm-4/8/16 at
// batch 1 and 64 (64 lanes' workspaces, so the batch's memory traffic shows).
// This is the one file to adapt when the per-lane engine functions change.
//   ground contacts  applyGroundContacts: vertex depths (detection) and the implicit force law
//   ground finish    finishGroundContacts: every touching vertex's actual force after the ABA
//   box-box detect   bounding spheres + collideBoxes over the model's box pairs
//   box-box contacts applySelfContacts: the detection above plus the impulses
#include <benchmark/benchmark.h>

#include <functional>

#include "bench_worms.hpp"
#include "engine/box_box.hpp"
#include "engine/contacts.hpp"
#include "engine/dynamics.hpp"
#include "engine/kinematics.hpp"

namespace {

using Part = std::function<void(const engine::Model&, engine::Workspace&)>;

// The inputs of every part, as the step computes them before its first ABA
// (the joint torques are the last step's, left in ws.tau).
void prepare(const engine::Model& m, engine::Workspace& ws) {
  engine::computePositions(m, ws.root_p, ws.root_quat, ws);
  engine::computeVelocities(m, ws.root_twist, ws);
  engine::applyGravity(m, ws);
  engine::applySelfContacts(m, ws);
  if (m.options.ground) {
    engine::applyGroundContacts(m, ws);
    for (int i = 0; i < m.numBodies(); ++i) ws.f_ext[i] += ws.f_ground[i];
  }
  engine::articulatedBodyForward(m, ws);
}

void runPart(benchmark::State& st, const Part& part) {
  const int modules = static_cast<int>(st.range(0)), lanes = static_cast<int>(st.range(1));
  const ubot::Robot& r = bench::worm(modules);
  std::vector<engine::Workspace> ws = bench::warmLanes(r, bench::wormGenes(r, lanes), lanes, bench::kWarmSeconds);
  for (engine::Workspace& w : ws) prepare(r.model, w);
  for (auto _ : st) {
    for (engine::Workspace& w : ws) part(r.model, w);
    benchmark::ClobberMemory();
  }
  st.counters["robot_calls/s"] = benchmark::Counter(static_cast<double>(st.iterations()) * lanes,
                                                    benchmark::Counter::kIsRate);
}

int boxBoxDetection(const engine::Model& m, const engine::Workspace& ws) {
  engine::BoxContact out[engine::kMaxBoxContacts];
  int points = 0;
  for (const auto& [ia, ib] : m.box_pairs) {
    const engine::Box& A = m.boxes[ia];
    const engine::Box& B = m.boxes[ib];
    const engine::BoxGeom ga{ws.R[A.body] * A.pose.R, ws.R[A.body] * A.pose.p + ws.p[A.body], A.half};
    const engine::BoxGeom gb{ws.R[B.body] * B.pose.R, ws.R[B.body] * B.pose.p + ws.p[B.body], B.half};
    const double reach = A.half.norm() + B.half.norm();
    if ((ga.p - gb.p).squaredNorm() > reach * reach) continue;
    points += engine::collideBoxes(ga, gb, out);
  }
  return points;
}

void BM_Kinematics(benchmark::State& st) {
  runPart(st, [](const engine::Model& m, engine::Workspace& ws) {
    engine::computePositions(m, ws.root_p, ws.root_quat, ws);
    engine::computeVelocities(m, ws.root_twist, ws);
  });
}
void BM_ArticulatedBody(benchmark::State& st) {
  runPart(st, [](const engine::Model& m, engine::Workspace& ws) { engine::articulatedBodyForward(m, ws); });
}
void BM_GroundContacts(benchmark::State& st) {
  runPart(st, [](const engine::Model& m, engine::Workspace& ws) { benchmark::DoNotOptimize(engine::applyGroundContacts(m, ws)); });
}
void BM_GroundFinish(benchmark::State& st) {
  runPart(st, [](const engine::Model& m, engine::Workspace& ws) {
    benchmark::DoNotOptimize(engine::finishGroundContacts(m, ws, false));
  });
}
void BM_BoxBoxDetection(benchmark::State& st) {
  runPart(st, [](const engine::Model& m, engine::Workspace& ws) { benchmark::DoNotOptimize(boxBoxDetection(m, ws)); });
}
void BM_BoxBoxContacts(benchmark::State& st) {
  runPart(st, [](const engine::Model& m, engine::Workspace& ws) {
    engine::applyGravity(m, ws);  // applySelfContacts adds to f_ext: start it afresh
    benchmark::DoNotOptimize(engine::applySelfContacts(m, ws));
  });
}
void BM_Gravity(benchmark::State& st) {  // what BM_BoxBoxContacts includes besides the contacts
  runPart(st, [](const engine::Model& m, engine::Workspace& ws) { engine::applyGravity(m, ws); });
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
