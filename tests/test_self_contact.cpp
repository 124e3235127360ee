// A curled worm's head and tail touch: the box-box contacts must find it,
// push the boxes apart, and not inject energy.
#include <gtest/gtest.h>

#include <numbers>

#include "engine/block_contacts.hpp"
#include "engine/box_box.hpp"
#include "test_models.hpp"

using namespace testing_models;
using engine::lanes::kLaneWidth;
using engine::lanes::lane;

namespace {

// worm-6 with every J00 bent the same way curls into a ring: at 1.05 rad the
// first module's P00 (the head) meets the last module's P10 (the tail).
RobotState curled(const ubot::Robot& r, double angle) {
  RobotState s = r.rest;
  s.p.z() = 0.3;
  for (int j : r.j00) s.q[j] = angle;
  return s;
}

// Deepest head-tail penetration in the current kinematics.
double headTailDepth(const Model& m, const RobotKinematics& k) {
  const Box& A = m.boxes.front();
  const Box& B = m.boxes.back();
  const Pose XA = k.boxPoseW(A), XB = k.boxPoseW(B);
  const BoxGeom ga{XA.R, XA.p, A.half};
  const BoxGeom gb{XB.R, XB.p, B.half};
  BoxContact c[kMaxBoxContacts];
  double deepest = 0;
  for (int i = 0, n = collideBoxes(ga, gb, c); i < n; ++i) deepest = std::max(deepest, c[i].depth);
  return deepest;
}

// The step's box-box pass on a block whose every lane holds the curled worm.
TEST(SelfContact, CurledWormHeadMeetsTail) {
  const ubot::Robot r = ubot::buildWorm(moduleDescription(), 6);
  const Model& m = r.model;
  RobotState s = curled(r, 1.05);
  s.qd[r.j00[0]] = 1.0;  // closing: head and tail approach
  RobotKinematics kin(m);
  ASSERT_GT(headTailDepth(m, kin.compute(s)), 0.0);
  BatchState batch(m, 1);
  batch.set(m, 0, s);
  BlockWorkspace w(m);
  batch.read(0, 1, w);  // lane 0, repeated in the padding lanes
  computePositions(m, w);
  computeVelocities(m, w);
  engine::ApartVector<engine::lanes::V6> f(m.numBodies(), engine::lanes::zero6());
  bool live[kLaneWidth];
  for (bool& b : live) b = true;
  blockSelfContacts(m, w, live, f);
  for (int l = 0; l < kLaneWidth; ++l) {
    EXPECT_GT(w.contacts[l], 0);
    const int head = m.boxes.front().body, tail = m.boxes.back().body;
    EXPECT_GT(lane(f[head], l).tail<3>().norm(), 0.0);
    EXPECT_GT(lane(f[tail], l).tail<3>().norm(), 0.0);
    Vec6 total = Vec6::Zero();  // internal forces: they cancel
    for (const engine::lanes::V6& fi : f) total += lane(fi, l);
    EXPECT_LT(total.norm(), 1e-9 * lane(f[head], l).norm());
  }
}

// The servos try to curl the ring tighter than the boxes allow: the head and
// tail must stay (nearly) apart, the impact must not add energy, and the
// squeezed ring comes to rest.
TEST(SelfContact, CurlingWormHeadAndTailStayApart) {
  ubot::Robot r = ubot::buildWorm(moduleDescription(), 6);
  r.model.options.ground = false;
  r.model.options.gravity = Vec3::Zero();
  Sim sim(r.model, curled(r, 0.9));
  double deepest = 0, ke_before = 0, ke_after = 0, ke_end = 0;
  int touching = 0;
  for (int k = 0; k < 2000; ++k) {
    for (int j : r.j00) sim.s.target(j, 0) = 1.25;
    sim.step();
    const RobotKinematics& ws = sim.kin();
    const double d = headTailDepth(r.model, ws), ke = ws.kineticEnergy();
    deepest = std::max(deepest, d);
    touching += d > 0;
    (touching ? ke_after : ke_before) = std::max(touching ? ke_after : ke_before, ke);
    ke_end = ke;
  }
  std::printf("curling worm-6: head and tail touching %d of 2000 steps, deepest %.3g mm, kinetic energy: "
              "max before touching %.3g J, after %.3g J, at the end %.3g J\n",
              touching, deepest * 1e3, ke_before, ke_after, ke_end);
  ASSERT_FALSE(sim.s.failed[0]);
  EXPECT_GT(touching, 500);          // they did meet and stay in contact
  EXPECT_LT(deepest, 5e-3);          // instead of the 60 mm the servos aim for
  EXPECT_LE(ke_after, ke_before);    // the impact takes energy, never gives it
  EXPECT_LT(ke_end, 1e-6);           // and the squeezed ring is at rest
}

}  // namespace

namespace {

// Two boxes on a hinge, the arm's box 5 mm into the base's, released without
// gravity: the penetration is resolved without flinging the arm.
TEST(SelfContact, PushedInBoxesSeparateSlowly) {
  const Model m = hingedBoxes(Vec3::UnitY(), Vec3(0, 0, -0.2));
  Sim sim(m, restState(m));
  double fastest = 0;
  for (int k = 0; k < 500; ++k) {
    sim.step();
    fastest = std::max(fastest, std::abs(sim.s.qd(0, 0)) * 0.2);  // speed of the box centre
  }
  std::printf("box-box pushed 5 mm in and released: fastest %.3g m/s\n", fastest);
  EXPECT_LT(fastest, 0.5);
}

}  // namespace
