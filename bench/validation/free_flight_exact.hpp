#pragma once
// The continuous answer of scenario 2 (docs/validation.md): the same
// equations of motion as both engines -- the articulated-body pass, checked
// against the mass matrix and RNEA in tests/test_dynamics.cpp -- with the
// controller's targets continuous in time, integrated by classical RK4 at a
// step far below dt. Where ours and Bullet converge to different limits, it
// says which limit is the problem's.
#include <vector>

#include "engine/robot_state.hpp"
#include "ubot/controller.hpp"

namespace validation {

struct ExactFlight {
  double h = 0;       // RK4 step, s
  double sample = 0;  // states[k] is the state at (k + 1) * sample
  std::vector<engine::RobotState> states;
  // It has no joint limits (the servos' targets are inside them, but a
  // saturated servo can be dragged out): the samples before the first with a
  // joint out of its range, which alone are compared.
  long within_limits = 0;
  // Its own error: the largest joint difference at those samples between RK4
  // at h and at 2 h (rad), an upper bound on the error at h for a 4th-order
  // scheme (the servo envelope's kinks lower the order; this measures it).
  double joint_error = 0;
};

// `free` is the robot as scenario 2 sets it up (no ground, no self-contacts,
// its gravity and root), released from `start`. `sample` is a multiple of h.
ExactFlight exactFreeFlight(const ubot::Robot& free, const ubot::Controller& c, const std::vector<double>& genes,
                            const engine::RobotState& start, double h, double sample, double seconds);

}  // namespace validation
