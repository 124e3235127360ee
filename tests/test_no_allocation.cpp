// step() must not allocate: every operator new while `counting` is counted,
// on any thread.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "test_models.hpp"
#include "ubot/controller.hpp"
#include "ubot/controller_expression.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (counting) ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace testing_models;

namespace {

long allocationsDuring(const std::function<void()>& f) {
  allocations = 0;
  counting = true;
  f();
  counting = false;
  return allocations;
}

TEST(NoAllocation, StepOfAWalkingWorm) {
  const ubot::Robot r = ubot::buildWorm(moduleDescription(), 8);
  BatchState s(r.model, 4);
  for (int l = 0; l < 4; ++l) s.set(r.model, l, r.rest);
  const double genes[] = {-0.3, 1.2, 0.9, 0.5};
  std::vector<double> targets(r.model.numJoints());
  long total = 0, contacts_before = 0;
  for (int k = 0; k < 1000; ++k) {
    for (int l = 0; l < 4; ++l) {
      ubot::controllerTargets(ubot::ControllerType::TwoJointWave, r, genes, s.time, targets.data());
      for (int j = 0; j < r.model.numJoints(); ++j) s.target(j, l) = targets[j];
    }
    total += allocationsDuring([&] { step(r.model, s); });
  }
  EXPECT_GT(s.contactPoints(0), contacts_before);  // the ground contact path ran
  EXPECT_EQ(total, 0);
}

// An expression controller's targets: its parsers are compiled when it is made.
TEST(NoAllocation, ExpressionControllerTargets) {
  const ubot::Robot r = ubot::buildWorm(moduleDescription(), 8);
  ubot::ControllerTargets targets(
      ubot::parseController("expr:p1 + p2*sin(w*t + i*p3 + j*p4); J10[3] = p1*cos(w*t); p1 in [-1, 1]; "
                            "p2 in [0, 1]; p3 in [-pi, pi] periodic; p4 in [-pi, pi] periodic"),
      r);
  const double genes[] = {-0.3, 1.2, 0.9, 0.5};
  std::vector<double> out(r.model.numJoints());
  const long total = allocationsDuring([&] {
    for (int k = 0; k < 1000; ++k) targets(genes, 0.001 * k, out.data());
  });
  EXPECT_NE(out[r.j10[3]], out[r.j10[2]]);  // both formulas ran
  EXPECT_EQ(total, 0);
}

// Two boxes overlapping by 5 mm: the box-box path runs too.
TEST(NoAllocation, StepWithBoxBoxContacts) {
  const Model m = hingedBoxes(Vec3::UnitZ(), Vec3::Zero());
  ASSERT_EQ(m.box_pairs.size(), 1u);
  BatchState s(m, 2);
  for (int l = 0; l < 2; ++l) s.set(m, l, restState(m));
  long total = 0;
  for (int k = 0; k < 200; ++k) total += allocationsDuring([&] { step(m, s); });
  EXPECT_GT(s.contactPoints(0), 0.0);
  EXPECT_EQ(total, 0);
}

// Several blocks on two threads: the parallel path of step() and runBlocks()
// (what episodes use) allocates nothing either.
TEST(NoAllocation, BlocksInParallelOnTwoThreads) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  const ubot::Robot r = ubot::buildWorm(moduleDescription(), 8);
  const int lanes = 2 * engine::lanes::kLaneWidth + 1;  // three blocks, the last one short
  BatchState s(r.model, lanes);
  ASSERT_EQ(s.blocks(), 3);
  for (int l = 0; l < lanes; ++l) s.set(r.model, l, r.rest);
  std::vector<std::vector<double>> targets(s.blocks(), std::vector<double>(r.model.numJoints()));
  const engine::BlockHook before = [&](int first, int count, long, double t) {
    std::vector<double>& tg = targets[s.blockOfLane(first)];
    for (int l = first; l < first + count; ++l) {
      const double genes[] = {-0.3 + 0.05 * l, 1.2, 0.9, 0.5};
      ubot::controllerTargets(ubot::ControllerType::TwoJointWave, r, genes, t, tg.data());
      for (int j = 0; j < r.model.numJoints(); ++j) s.target(j, l) = tg[j];
    }
  };
  const engine::BlockHook after = [](int, int, long, double) {};
  runBlocks(r.model, s, 10, before, after);  // the thread pool starts on the first parallel loop
  long total = 0;
  for (int k = 0; k < 500; ++k) {
    before(0, lanes, 0, s.time);
    total += allocationsDuring([&] { step(r.model, s); });
  }
  total += allocationsDuring([&] { runBlocks(r.model, s, 500, before, after); });
  for (int l = 0; l < lanes; ++l) EXPECT_GT(s.contactPoints(l), 0.0) << l;
  EXPECT_EQ(total, 0);
}

}  // namespace
