#include "block_dynamics.hpp"

#include "actuation.hpp"

namespace engine {

using namespace lanes;

namespace {

M3 rotationFromQuat(const Lanes q[4]) {
  const Lanes &w = q[0], &x = q[1], &y = q[2], &z = q[3];
  M3 R;
  R(0, 0) = 1.0 - 2.0 * (y * y + z * z);
  R(0, 1) = 2.0 * (x * y - w * z);
  R(0, 2) = 2.0 * (x * z + w * y);
  R(1, 0) = 2.0 * (x * y + w * z);
  R(1, 1) = 1.0 - 2.0 * (x * x + z * z);
  R(1, 2) = 2.0 * (y * z - w * x);
  R(2, 0) = 2.0 * (x * z - w * y);
  R(2, 1) = 2.0 * (y * z + w * x);
  R(2, 2) = 1.0 - 2.0 * (x * x + y * y);
  return R;
}

// Rot(a, q) = 1 + sin q K + (1 - cos q) K^2, K = skew(a), a a constant unit axis.
M3 axisRotation(const Vec3& a, const Lanes& q) {
  const Mat3 K = skew(a), K2 = K * K;
  const Lanes s = stdx::sin(q), vc = 1.0 - stdx::cos(q);
  M3 R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = (i == j ? 1.0 : 0.0) + s * K(i, j) + vc * K2(i, j);
  return R;
}

// The spatial inertia in L of a body with pose (R, p): about L's origin,
// [Ic + m (|c|^2 1 - c c^T), m [c]x; -m [c]x, m 1], c the COM in L.
void spatialInertia(const RigidInertia& in, const M3& R, const V3& p, M6& I) {
  const V3 c = mul(R, in.com) + p;
  M3 Ic;  // R Ic R^T
  M3 RI = mul(R, in.inertia_com);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Ic(i, j) = RI(i, 0) * R(j, 0) + RI(i, 1) * R(j, 1) + RI(i, 2) * R(j, 2);
  const double m = in.mass;
  const Lanes cc = squaredNorm(c);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      I(i, j) = Ic(i, j) + m * ((i == j ? cc : Lanes(0.0)) - c.e[i] * c.e[j]);
      I(3 + i, 3 + j) = Lanes(i == j ? m : 0.0);
    }
  // m [c]x in the top right, its transpose -m [c]x in the bottom left.
  const Lanes mx = m * c.e[0], my = m * c.e[1], mz = m * c.e[2];
  const Lanes zero(0.0);
  const Lanes cx[9] = {zero, -mz, my, mz, zero, -mx, -my, mx, zero};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      I(i, 3 + j) = cx[3 * i + j];
      I(3 + i, j) = cx[3 * j + i];
    }
}

}  // namespace

void blockPositions(const Model& m, BlockWorkspace& w) {
  w.origin = w.root_p;
  w.R[0] = rotationFromQuat(w.root_quat);
  w.p[0] = zero3();
  for (int i = 1; i < m.numBodies(); ++i) {
    const int j = i - 1, par = m.parent[i];
    const Pose& J = m.joint_frame[j];
    const M3 R_pj = mul(w.R[par], J.R);
    w.p[i] = w.p[par] + mul(w.R[par], J.p);
    w.R[i] = mul(R_pj, axisRotation(m.joint_axis[j], w.q[j]));
    // Revolute axis a through p_i: S = (a; p_i x a).
    const V3 axis = mul(R_pj, m.joint_axis[j]);
    w.S[j] = spatial(axis, cross(w.p[i], axis));
  }
  for (int i = 0; i < m.numBodies(); ++i) spatialInertia(m.inertia[i], w.R[i], w.p[i], w.I[i]);
}

void blockVelocities(const Model& m, BlockWorkspace& w) {
  w.v[0] = w.root_twist;
  w.c[0] = zero6();
  for (int i = 1; i < m.numBodies(); ++i) {
    const V6 vj = w.qd[i - 1] * w.S[i - 1];
    w.v[i] = w.v[m.parent[i]] + vj;
    w.c[i] = crossMotion(w.v[i], vj);
  }
}

void blockGravity(const Model& m, BlockWorkspace& w, std::vector<V6>& f_other) {
  for (int i = 0; i < m.numBodies(); ++i) {
    const V3 com = mul(w.R[i], m.inertia[i].com) + w.p[i];
    f_other[i] = pointForce(com, broadcast(m.inertia[i].mass * m.options.gravity));
  }
}

void blockJointTorques(const Model& m, BlockWorkspace& w) {
  for (int j = 0; j < m.numJoints(); ++j) {
    Lanes tau = w.torque_input[j];
    if (m.servo[j].enabled) {
      const Lanes target = stdx::min(stdx::max(w.target[j], Lanes(m.q_min[j])), Lanes(m.q_max[j]));
      tau += servoTorque(m.servo[j], target, w.q[j], w.qd[j]);
    }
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
    missed = missed || up || down;
  }
  return missed;
}

void articulatedBodyForward(const Model& m, BlockWorkspace& w) {
  const int nb = m.numBodies();
  for (int i = 0; i < nb; ++i) {
    for (int k = 0; k < 36; ++k) w.IA[i].e[k] = w.I[i].e[k] + w.implicit_body[i].e[k];
    w.pA[i] = crossForce(w.v[i], mul(w.I[i], w.v[i])) - w.f_ext[i];
  }
  // Leaves to root. Every quantity is in L: a child adds to its parent as it is.
  for (int i = nb - 1; i >= 1; --i) {
    const int j = i - 1, par = m.parent[i];
    const V6& S = w.S[j];
    w.U[i] = mul(w.IA[i], S);
    w.D[i] = dot(S, w.U[i]) + w.implicit[j];
    w.u[i] = w.tau[j] - dot(S, w.pA[i]);
    const Lanes invD = 1.0 / w.D[i];
    const V6& U = w.U[i];
    V6 Ud;  // U / D
    for (int k = 0; k < 6; ++k) Ud.e[k] = U.e[k] * invD;
    M6& Ip = w.IA[par];
    const M6& Ic = w.IA[i];
    // Ia = IA - U U^T / D, added to the parent, and Ia c to its bias.
    V6 Iac = zero6();
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        const Lanes ia = Ic(r, c) - U.e[r] * Ud.e[c];
        Ip(r, c) += ia;
        Iac.e[r] += ia * w.c[i].e[c];
      }
    const Lanes uD = w.u[i] * invD;
    for (int k = 0; k < 6; ++k) w.pA[par].e[k] += w.pA[i].e[k] + Iac.e[k] + U.e[k] * uD;
  }
  if (m.options.fixed_base)
    w.a[0] = zero6();
  else
    w.a[0] = solveSpd(w.IA[0], zero6() - w.pA[0]);  // no force is applied at the root
  for (int i = 1; i < nb; ++i) {
    const int j = i - 1;
    const V6 a = w.a[m.parent[i]] + w.c[i];
    w.qdd[j] = (w.u[i] - dot(w.U[i], a)) / w.D[i];
    w.a[i] = a + w.qdd[j] * w.S[j];
  }
}

V6 blockMomentumW(const Model& m, const BlockWorkspace& w) {
  V6 h = zero6();
  for (int i = 0; i < m.numBodies(); ++i) h += mul(w.I[i], w.v[i]);
  const V3 n = ang(h) + cross(w.origin, lin(h));  // n_W = n_L + origin x f
  return spatial(n, lin(h));
}

V6 blockExternalForceW(const Model& m, const BlockWorkspace& w) {
  V6 f = zero6();
  for (int i = 0; i < m.numBodies(); ++i) f += w.f_ext[i];
  return spatial(ang(f) + cross(w.origin, lin(f)), lin(f));
}

void blockConserveMomentum(const Model& m, BlockWorkspace& w) {
  M6 inertia;
  setZero(inertia);
  V6 have = zero6();
  for (int i = 0; i < m.numBodies(); ++i) {
    inertia += w.I[i];
    have += mul(w.I[i], w.v[i]);
  }
  // The momentum wanted, about L's origin.
  const V6 want = spatial(ang(w.momentum) - cross(w.origin, lin(w.momentum)), lin(w.momentum));
  w.root_twist += solveSpd(inertia, want - have);
}

}  // namespace engine
