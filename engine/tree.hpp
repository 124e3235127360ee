#pragma once
// The dense dynamics of a floating-base tree (docs/engine.md): kinematics,
// gravity, the articulated-body pass and the momentum, written once for
// T = double (one robot: observers and tests) and T = lanes::Lanes (a block
// of robots: the step). All spatial quantities are in the frame L:
// world-aligned, origin at the root origin.
#include <vector>

#include "algebra.hpp"
#include "apart.hpp"
#include "model.hpp"
#include "robot_state.hpp"

namespace engine {

// The generalized state, in the form the kinematics reads it: root position
// and orientation in W (quaternion w, x, y, z), root twist (w; v_O) in L,
// joint angles and rates.
template <class T>
struct TreeState {
  explicit TreeState(const Model& m) : q(m.numJoints()), qd(m.numJoints()) {}
  algebra::V3<T> root_p;
  T root_quat[4];
  algebra::V6<T> root_twist;
  ApartVector<T> q, qd;
};

// Every intermediate of the dense dynamics, sized once from the model.
template <class T>
struct TreeData : TreeState<T> {
  explicit TreeData(const Model& m);

  algebra::V3<T> origin;  // L's origin in W (the root origin)
  // Per body: pose in L, spatial inertia about L's origin, velocity and the
  // velocity product v x (S qd); the articulated-body pass's inertia, bias,
  // U = IA S, D, u, acceleration; its inputs: the external force (gravity
  // and contacts) and the implicit contact term h C + h^2 K.
  ApartVector<algebra::M3<T>> R;
  ApartVector<algebra::V3<T>> p;
  ApartVector<algebra::M6<T>> I, IA, implicit_body;
  // Per body: 0 when implicit_body is known to be zero in every lane (the
  // ground law clears it for bodies far from the ground), so the passes skip it.
  ApartVector<unsigned char> has_implicit;
  ApartVector<algebra::V6<T>> v, c, pA, U, a, f_ext;
  // Per body: W = IA^T S (the row S^T IA), only when the implicit terms are
  // not symmetric (Options::sliding_friction_implicit); else empty: W is U.
  ApartVector<algebra::V6<T>> W;
  ApartVector<T> D, u;
  // The pass's terms that do not depend on forces, kept for a pass that
  // changes only forces: v x* I v, Ia c, 1 / D, the root's Cholesky factor
  // (its LU factor when the implicit terms are not symmetric).
  ApartVector<algebra::V6<T>> bias_v, Iac;
  ApartVector<T> invD;
  algebra::M6<T> root_factor;
  // Per joint: motion subspace in L; the pass's inputs, the torque and the
  // implicit limit term h c + h^2 k (added to D); its output, the joint
  // acceleration.
  ApartVector<algebra::V6<T>> S;
  ApartVector<T> tau, implicit, qdd;
};

// Body poses (from root_p, root_quat, q), motion subspaces and spatial
// inertias; then velocities and velocity products (from root_twist, qd).
template <class T>
void computePositions(const Model& m, TreeData<T>& t);
template <class T>
void computeVelocities(const Model& m, TreeData<T>& t);

// Gravity at every body's centre of mass, into f (overwritten).
template <class T>
void gravityForces(const Model& m, const TreeData<T>& t, ApartVector<algebra::V6<T>>& f);

// Articulated-body algorithm (Featherstone), O(n), world-frame variant: the
// articulated inertias are summed into the parent with no change of frame.
// From tau, f_ext, implicit and implicit_body: every body's spatial
// acceleration a (the root's a[0]; zero for a fixed base) and qdd. No force
// is applied at the root but through f_ext[0].
template <class T>
void articulatedBodyForward(const Model& m, TreeData<T>& t);
// Its two halves: the inertias (from positions, velocities and the implicit
// terms), and the forces and accelerations (from tau and f_ext). After a
// change of tau or f_ext alone, articulatedForces gives the same bits as
// the whole pass.
template <class T>
void articulatedInertias(const Model& m, TreeData<T>& t);
template <class T>
void articulatedForces(const Model& m, TreeData<T>& t);
// The inertia half again after a corrective pass changed the implicit terms
// of some bodies (body_changed[i]: implicit_body, has_implicit) and some
// joints (joint_changed[j]: implicit[j]), nothing else: only those bodies and
// their ancestors are rebuilt, with the same bits as articulatedInertias.
// rebuild: scratch, one byte per body.
template <class T>
void articulatedInertiasChanged(const Model& m, TreeData<T>& t, const unsigned char* body_changed,
                                const unsigned char* joint_changed, unsigned char* rebuild);

// Spatial momentum about W's origin, and the total external force f_ext
// about it; the L forms are about L's origin (the root origin).
template <class T>
algebra::V6<T> spatialMomentumW(const Model& m, const TreeData<T>& t);
template <class T>
algebra::V6<T> externalForceW(const Model& m, const TreeData<T>& t);
template <class T>
algebra::V6<T> spatialMomentumL(const Model& m, const TreeData<T>& t);
template <class T>
algebra::V6<T> externalForceL(const Model& m, const TreeData<T>& t);

// Moves the root twist so that the robot's momentum about W's origin (L's
// origin for the L form) is `momentum` (the velocities must be computed).
template <class T>
void conserveMomentum(const Model& m, TreeData<T>& t, const algebra::V6<T>& momentum);
template <class T>
void conserveMomentumL(const Model& m, TreeData<T>& t, const algebra::V6<T>& momentum);

// The first mass moment in L, the sum of m_i c_i (W's axes, about the root
// origin), and the centre of mass in L, that over the total mass.
template <class T>
algebra::V3<T> massMomentL(const Model& m, const TreeData<T>& t);
template <class T>
algebra::V3<T> centerOfMassL(const Model& m, const TreeData<T>& t);

// A RobotState as a tree's state, and back.
void setState(TreeState<double>& x, const RobotState& s);
RobotState robotState(const TreeState<double>& x);

}  // namespace engine
