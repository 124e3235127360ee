#pragma once
// The dense parts of a block's step, every lane in lockstep: kinematics,
// gravity, joint torques, the articulated-body pass and the momentum
// projection (docs/engine.md for the equations; these are the same, per lane).
#include "block_workspace.hpp"

namespace engine {

// Body poses, motion subspaces and spatial inertias in L from root_p,
// root_quat and q; then velocities and velocity products from root_twist, qd.
void blockPositions(const Model& m, BlockWorkspace& w);
void blockVelocities(const Model& m, BlockWorkspace& w);

// f_other = gravity at every body's centre of mass (the base that contacts add to).
void blockGravity(const Model& m, BlockWorkspace& w, std::vector<lanes::V6>& f_other);

// tau = given torque + servo + joint limit (with its implicit term).
void blockJointTorques(const Model& m, BlockWorkspace& w);

// Limits that were off but that the new velocity would carry the joint
// through by the next position update: switched on (limit_force) for the
// next pass. Returns the lanes that had one.
lanes::Mask blockMissedLimits(const Model& m, BlockWorkspace& w);

// ABA with the implicit terms: a, qdd from tau, f_ext, implicit, implicit_body.
void articulatedBodyForward(const Model& m, BlockWorkspace& w);

// Spatial momentum about W's origin, and the total external force about it.
lanes::V6 blockMomentumW(const Model& m, const BlockWorkspace& w);
lanes::V6 blockExternalForceW(const Model& m, const BlockWorkspace& w);

// Moves the root twist so that the robot's momentum is w.momentum.
void blockConserveMomentum(const Model& m, BlockWorkspace& w);

}  // namespace engine
