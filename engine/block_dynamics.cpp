#include "block_dynamics.hpp"

#include "actuation.hpp"

namespace engine {

using namespace lanes;

void blockJointTorques(const Model& m, BlockWorkspace& w) {
  for (int j = 0; j < m.numJoints(); ++j) {
    Lanes tau = w.torque_input[j];
    if (m.servo[j].enabled) tau += jointServoTorque(m, j, w.target[j], w.q[j], w.qd[j]);
    w.tau[j] = tau + limitTorque(m.options, m.q_min[j], m.q_max[j], w.q[j], w.qd[j], w.limit_force[j], w.implicit[j]);
  }
}

Mask blockMissedLimits(const Model& m, BlockWorkspace& w) {
  const double h = m.options.dt;
  Mask missed(false);
  for (int j = 0; j < m.numJoints(); ++j) {
    const Mask off = w.implicit[j] <= 0.0;
    const Lanes next = w.q[j] + h * (w.qd[j] + h * w.qdd[j]);
    const Mask up = off && next > m.q_max[j], down = off && next < m.q_min[j];
    stdx::where(up, w.limit_force[j]) = 1.0;
    stdx::where(down, w.limit_force[j]) = -1.0;
    w.limit_switched[j] = stdx::any_of(up || down);
    missed = missed || up || down;
  }
  return missed;
}

}  // namespace engine
