#pragma once
// Small models for the engine tests, and a one-lane simulation helper.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "engine/batch_state.hpp"
#include "engine/robot_kinematics.hpp"
#include "engine/model_builder.hpp"
#include "engine/step.hpp"
#include "ubot/module_description.hpp"
#include "ubot/robot.hpp"

namespace engine {
// For gtest's test names (found by ADL).
inline void PrintTo(Precision p, std::ostream* os) { *os << (p == Precision::Float ? "float" : "double"); }
}  // namespace engine

namespace testing_models {

using namespace engine;

inline RigidInertia boxInertia(double mass, const Vec3& size) {
  return {mass, Vec3::Zero(), solidBoxInertia(mass, size)};
}

// One free 80-mm, 0.3-kg box with its collision box.
inline Model freeBox(const Options& o = Options{}) {
  ModelBuilder b;
  b.options() = o;
  const Vec3 size(0.08, 0.08, 0.08);
  const int body = b.addBody("box", boxInertia(0.3, size));
  b.addBox(body, 0.5 * size, Pose{});
  return b.build();
}

// A fixed-base chain of `links` rods hanging along -z, each of length L, mass m
// at its tip (a small box), joints about y. No ground, no servos, no limits.
inline Model pendulumChain(int links, double L, double mass, Options o = Options{}) {
  o.fixed_base = true;
  o.ground = false;
  ModelBuilder b;
  b.options() = o;
  int parent = b.addBody("base", boxInertia(1.0, Vec3(0.05, 0.05, 0.05)));
  for (int k = 0; k < links; ++k) {
    const Vec3 small(0.01, 0.01, 0.01);
    // Names built with append: GCC 12 warns falsely (-Wrestrict) on "literal" + string.
    std::string name = "link";
    name += std::to_string(k);
    const int link = b.addBody(name, {mass, Vec3(0, 0, -L), solidBoxInertia(mass, small)});
    const Pose at_parent{Mat3::Identity(), k == 0 ? Vec3::Zero() : Vec3(0, 0, -L)};
    b.addRevolute(name + "-joint", parent, link, at_parent, Pose{}, Vec3::UnitY(), -1e9, 1e9);
    parent = link;
  }
  return b.build();
}

// Two 80-mm boxes, a fixed base and an arm on a hinge about `axis` through
// `pivot`, the arm's box 5 mm into the base's at q = 0. No ground, no gravity.
inline Model hingedBoxes(const Vec3& axis, const Vec3& pivot) {
  Options o;
  o.fixed_base = true;
  o.ground = false;
  o.gravity = Vec3::Zero();
  ModelBuilder b;
  b.options() = o;
  const Vec3 size(0.08, 0.08, 0.08);
  const int base = b.addBody("base", boxInertia(0.3, size));
  b.addBox(base, 0.5 * size, Pose{});
  const int arm = b.addBody("arm", {0.3, Vec3(0.075, 0, 0), solidBoxInertia(0.3, size)});
  b.addBox(arm, 0.5 * size, Pose{Mat3::Identity(), Vec3(0.075, 0, 0)});
  b.addRevolute("j", base, arm, Pose{Mat3::Identity(), pivot}, Pose{Mat3::Identity(), pivot}, axis, -3, 3);
  return b.build();
}

inline RobotState restState(const Model& m) {
  RobotState s;
  s.q.assign(m.numJoints(), 0.0);
  s.qd.assign(m.numJoints(), 0.0);
  return s;
}

// A random state of a model: joints within their limits, random root pose and twist.
inline RobotState randomState(const Model& m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotState s = restState(m);
  s.p = Vec3(u(rng), u(rng), u(rng));
  s.quat = Quat(u(rng), u(rng), u(rng), u(rng)).normalized();
  s.w = Vec3(u(rng), u(rng), u(rng)) * 2.0;
  s.v = Vec3(u(rng), u(rng), u(rng));
  for (int j = 0; j < m.numJoints(); ++j) {
    s.q[j] = 0.5 * (m.q_min[j] + m.q_max[j]) + 0.5 * (m.q_max[j] - m.q_min[j]) * u(rng);
    s.qd[j] = 3.0 * u(rng);
  }
  return s;
}

inline ubot::ModuleDescription moduleDescription() {
  return ubot::loadModuleDescription(ubot::defaultModuleFile());
}

// One-lane simulation.
struct Sim {
  const Model& m;
  BatchState s;
  RobotKinematics ws;
  Sim(const Model& model, const RobotState& x0) : m(model), s(model, 1), ws(model) { s.set(m, 0, x0); }
  void step() { engine::step(m, s); }
  RobotState state() const { return s.get(m, 0); }
  // Kinematics of the current state, for energies, COM and poses.
  const RobotKinematics& kin() { return ws.compute(s, 0); }
  double energy() {
    kin();
    return ws.kineticEnergy() + ws.potentialEnergy();
  }
};

// A test of the step run in both precisions (TEST_P, then
// UBOT_IN_BOTH_PRECISIONS(Suite)): each check gives its tolerance in double
// and in float, the float one derived where it is used. kFloatEps is float's
// unit roundoff: the state is rounded to float once per step.
inline constexpr double kFloatEps = 0x1p-24;
class BothPrecisions : public ::testing::TestWithParam<Precision> {
 protected:
  bool inFloat() const { return GetParam() == Precision::Float; }
  double tol(double in_double, double in_float) const { return inFloat() ? in_float : in_double; }
  Options options() const {
    Options o;
    o.precision = GetParam();
    return o;
  }
  // A model in this test's precision.
  Model inPrecision(Model m) const {
    m.options.precision = GetParam();
    return m;
  }
};
inline std::string precisionTestName(const ::testing::TestParamInfo<Precision>& i) {
  return i.param == Precision::Float ? "Float" : "Double";
}
#define UBOT_IN_BOTH_PRECISIONS(Suite)                                                                 \
  INSTANTIATE_TEST_SUITE_P(Lanes, Suite, ::testing::Values(Precision::Double, Precision::Float), \
                           testing_models::precisionTestName)

}  // namespace testing_models
