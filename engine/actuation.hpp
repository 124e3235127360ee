#pragma once
// Joint torques: the servo law of the spec and the joint-limit spring. Written
// once for a double (one robot: tests, the peers) and for SIMD lanes (the
// step's blocks): T is double or lanes::Lanes, and every choice is a
// lanes::select.
#include <algorithm>

#include "lanes.hpp"
#include "model.hpp"

namespace engine {

// PD on the target, clamped by the motor's torque-speed envelope:
//   U(qd) = +ts * clamp(1 - qd/w0, 0, 1),  L(qd) = -ts * clamp(1 + qd/w0, 0, 1).
template <class T>
T servoTorque(const ServoParams& s, const T& target, const T& q, const T& qd) {
  using std::max;
  using std::min;
  const T pd = s.kp * (target - q) - s.kd * qd;
  const T r = qd / s.no_load_speed;  // 0 when w0 is infinite
  const T upper = s.stall_torque * min(max(1.0 - r, T(0.0)), T(1.0));
  const T lower = -s.stall_torque * min(max(1.0 + r, T(0.0)), T(1.0));
  return min(max(pd, lower), upper);  // lower <= 0 <= upper
}

// Joint j's servo driving it toward `target`, clamped to the joint's range
// (a servo is never asked past a limit); 0 for a joint without a servo.
template <class T>
T jointServoTorque(const Model& m, int j, const T& target, const T& q, const T& qd) {
  using std::max;
  using std::min;
  if (!m.servo[j].enabled) return T(0.0);
  return servoTorque(m.servo[j], min(max(target, T(m.q_min[j])), T(m.q_max[j])), q, qd);
}

// Joint limit as a one-sided spring-damper integrated implicitly (backward
// Euler in the joint coordinate): returns the explicit part of the torque and
// sets `implicit` to the h*c + h^2*k that the ABA adds to D (docs/engine.md).
// `force` (+1 upper, -1 lower, 0 none) switches a limit on although the
// prediction with the step's old velocity stayed inside: the step's second
// pass, when the new velocity would carry the joint through the limit. Then
// only the damper acts until the joint is actually beyond.
template <class T>
T limitTorque(const Options& o, double q_min, double q_max, const T& q, const T& qd, const T& force, T& implicit) {
  using std::max;
  const double h = o.dt, k = o.limit_stiffness;
  // Active when the position predicted for the end of the step is beyond the
  // limit, so a fast joint is caught before it crosses (a speculative limit).
  const T over = q + h * qd - q_max, under = q_min - q - h * qd;
  const T t_hi = -k * max(over, T(0.0)) - o.limit_damping * qd;  // above q_max
  const T t_lo = k * max(under, T(0.0)) - o.limit_damping * qd;   // below q_min
  // While beyond, the damper also resists the way back out: the violation
  // then decays at the rate k / c with no release jolt (docs/engine.md).
  const auto hi = over > 0.0 || force > 0.0;
  const auto lo = under > 0.0 || force < 0.0;
  implicit = lanes::select(hi || lo, o.limit_damping * h + k * h * h, T(0.0));
  return lanes::select(hi, t_hi, lanes::select(lo, t_lo, T(0.0)));
}

}  // namespace engine
