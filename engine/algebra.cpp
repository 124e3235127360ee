#include "algebra.hpp"

namespace engine::algebra {

template <class T>
void choleskyFactor(const M6<T>& A, M6<T>& L) {
  using std::sqrt;
  for (int j = 0; j < 6; ++j) {
    T d = A(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    L(j, j) = sqrt(d);
    const T inv = 1.0 / L(j, j);
    for (int i = j + 1; i < 6; ++i) {
      T s = A(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s * inv;
    }
  }
}

template <class T>
V6<T> choleskySolve(const M6<T>& L, const V6<T>& b) {
  T y[6];
  for (int i = 0; i < 6; ++i) {
    T s = b.e[i];
    for (int k = 0; k < i; ++k) s -= L(i, k) * y[k];
    y[i] = s / L(i, i);
  }
  V6<T> x;
  for (int i = 5; i >= 0; --i) {
    T s = y[i];
    for (int k = i + 1; k < 6; ++k) s -= L(k, i) * x.e[k];
    x.e[i] = s / L(i, i);
  }
  return x;
}

template <class T>
void luFactor(const M6<T>& A, M6<T>& LU) {
  LU = A;
  for (int k = 0; k < 6; ++k) {
    const T inv = 1.0 / LU(k, k);
    for (int i = k + 1; i < 6; ++i) {
      const T l = LU(i, k) * inv;
      LU(i, k) = l;
      for (int j = k + 1; j < 6; ++j) LU(i, j) -= l * LU(k, j);
    }
  }
}

template <class T>
V6<T> luSolve(const M6<T>& LU, const V6<T>& b) {
  T y[6];
  for (int i = 0; i < 6; ++i) {
    T s = b.e[i];
    for (int k = 0; k < i; ++k) s -= LU(i, k) * y[k];
    y[i] = s;
  }
  V6<T> x;
  for (int i = 5; i >= 0; --i) {
    T s = y[i];
    for (int k = i + 1; k < 6; ++k) s -= LU(i, k) * x.e[k];
    x.e[i] = s / LU(i, i);
  }
  return x;
}

template <class T>
V6<T> solveSpd(const M6<T>& A, const V6<T>& b) {
  M6<T> L;
  choleskyFactor(A, L);
  return choleskySolve(L, b);
}

#define UBOT_ALGEBRA(T)                                   \
  template void choleskyFactor(const M6<T>&, M6<T>&);     \
  template V6<T> choleskySolve(const M6<T>&, const V6<T>&); \
  template void luFactor(const M6<T>&, M6<T>&);           \
  template V6<T> luSolve(const M6<T>&, const V6<T>&);     \
  template V6<T> solveSpd(const M6<T>&, const V6<T>&);
UBOT_ALGEBRA(double)
UBOT_FOR_EACH_LANES(UBOT_ALGEBRA)
#undef UBOT_ALGEBRA

}  // namespace engine::algebra
