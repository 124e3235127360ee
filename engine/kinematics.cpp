// Kinematics, gravity and momentum of the tree (tree.hpp), for one robot and
// for a block of lanes.
#include <cmath>

#include "tree.hpp"

namespace engine {

using namespace algebra;

template <class T>
TreeData<T>::TreeData(const Model& m)
    : TreeState<T>(m), R(m.numBodies()), p(m.numBodies()), I(m.numBodies()), IA(m.numBodies()),
      implicit_body(m.numBodies()), has_implicit(m.numBodies(), 1), v(m.numBodies()), c(m.numBodies()), pA(m.numBodies()), U(m.numBodies()),
      a(m.numBodies()), f_ext(m.numBodies()), W(m.options.sliding_friction_implicit ? m.numBodies() : 0), D(m.numBodies()), u(m.numBodies()), bias_v(m.numBodies()),
      Iac(m.numBodies()), invD(m.numBodies()), S(m.numJoints()),
      tau(m.numJoints()), implicit(m.numJoints()), qdd(m.numJoints()) {}

namespace {

template <class T>
M3<T> rotationFromQuat(const T q[4]) {
  const T &w = q[0], &x = q[1], &y = q[2], &z = q[3];
  M3<T> R;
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
template <class T>
M3<T> axisRotation(const Vec3& a, const T& q) {
  using std::cos;
  using std::sin;
  const Mat3 K = skew(a), K2 = K * K;
  const T s = sin(q), vc = 1.0 - cos(q);
  M3<T> R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = (i == j ? 1.0 : 0.0) + s * K(i, j) + vc * K2(i, j);
  return R;
}

// The spatial inertia in L of a body with pose (R, p): about L's origin,
// [Ic + m (|c|^2 1 - c c^T), m [c]x; -m [c]x, m 1], c the COM in L.
template <class T>
void spatialInertia(const RigidInertia& in, const M3<T>& R, const V3<T>& p, M6<T>& I) {
  const V3<T> c = mul(R, in.com) + p;
  M3<T> Ic;  // R Ic R^T
  M3<T> RI = mul(R, in.inertia_com);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Ic(i, j) = RI(i, 0) * R(j, 0) + RI(i, 1) * R(j, 1) + RI(i, 2) * R(j, 2);
  const double m = in.mass;
  const T cc = squaredNorm(c);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      I(i, j) = Ic(i, j) + m * ((i == j ? cc : T(0.0)) - c.e[i] * c.e[j]);
      I(3 + i, 3 + j) = T(i == j ? m : 0.0);
    }
  // m [c]x in the top right, its transpose -m [c]x in the bottom left.
  const T mx = m * c.e[0], my = m * c.e[1], mz = m * c.e[2];
  const T zero(0.0);
  const T cx[9] = {zero, -mz, my, mz, zero, -mx, -my, mx, zero};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      I(i, 3 + j) = cx[3 * i + j];
      I(3 + i, j) = cx[3 * j + i];
    }
}

}  // namespace

template <class T>
void computePositions(const Model& m, TreeData<T>& t) {
  t.origin = t.root_p;
  t.R[0] = rotationFromQuat(t.root_quat);
  t.p[0] = zero3<T>();
  for (int i = 1; i < m.numBodies(); ++i) {
    const int j = i - 1, par = m.parent[i];
    const Pose& J = m.joint_frame[j];
    const M3<T> R_pj = mul(t.R[par], J.R);
    t.p[i] = t.p[par] + mul(t.R[par], J.p);
    t.R[i] = mul(R_pj, axisRotation(m.joint_axis[j], t.q[j]));
    // Revolute axis a through p_i: S = (a; p_i x a).
    const V3<T> axis = mul(R_pj, m.joint_axis[j]);
    t.S[j] = spatial(axis, cross(t.p[i], axis));
  }
  for (int i = 0; i < m.numBodies(); ++i) spatialInertia(m.inertia[i], t.R[i], t.p[i], t.I[i]);
}

template <class T>
void computeVelocities(const Model& m, TreeData<T>& t) {
  t.v[0] = t.root_twist;
  t.c[0] = zero6<T>();
  for (int i = 1; i < m.numBodies(); ++i) {
    const V6<T> vj = t.qd[i - 1] * t.S[i - 1];
    t.v[i] = t.v[m.parent[i]] + vj;
    t.c[i] = crossMotion(t.v[i], vj);
  }
}

template <class T>
void gravityForces(const Model& m, const TreeData<T>& t, ApartVector<V6<T>>& f) {
  for (int i = 0; i < m.numBodies(); ++i) {
    const V3<T> com = mul(t.R[i], m.inertia[i].com) + t.p[i];
    f[i] = pointForce(com, broadcast<T>(m.inertia[i].mass * m.options.gravity));
  }
}

template <class T>
V6<T> spatialMomentumL(const Model& m, const TreeData<T>& t) {
  V6<T> h = zero6<T>();
  for (int i = 0; i < m.numBodies(); ++i) h += mul(t.I[i], t.v[i]);
  return h;
}

template <class T>
V6<T> spatialMomentumW(const Model& m, const TreeData<T>& t) {
  const V6<T> h = spatialMomentumL(m, t);
  const V3<T> n = ang(h) + cross(t.origin, lin(h));  // n_W = n_L + origin x f
  return spatial(n, lin(h));
}

template <class T>
V3<T> massMomentL(const Model& m, const TreeData<T>& t) {
  V3<T> sum = zero3<T>();
  for (int i = 0; i < m.numBodies(); ++i) sum = sum + m.inertia[i].mass * (mul(t.R[i], m.inertia[i].com) + t.p[i]);
  return sum;
}

template <class T>
V3<T> centerOfMassL(const Model& m, const TreeData<T>& t) {
  return (1.0 / m.total_mass) * massMomentL(m, t);
}

template <class T>
V6<T> externalForceL(const Model& m, const TreeData<T>& t) {
  V6<T> f = zero6<T>();
  for (int i = 0; i < m.numBodies(); ++i) f += t.f_ext[i];
  return f;
}

template <class T>
V6<T> externalForceW(const Model& m, const TreeData<T>& t) {
  const V6<T> f = externalForceL(m, t);
  return spatial(ang(f) + cross(t.origin, lin(f)), lin(f));
}

template <class T>
void conserveMomentumL(const Model& m, TreeData<T>& t, const V6<T>& want) {
  M6<T> inertia;
  setZero(inertia);
  V6<T> have = zero6<T>();
  for (int i = 0; i < m.numBodies(); ++i) {
    inertia += t.I[i];
    have += mul(t.I[i], t.v[i]);
  }
  t.root_twist += solveSpd(inertia, want - have);
}

template <class T>
void conserveMomentum(const Model& m, TreeData<T>& t, const V6<T>& momentum) {
  // The momentum wanted, about L's origin.
  conserveMomentumL(m, t, spatial(ang(momentum) - cross(t.origin, lin(momentum)), lin(momentum)));
}

void setState(TreeState<double>& x, const RobotState& s) {
  for (int k = 0; k < 3; ++k) {
    x.root_p.e[k] = s.p[k];
    x.root_twist.e[k] = s.w[k];
    x.root_twist.e[3 + k] = s.v[k];
  }
  x.root_quat[0] = s.quat.w();
  x.root_quat[1] = s.quat.x();
  x.root_quat[2] = s.quat.y();
  x.root_quat[3] = s.quat.z();
  x.q.assign(s.q.begin(), s.q.end());
  x.qd.assign(s.qd.begin(), s.qd.end());
}

RobotState robotState(const TreeState<double>& x) {
  RobotState s;
  s.p = toEigen(x.root_p);
  s.quat = Quat(x.root_quat[0], x.root_quat[1], x.root_quat[2], x.root_quat[3]);
  s.w = toEigen(ang(x.root_twist));
  s.v = toEigen(lin(x.root_twist));
  s.q.assign(x.q.begin(), x.q.end());
  s.qd.assign(x.qd.begin(), x.qd.end());
  return s;
}

#define UBOT_TREE_KINEMATICS(T)                                                                   \
  template struct TreeData<T>;                                                                    \
  template void computePositions(const Model&, TreeData<T>&);                                     \
  template void computeVelocities(const Model&, TreeData<T>&);                                    \
  template void gravityForces(const Model&, const TreeData<T>&, ApartVector<V6<T>>&);    \
  template V6<T> spatialMomentumW(const Model&, const TreeData<T>&);                     \
  template V6<T> spatialMomentumL(const Model&, const TreeData<T>&);                     \
  template V6<T> externalForceL(const Model&, const TreeData<T>&);                       \
  template void conserveMomentumL(const Model&, TreeData<T>&, const V6<T>&);            \
  template V6<T> externalForceW(const Model&, const TreeData<T>&);                       \
  template V3<T> massMomentL(const Model&, const TreeData<T>&);                          \
  template V3<T> centerOfMassL(const Model&, const TreeData<T>&);                        \
  template void conserveMomentum(const Model&, TreeData<T>&, const V6<T>&);
UBOT_TREE_KINEMATICS(double)
UBOT_FOR_EACH_LANES(UBOT_TREE_KINEMATICS)
#undef UBOT_TREE_KINEMATICS

}  // namespace engine
