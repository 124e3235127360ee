// RK4 on (root pose, root velocity, q, qd) with the ABA's accelerations.
#include "free_flight_exact.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "engine/actuation.hpp"
#include "engine/algebra.hpp"
#include "engine/tree.hpp"

namespace validation {

namespace {

using engine::Vec3;
using Vector = Eigen::VectorXd;

// y = (p, quat w x y z, w, v, q, qd): root origin and orientation in W, its
// angular velocity and origin velocity in W, the joints.
constexpr int kP = 0, kQuat = 3, kW = 7, kV = 10, kJoints = 13;

Vector pack(const engine::RobotState& s) {
  const int n = static_cast<int>(s.q.size());
  Vector y(kJoints + 2 * n);
  y.segment<3>(kP) = s.p;
  y.segment<4>(kQuat) << s.quat.w(), s.quat.x(), s.quat.y(), s.quat.z();
  y.segment<3>(kW) = s.w;
  y.segment<3>(kV) = s.v;
  for (int j = 0; j < n; ++j) {
    y[kJoints + j] = s.q[j];
    y[kJoints + n + j] = s.qd[j];
  }
  return y;
}

engine::RobotState unpack(const Vector& y, int n) {
  engine::RobotState s;
  s.p = y.segment<3>(kP);
  s.quat = engine::Quat(y[kQuat], y[kQuat + 1], y[kQuat + 2], y[kQuat + 3]).normalized();
  s.w = y.segment<3>(kW);
  s.v = y.segment<3>(kV);
  s.q.assign(y.data() + kJoints, y.data() + kJoints + n);
  s.qd.assign(y.data() + kJoints + n, y.data() + kJoints + 2 * n);
  return s;
}

class Rhs {
 public:
  Rhs(const ubot::Robot& r, const ubot::Controller& c, const std::vector<double>& genes)
      : m_(r.model), t_(m_), controller_(c, r), genes_(genes), targets_(m_.numJoints()) {}

  Vector operator()(double time, const Vector& y) {
    const int n = m_.numJoints();
    const engine::RobotState s = unpack(y, n);
    engine::setState(t_, s);
    engine::computePositions(m_, t_);
    engine::computeVelocities(m_, t_);
    engine::gravityForces(m_, t_, t_.f_ext);
    controller_(genes_.data(), time, targets_.data());
    for (int j = 0; j < n; ++j) {
      // As the step's joint torques, without the limits: scenario 2's genes keep the joints inside them.
      t_.tau[j] = engine::jointServoTorque(m_, j, targets_[j], s.q[j], s.qd[j]);
      t_.implicit[j] = 0.0;
    }
    for (int i = 0; i < m_.numBodies(); ++i) t_.has_implicit[i] = 0;
    engine::articulatedBodyForward(m_, t_);

    Vector dy(y.size());
    dy.segment<3>(kP) = s.v;
    // dq/dt = (0, w) q / 2 with w in W.
    const Eigen::Quaterniond wq(0.0, s.w.x(), s.w.y(), s.w.z());
    const Eigen::Quaterniond q(y[kQuat], y[kQuat + 1], y[kQuat + 2], y[kQuat + 3]);
    const Eigen::Quaterniond dq = wq * q;
    dy.segment<4>(kQuat) << 0.5 * dq.w(), 0.5 * dq.x(), 0.5 * dq.y(), 0.5 * dq.z();
    // The root's spatial acceleration in L; the origin's classical one adds w x v.
    const Vec3 alpha = engine::algebra::toEigen(engine::algebra::ang(t_.a[0]));
    const Vec3 a = engine::algebra::toEigen(engine::algebra::lin(t_.a[0]));
    dy.segment<3>(kW) = alpha;
    dy.segment<3>(kV) = a + s.w.cross(s.v);
    for (int j = 0; j < n; ++j) {
      dy[kJoints + j] = s.qd[j];
      dy[kJoints + n + j] = t_.qdd[j];
    }
    return dy;
  }

 private:
  const engine::Model& m_;
  engine::TreeData<double> t_;
  ubot::ControllerTargets controller_;
  std::vector<double> genes_;
  std::vector<double> targets_;
};

std::vector<engine::RobotState> integrate(Rhs& f, const engine::RobotState& start, int joints, double h,
                                          long steps_per_sample, long samples) {
  Vector y = pack(start);
  std::vector<engine::RobotState> out;
  out.reserve(samples);
  long k = 0;
  for (long s = 0; s < samples; ++s) {
    for (long i = 0; i < steps_per_sample; ++i, ++k) {
      const double t = k * h;
      const Vector k1 = f(t, y);
      const Vector k2 = f(t + h / 2, y + (h / 2) * k1);
      const Vector k3 = f(t + h / 2, y + (h / 2) * k2);
      const Vector k4 = f(t + h, y + h * k3);
      y += (h / 6) * (k1 + 2 * k2 + 2 * k3 + k4);
      y.segment<4>(kQuat).normalize();
    }
    out.push_back(unpack(y, joints));
  }
  return out;
}

}  // namespace

ExactFlight exactFreeFlight(const ubot::Robot& free, const ubot::Controller& c, const std::vector<double>& genes,
                            const engine::RobotState& start, double h, double sample, double seconds) {
  ExactFlight out;
  out.h = h;
  out.sample = sample;
  const long per = std::lround(sample / h), samples = std::lround(seconds / sample);
  const int n = free.model.numJoints();
  Rhs f(free, c, genes);
  out.states = integrate(f, start, n, h, per, samples);
  const engine::Model& m = free.model;
  out.within_limits = samples;
  for (long s = 0; s < samples && out.within_limits == samples; ++s)
    for (int j = 0; j < n; ++j)
      if (out.states[s].q[j] > m.q_max[j] || out.states[s].q[j] < m.q_min[j]) {
        out.within_limits = s;
        break;
      }
  if (per % 2 == 0) {
    const std::vector<engine::RobotState> coarse = integrate(f, start, n, 2 * h, per / 2, samples);
    for (long s = 0; s < out.within_limits; ++s)
      for (int j = 0; j < n; ++j)
        out.joint_error = std::max(out.joint_error, std::abs(out.states[s].q[j] - coarse[s].q[j]));
  }
  return out;
}

}  // namespace validation
