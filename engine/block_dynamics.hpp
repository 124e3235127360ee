#pragma once
// The joint torques of a block's step, every lane in lockstep: servo and
// joint-limit laws (actuation.hpp), and the limits a corrective pass must
// switch on. The rest of the dense dynamics is tree.hpp's.
#include "block_workspace.hpp"

namespace engine {

// tau = given torque + servo + joint limit (with its implicit term).
void blockJointTorques(const Model& m, BlockWorkspace& w);

// Limits that were off but that the new velocity would carry the joint
// through by the next position update: switched on (limit_force) for the
// next pass (limit_switched: the joints). Returns the lanes that had one.
lanes::Mask blockMissedLimits(const Model& m, BlockWorkspace& w);

}  // namespace engine
