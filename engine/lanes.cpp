#include "lanes.hpp"

namespace engine::lanes {

V6 solveSpd(const M6& A, const V6& b) {
  // A = L L^T, then forward and back substitution.
  Lanes L[6][6];
  for (int j = 0; j < 6; ++j) {
    Lanes d = A(j, j);
    for (int k = 0; k < j; ++k) d -= L[j][k] * L[j][k];
    L[j][j] = stdx::sqrt(d);
    const Lanes inv = 1.0 / L[j][j];
    for (int i = j + 1; i < 6; ++i) {
      Lanes s = A(i, j);
      for (int k = 0; k < j; ++k) s -= L[i][k] * L[j][k];
      L[i][j] = s * inv;
    }
  }
  Lanes y[6];
  for (int i = 0; i < 6; ++i) {
    Lanes s = b.e[i];
    for (int k = 0; k < i; ++k) s -= L[i][k] * y[k];
    y[i] = s / L[i][i];
  }
  V6 x;
  for (int i = 5; i >= 0; --i) {
    Lanes s = y[i];
    for (int k = i + 1; k < 6; ++k) s -= L[k][i] * x.e[k];
    x.e[i] = s / L[i][i];
  }
  return x;
}

}  // namespace engine::lanes
