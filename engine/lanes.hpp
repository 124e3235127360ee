#pragma once
// The SIMD lane type of the batched step and the little spatial algebra it
// needs: one element of a Lanes value is one robot of a block, so every
// operation below advances kLaneWidth robots at once, in lockstep, with no
// branch that depends on a lane's data (docs/performance.md, "Lanes").
// GCC's std::experimental::simd: the width follows the target (-march), the
// code does not.
#include <experimental/simd>

#include "spatial.hpp"

namespace engine::lanes {

namespace stdx = std::experimental;

// Robots per block: UBOT_LANES if set (CMake -DUBOT_LANES=N), else one
// native register of doubles but at least 4 (two SSE registers without
// -march; 4 with AVX2, 8 with AVX-512).
#if defined(UBOT_LANES) && UBOT_LANES > 0
inline constexpr int kLaneWidth = UBOT_LANES;
#else
inline constexpr int kLaneWidth =
    static_cast<int>(stdx::native_simd<double>::size()) < 4 ? 4 : static_cast<int>(stdx::native_simd<double>::size());
#endif
using Lanes = stdx::fixed_size_simd<double, kLaneWidth>;
using Mask = Lanes::mask_type;

inline Lanes select(const Mask& m, const Lanes& a, const Lanes& b) {
  Lanes r = b;
  stdx::where(m, r) = a;
  return r;
}
inline Lanes onlyWhere(const Mask& m, const Lanes& a) { return select(m, a, Lanes(0.0)); }
inline Lanes maskToLanes(const Mask& m) { return onlyWhere(m, Lanes(1.0)); }

struct V3 {
  Lanes e[3];
};
struct M3 {  // row-major
  Lanes e[9];
  const Lanes& operator()(int r, int c) const { return e[3 * r + c]; }
  Lanes& operator()(int r, int c) { return e[3 * r + c]; }
};
struct V6 {  // (angular; linear) or (moment; force), as in spatial.hpp
  Lanes e[6];
};
struct M6 {  // row-major
  Lanes e[36];
  const Lanes& operator()(int r, int c) const { return e[6 * r + c]; }
  Lanes& operator()(int r, int c) { return e[6 * r + c]; }
};

inline V3 broadcast(const Vec3& a) { return {{Lanes(a.x()), Lanes(a.y()), Lanes(a.z())}}; }
inline V3 zero3() { return {{Lanes(0.0), Lanes(0.0), Lanes(0.0)}}; }
inline V6 zero6() {
  V6 r;
  for (Lanes& x : r.e) x = 0.0;
  return r;
}
inline void setZero(M6& a) {
  for (Lanes& x : a.e) x = 0.0;
}

inline V3 operator+(const V3& a, const V3& b) { return {{a.e[0] + b.e[0], a.e[1] + b.e[1], a.e[2] + b.e[2]}}; }
inline V3 operator-(const V3& a, const V3& b) { return {{a.e[0] - b.e[0], a.e[1] - b.e[1], a.e[2] - b.e[2]}}; }
inline V3 operator*(const Lanes& s, const V3& a) { return {{s * a.e[0], s * a.e[1], s * a.e[2]}}; }
inline Lanes dot(const V3& a, const V3& b) { return a.e[0] * b.e[0] + a.e[1] * b.e[1] + a.e[2] * b.e[2]; }
inline Lanes dot(const Vec3& a, const V3& b) { return a.x() * b.e[0] + a.y() * b.e[1] + a.z() * b.e[2]; }
inline Lanes squaredNorm(const V3& a) { return dot(a, a); }
inline V3 cross(const V3& a, const V3& b) {
  return {{a.e[1] * b.e[2] - a.e[2] * b.e[1], a.e[2] * b.e[0] - a.e[0] * b.e[2], a.e[0] * b.e[1] - a.e[1] * b.e[0]}};
}
inline V3 select(const Mask& m, const V3& a, const V3& b) {
  return {{select(m, a.e[0], b.e[0]), select(m, a.e[1], b.e[1]), select(m, a.e[2], b.e[2])}};
}

// R a, R^T a, R B, R C with C constant, R c with c constant.
inline V3 mul(const M3& R, const V3& a) {
  V3 r;
  for (int i = 0; i < 3; ++i) r.e[i] = R(i, 0) * a.e[0] + R(i, 1) * a.e[1] + R(i, 2) * a.e[2];
  return r;
}
inline V3 mulTransposed(const M3& R, const V3& a) {
  V3 r;
  for (int i = 0; i < 3; ++i) r.e[i] = R(0, i) * a.e[0] + R(1, i) * a.e[1] + R(2, i) * a.e[2];
  return r;
}
inline V3 mul(const M3& R, const Vec3& a) {
  V3 r;
  for (int i = 0; i < 3; ++i) r.e[i] = R(i, 0) * a.x() + R(i, 1) * a.y() + R(i, 2) * a.z();
  return r;
}
inline M3 mul(const M3& A, const M3& B) {
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = A(i, 0) * B(0, j) + A(i, 1) * B(1, j) + A(i, 2) * B(2, j);
  return r;
}
inline M3 mul(const M3& A, const Mat3& B) {
  M3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = A(i, 0) * B(0, j) + A(i, 1) * B(1, j) + A(i, 2) * B(2, j);
  return r;
}

inline V3 ang(const V6& s) { return {{s.e[0], s.e[1], s.e[2]}}; }
inline V3 lin(const V6& s) { return {{s.e[3], s.e[4], s.e[5]}}; }
inline V6 spatial(const V3& a, const V3& l) { return {{a.e[0], a.e[1], a.e[2], l.e[0], l.e[1], l.e[2]}}; }
inline V6 operator+(const V6& a, const V6& b) {
  V6 r;
  for (int i = 0; i < 6; ++i) r.e[i] = a.e[i] + b.e[i];
  return r;
}
inline V6 operator-(const V6& a, const V6& b) {
  V6 r;
  for (int i = 0; i < 6; ++i) r.e[i] = a.e[i] - b.e[i];
  return r;
}
inline V6 operator*(const Lanes& s, const V6& a) {
  V6 r;
  for (int i = 0; i < 6; ++i) r.e[i] = s * a.e[i];
  return r;
}
inline V6& operator+=(V6& a, const V6& b) {
  for (int i = 0; i < 6; ++i) a.e[i] += b.e[i];
  return a;
}
inline V6& operator-=(V6& a, const V6& b) {
  for (int i = 0; i < 6; ++i) a.e[i] -= b.e[i];
  return a;
}
inline Lanes dot(const V6& a, const V6& b) {
  Lanes s = a.e[0] * b.e[0];
  for (int i = 1; i < 6; ++i) s += a.e[i] * b.e[i];
  return s;
}
inline V6 mul(const M6& A, const V6& x) {
  V6 r;
  for (int i = 0; i < 6; ++i) {
    Lanes s = A(i, 0) * x.e[0];
    for (int j = 1; j < 6; ++j) s += A(i, j) * x.e[j];
    r.e[i] = s;
  }
  return r;
}
inline M6& operator+=(M6& A, const M6& B) {
  for (int i = 0; i < 36; ++i) A.e[i] += B.e[i];
  return A;
}

inline V6 crossMotion(const V6& v, const V6& m) {
  const V3 w = ang(v), vo = lin(v);
  return spatial(cross(w, ang(m)), cross(w, lin(m)) + cross(vo, ang(m)));
}
inline V6 crossForce(const V6& v, const V6& f) {
  const V3 w = ang(v), vo = lin(v);
  return spatial(cross(w, ang(f)) + cross(vo, lin(f)), cross(w, lin(f)));
}
inline V6 pointForce(const V3& x, const V3& F) { return spatial(cross(x, F), F); }
inline V3 pointVelocity(const V6& v, const V3& x) { return lin(v) + cross(ang(v), x); }

// Solves A x = b for a symmetric positive definite A (Cholesky, no pivoting:
// the same operations in every lane).
V6 solveSpd(const M6& A, const V6& b);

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

}  // namespace engine::lanes
