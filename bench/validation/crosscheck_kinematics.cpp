// Scenarios 1 (model identity) and 2 (contact-free motion).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "bench/bench_case.hpp"
#include "crosscheck.hpp"
#include "engine/robot_kinematics.hpp"
#include "engine/step.hpp"
#include "free_flight_exact.hpp"

namespace validation {

using engine::Mat3;
using engine::Vec3;

std::vector<double> randomGenes(const ubot::Controller& c, const ubot::Robot& r, int count, std::uint64_t seed) {
  return bench::uniformGenes(c, r, count, seed);  // the same draw as `ubot bench`
}

std::vector<double> freeFlightGenes(const ubot::Controller& c, const ubot::Robot& r, std::uint64_t seed) {
  std::vector<double> genes = randomGenes(c, r, 1, seed);
  const std::vector<ubot::GeneRange> ranges = ubot::geneRanges(c, r);
  // Offsets (p1) from [-pi/2, pi/2] to [-0.5, 0.5] and amplitudes (p2) from
  // [0, pi/2] to [0, 0.5]: the targets stay within 1 rad.
  for (std::size_t k = 0; k < genes.size(); ++k) {
    const std::string& n = ranges[k].name;
    if (n.rfind("p1", 0) == 0 || n.rfind("p2", 0) == 0) genes[k] /= std::numbers::pi;
  }
  return genes;
}

namespace {

// The angle between two rotations, accurate near zero (atan2 of sin and cos).
double rotationAngle(const Mat3& A, const Mat3& B) {
  const Mat3 D = A.transpose() * B;
  const Vec3 s(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1));
  return std::atan2(0.5 * s.norm(), 0.5 * (D.trace() - 1.0));
}

engine::Quat randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return engine::Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
}

Vec3 randomVector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Vec3(u(rng), u(rng), u(rng));
}

}  // namespace

IdentityResult checkIdentity(const engine::Model& m, int samples, std::uint64_t seed, const BulletSettings& bs) {
  BulletModel bullet(m, bs);
  engine::RobotKinematics ws(m);
  std::mt19937_64 rng(seed);
  IdentityResult out;
  out.samples = samples;
  for (int k = 0; k < samples; ++k) {
    engine::RobotState s;
    s.p = randomVector(rng, 1.0);
    s.quat = randomRotation(rng);
    s.w = randomVector(rng, 3.0);
    s.v = randomVector(rng, 1.0);
    for (int j = 0; j < m.numJoints(); ++j) {
      s.q.push_back(std::uniform_real_distribution<double>(m.q_min[j], m.q_max[j])(rng));
      s.qd.push_back(std::uniform_real_distribution<double>(-3.0, 3.0)(rng));
    }
    ws.compute(s);
    bullet.setState(s);
    for (int b = 0; b < static_cast<int>(m.parts.size()); ++b) {
      const engine::Pose ours = ws.bodyPoseW(b), theirs = bullet.bodyPoseW(b);
      out.position = std::max(out.position, (ours.p - theirs.p).norm());
      out.rotation = std::max(out.rotation, rotationAngle(ours.R, theirs.R));
    }
    out.cog = std::max(out.cog, (ws.centerOfMass() - bullet.centerOfMass()).norm());
    for (int i = 0; i < m.numBodies(); ++i) {
      Vec3 w, v;
      bullet.bodyVelocityW(i, w, v);
      out.velocity = std::max(out.velocity, (ws.angularVelocityW(i) - w).norm());
      out.velocity = std::max(out.velocity, (ws.comVelocityW(i) - v).norm());
    }
  }
  return out;
}

namespace {

void accumulate(FreeFlightDiff& d, const engine::RobotState& a, const engine::RobotState& b) {
  for (std::size_t j = 0; j < a.q.size(); ++j) d.joint = std::max(d.joint, std::abs(a.q[j] - b.q[j]));
  d.base_position = std::max(d.base_position, (a.p - b.p).norm());
  d.base_rotation = std::max(d.base_rotation, rotationAngle(a.quat.toRotationMatrix(), b.quat.toRotationMatrix()));
}

// Angular momentum about the centre of mass, from computed kinematics.
double momentumAboutCom(const engine::RobotKinematics& ws) {
  const engine::Vec6 h = ws.spatialMomentumW();  // about W's origin
  return (engine::ang(h) - ws.centerOfMass().cross(engine::lin(h))).norm();
}

}  // namespace

ubot::Robot freeFlightRobot(const ubot::Robot& r, double dt, bool gravity, bool fixed_base) {
  ubot::Robot free = r;
  free.model.options.fixed_base = fixed_base;
  free.model.options.ground = false;
  if (!gravity) free.model.options.gravity = Vec3::Zero();
  free.model.box_pairs.clear();
  free.model.options.dt = dt;
  return free;
}

engine::RobotState freeFlightStart(const ubot::Robot& r) {
  engine::RobotState s0 = r.rest;
  s0.p.z() += 1.0;
  return s0;
}

FreeFlightResult checkFreeFlight(const ubot::Robot& r, const ubot::Controller& c, const std::vector<double>& genes,
                                 double dt, double seconds, const BulletSettings& bs, bool gravity,
                                 bool fixed_base, const ExactFlight* exact) {
  const ubot::Robot free = freeFlightRobot(r, dt, gravity, fixed_base);
  const engine::Model& m = free.model;
  const engine::RobotState s0 = freeFlightStart(r);

  engine::BatchState ours(m, 1);
  ours.set(m, 0, s0);
  BulletModel bullet(m, bs);
  bullet.setState(s0);
  engine::RobotState bullet_before = bullet.state();
  engine::RobotKinematics ws(m);

  FreeFlightResult out;
  out.dt = dt;
  out.seconds = seconds;
  std::vector<double> targets(m.numJoints());
  const long steps = std::lround(seconds / dt);
  const long per_sample = exact ? std::lround(exact->sample / dt) : 0;
  ubot::ControllerTargets controller(c, free);
  for (long k = 1; k <= steps; ++k) {
    controller(genes.data(), (k - 1) * dt, targets.data());
    for (int j = 0; j < m.numJoints(); ++j) ours.target(j, 0) = targets[j];
    engine::step(m, ours);
    bullet.step(targets.data());
    const engine::RobotState a = ours.get(m, 0), b = bullet.state();
    accumulate(out.same_time, a, b);
    accumulate(out.shifted, a, bullet_before);
    bullet_before = b;
    // The continuous answer has no joint limits: compared until its joints reach one.
    if (exact && k % per_sample == 0 && k / per_sample <= exact->within_limits) {
      const engine::RobotState& e = exact->states[k / per_sample - 1];
      accumulate(out.ours_exact, a, e);
      accumulate(out.bullet_exact, b, e);
    }
    ws.compute(a);
    out.ours_momentum = std::max(out.ours_momentum, momentumAboutCom(ws));
    ws.compute(b);
    out.bullet_momentum = std::max(out.bullet_momentum, momentumAboutCom(ws));
  }
  return out;
}

}  // namespace validation
