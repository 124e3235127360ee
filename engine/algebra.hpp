#pragma once
// Small fixed-size vectors and matrices of T and the spatial algebra on them,
// written once for T = double (one robot) and T = lanes::Lanes (a block of
// robots in lockstep). Notation (docs/engine.md): a motion vector is
// (angular; linear) = (w; v_O), a force vector (moment; force) = (n_O; f),
// both about the origin O of the frame they are expressed in. Constants of
// the model (Vec3, Mat3) enter as Eigen values.
#include <cmath>
#include <type_traits>

#include "lanes.hpp"
#include "spatial.hpp"

namespace engine::algebra {

using lanes::select;

template <class T>
struct V3 {
  T e[3];
};
template <class T>
struct M3 {  // row-major
  T e[9];
  const T& operator()(int r, int c) const { return e[3 * r + c]; }
  T& operator()(int r, int c) { return e[3 * r + c]; }
};
template <class T>
struct V6 {  // (angular; linear) or (moment; force)
  T e[6];
};
template <class T>
struct M6 {  // row-major
  T e[36];
  const T& operator()(int r, int c) const { return e[6 * r + c]; }
  T& operator()(int r, int c) { return e[6 * r + c]; }
};

// A scalar factor of T that takes a double too (it is not deduced from it).
template <class T>
using Scalar = std::type_identity_t<T>;

template <class T>
inline V3<T> broadcast(const Vec3& a) {
  return {{T(a.x()), T(a.y()), T(a.z())}};
}
template <class T>
inline V3<T> zero3() {
  return {{T(0.0), T(0.0), T(0.0)}};
}
template <class T>
inline V6<T> zero6() {
  V6<T> r;
  for (T& x : r.e) x = 0.0;
  return r;
}
template <class T>
inline void setZero(M6<T>& a) {
  for (T& x : a.e) x = 0.0;
}

template <class T>
inline V3<T> operator+(const V3<T>& a, const V3<T>& b) {
  return {{a.e[0] + b.e[0], a.e[1] + b.e[1], a.e[2] + b.e[2]}};
}
template <class T>
inline V3<T> operator-(const V3<T>& a, const V3<T>& b) {
  return {{a.e[0] - b.e[0], a.e[1] - b.e[1], a.e[2] - b.e[2]}};
}
template <class T>
inline V3<T> operator*(const Scalar<T>& s, const V3<T>& a) {
  return {{s * a.e[0], s * a.e[1], s * a.e[2]}};
}
template <class T>
inline T dot(const V3<T>& a, const V3<T>& b) {
  return a.e[0] * b.e[0] + a.e[1] * b.e[1] + a.e[2] * b.e[2];
}
template <class T>
inline T dot(const Vec3& a, const V3<T>& b) {
  return a.x() * b.e[0] + a.y() * b.e[1] + a.z() * b.e[2];
}
template <class T>
inline T squaredNorm(const V3<T>& a) {
  return dot(a, a);
}
template <class T>
inline V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {{a.e[1] * b.e[2] - a.e[2] * b.e[1], a.e[2] * b.e[0] - a.e[0] * b.e[2], a.e[0] * b.e[1] - a.e[1] * b.e[0]}};
}
template <class T, class M>
inline V3<T> select(const M& m, const V3<T>& a, const V3<T>& b) {
  return {{select(m, a.e[0], b.e[0]), select(m, a.e[1], b.e[1]), select(m, a.e[2], b.e[2])}};
}

// R a, R^T a, R c with c constant, R B, R C with C constant.
template <class T>
inline V3<T> mul(const M3<T>& R, const V3<T>& a) {
  V3<T> r;
  for (int i = 0; i < 3; ++i) r.e[i] = R(i, 0) * a.e[0] + R(i, 1) * a.e[1] + R(i, 2) * a.e[2];
  return r;
}
template <class T>
inline V3<T> mulTransposed(const M3<T>& R, const V3<T>& a) {
  V3<T> r;
  for (int i = 0; i < 3; ++i) r.e[i] = R(0, i) * a.e[0] + R(1, i) * a.e[1] + R(2, i) * a.e[2];
  return r;
}
template <class T>
inline V3<T> mul(const M3<T>& R, const Vec3& a) {
  V3<T> r;
  for (int i = 0; i < 3; ++i) r.e[i] = R(i, 0) * a.x() + R(i, 1) * a.y() + R(i, 2) * a.z();
  return r;
}
template <class T>
inline M3<T> mul(const M3<T>& A, const M3<T>& B) {
  M3<T> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = A(i, 0) * B(0, j) + A(i, 1) * B(1, j) + A(i, 2) * B(2, j);
  return r;
}
template <class T>
inline M3<T> mul(const M3<T>& A, const Mat3& B) {
  M3<T> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = A(i, 0) * B(0, j) + A(i, 1) * B(1, j) + A(i, 2) * B(2, j);
  return r;
}

template <class T>
inline V3<T> ang(const V6<T>& s) {
  return {{s.e[0], s.e[1], s.e[2]}};
}
template <class T>
inline V3<T> lin(const V6<T>& s) {
  return {{s.e[3], s.e[4], s.e[5]}};
}
template <class T>
inline V6<T> spatial(const V3<T>& a, const V3<T>& l) {
  return {{a.e[0], a.e[1], a.e[2], l.e[0], l.e[1], l.e[2]}};
}
template <class T>
inline V6<T> operator+(const V6<T>& a, const V6<T>& b) {
  V6<T> r;
  for (int i = 0; i < 6; ++i) r.e[i] = a.e[i] + b.e[i];
  return r;
}
template <class T>
inline V6<T> operator-(const V6<T>& a, const V6<T>& b) {
  V6<T> r;
  for (int i = 0; i < 6; ++i) r.e[i] = a.e[i] - b.e[i];
  return r;
}
template <class T>
inline V6<T> operator*(const Scalar<T>& s, const V6<T>& a) {
  V6<T> r;
  for (int i = 0; i < 6; ++i) r.e[i] = s * a.e[i];
  return r;
}
template <class T>
inline V6<T>& operator+=(V6<T>& a, const V6<T>& b) {
  for (int i = 0; i < 6; ++i) a.e[i] += b.e[i];
  return a;
}
template <class T>
inline V6<T>& operator-=(V6<T>& a, const V6<T>& b) {
  for (int i = 0; i < 6; ++i) a.e[i] -= b.e[i];
  return a;
}
template <class T>
inline T dot(const V6<T>& a, const V6<T>& b) {
  T s = a.e[0] * b.e[0];
  for (int i = 1; i < 6; ++i) s += a.e[i] * b.e[i];
  return s;
}
template <class T>
inline V6<T> mul(const M6<T>& A, const V6<T>& x) {
  V6<T> r;
  for (int i = 0; i < 6; ++i) {
    T s = A(i, 0) * x.e[0];
    for (int j = 1; j < 6; ++j) s += A(i, j) * x.e[j];
    r.e[i] = s;
  }
  return r;
}
template <class T>
inline V6<T> mulTransposed(const M6<T>& A, const V6<T>& x) {
  V6<T> r;
  for (int j = 0; j < 6; ++j) {
    T s = A(0, j) * x.e[0];
    for (int i = 1; i < 6; ++i) s += A(i, j) * x.e[i];
    r.e[j] = s;
  }
  return r;
}
template <class T>
inline M6<T>& operator+=(M6<T>& A, const M6<T>& B) {
  for (int i = 0; i < 36; ++i) A.e[i] += B.e[i];
  return A;
}

// Motion cross motion v x m, motion cross force v x* f (Featherstone's x, x*).
template <class T>
inline V6<T> crossMotion(const V6<T>& v, const V6<T>& m) {
  const V3<T> w = ang(v), vo = lin(v);
  return spatial(cross(w, ang(m)), cross(w, lin(m)) + cross(vo, ang(m)));
}
template <class T>
inline V6<T> crossForce(const V6<T>& v, const V6<T>& f) {
  const V3<T> w = ang(v), vo = lin(v);
  return spatial(cross(w, ang(f)) + cross(vo, lin(f)), cross(w, lin(f)));
}
// The spatial force of a point force F at x; the velocity of the body point x.
template <class T>
inline V6<T> pointForce(const V3<T>& x, const V3<T>& F) {
  return spatial(cross(x, F), F);
}
template <class T>
inline V3<T> pointVelocity(const V6<T>& v, const V3<T>& x) {
  return lin(v) + cross(ang(v), x);
}

// Solves A x = b for a symmetric positive definite A (Cholesky, no pivoting:
// the same operations in every lane). Defined for double and Lanes.
template <class T>
V6<T> solveSpd(const M6<T>& A, const V6<T>& b);
// Its two halves, for several right-hand sides of one A: A = L L^T (L's
// lower triangle, in an M6), then the two substitutions. The same bits as
// solveSpd.
template <class T>
void choleskyFactor(const M6<T>& A, M6<T>& L);
template <class T>
V6<T> choleskySolve(const M6<T>& L, const V6<T>& b);
// The same for a general A whose symmetric part is positive definite (then
// every leading minor is nonzero, so no pivoting is needed): A = L U with L
// unit lower triangular, both in one M6, then the two substitutions.
template <class T>
void luFactor(const M6<T>& A, M6<T>& LU);
template <class T>
V6<T> luSolve(const M6<T>& LU, const V6<T>& b);

// As Eigen values (one robot).
inline Vec3 toEigen(const V3<double>& a) { return Vec3(a.e[0], a.e[1], a.e[2]); }
inline Mat3 toEigen(const M3<double>& a) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = a(i, j);
  return r;
}
inline Vec6 toEigen(const V6<double>& a) {
  Vec6 r;
  for (int i = 0; i < 6; ++i) r[i] = a.e[i];
  return r;
}
inline Mat6 toEigen(const M6<double>& a) {
  Mat6 r;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) r(i, j) = a(i, j);
  return r;
}

}  // namespace engine::algebra

namespace engine::lanes {

// The algebra on this build's Lanes, by the names the block code uses.
using algebra::ang;
using algebra::cross;
using algebra::crossForce;
using algebra::crossMotion;
using algebra::dot;
using algebra::lin;
using algebra::mul;
using algebra::mulTransposed;
using algebra::pointForce;
using algebra::pointVelocity;
using algebra::setZero;
using algebra::solveSpd;
using algebra::spatial;
using algebra::squaredNorm;
inline namespace UBOT_LANES_NS {
using V3 = algebra::V3<Lanes>;
using M3 = algebra::M3<Lanes>;
using V6 = algebra::V6<Lanes>;
using M6 = algebra::M6<Lanes>;

inline V3 broadcast(const Vec3& a) { return algebra::broadcast<Lanes>(a); }
inline V3 zero3() { return algebra::zero3<Lanes>(); }
inline V6 zero6() { return algebra::zero6<Lanes>(); }

// Lane l of a packed value, as Eigen.
inline Vec3 lane(const V3& a, int l) { return Vec3(a.e[0][l], a.e[1][l], a.e[2][l]); }
inline Mat3 lane(const M3& a, int l) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = a(i, j)[l];
  return r;
}
inline Vec6 lane(const V6& a, int l) {
  Vec6 r;
  for (int i = 0; i < 6; ++i) r[i] = a.e[i][l];
  return r;
}
}  // namespace UBOT_LANES_NS

}  // namespace engine::lanes
