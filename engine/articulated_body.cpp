// The articulated-body algorithm (tree.hpp, docs/engine.md), for one robot
// and for a block of lanes.
#include "tree.hpp"

namespace engine {

using namespace algebra;

template <class T>
void articulatedInertias(const Model& m, TreeData<T>& t) {
  const int nb = m.numBodies();
  // Rigid inertias plus the implicit contact terms, and the velocity-product
  // bias v x* I v (kinematics already done).
  for (int i = 0; i < nb; ++i) {
    if (t.has_implicit[i])
      for (int k = 0; k < 36; ++k) t.IA[i].e[k] = t.I[i].e[k] + t.implicit_body[i].e[k];
    else
      t.IA[i] = t.I[i];
    t.bias_v[i] = crossForce(t.v[i], mul(t.I[i], t.v[i]));
  }
  // Leaves to root. Every quantity is in L: a child adds to its parent as it is.
  for (int i = nb - 1; i >= 1; --i) {
    const int j = i - 1, par = m.parent[i];
    const V6<T>& S = t.S[j];
    t.U[i] = mul(t.IA[i], S);
    t.D[i] = dot(S, t.U[i]) + t.implicit[j];
    const T invD = 1.0 / t.D[i];
    t.invD[i] = invD;
    const V6<T>& U = t.U[i];
    V6<T> Ud;  // U / D
    for (int k = 0; k < 6; ++k) Ud.e[k] = U.e[k] * invD;
    M6<T>& Ip = t.IA[par];
    const M6<T>& Ic = t.IA[i];
    // Ia = IA - U U^T / D, added to the parent, and Ia c for its bias.
    V6<T> Iac = zero6<T>();
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        const T ia = Ic(r, c) - U.e[r] * Ud.e[c];
        Ip(r, c) += ia;
        Iac.e[r] += ia * t.c[i].e[c];
      }
    t.Iac[i] = Iac;
  }
  if (!m.options.fixed_base) choleskyFactor(t.IA[0], t.root_factor);
}

template <class T>
void articulatedForces(const Model& m, TreeData<T>& t) {
  const int nb = m.numBodies();
  for (int i = 0; i < nb; ++i) t.pA[i] = t.bias_v[i] - t.f_ext[i];
  // Leaves to root: bias forces.
  for (int i = nb - 1; i >= 1; --i) {
    const int j = i - 1, par = m.parent[i];
    t.u[i] = t.tau[j] - dot(t.S[j], t.pA[i]);
    const T uD = t.u[i] * t.invD[i];
    for (int k = 0; k < 6; ++k) t.pA[par].e[k] += t.pA[i].e[k] + t.Iac[i].e[k] + t.U[i].e[k] * uD;
  }
  // Root: IA_0 a_0 + pA_0 = 0, or held still when fixed.
  if (m.options.fixed_base)
    t.a[0] = zero6<T>();
  else
    t.a[0] = choleskySolve(t.root_factor, zero6<T>() - t.pA[0]);
  // Root to leaves: accelerations.
  for (int i = 1; i < nb; ++i) {
    const int j = i - 1;
    const V6<T> a = t.a[m.parent[i]] + t.c[i];
    t.qdd[j] = (t.u[i] - dot(t.U[i], a)) / t.D[i];
    t.a[i] = a + t.qdd[j] * t.S[j];
  }
}

template <class T>
void articulatedBodyForward(const Model& m, TreeData<T>& t) {
  articulatedInertias(m, t);
  articulatedForces(m, t);
}

template void articulatedInertias(const Model&, TreeData<double>&);
template void articulatedInertias(const Model&, TreeData<lanes::LanesD>&);
template void articulatedInertias(const Model&, TreeData<lanes::LanesF>&);
template void articulatedForces(const Model&, TreeData<double>&);
template void articulatedForces(const Model&, TreeData<lanes::LanesD>&);
template void articulatedForces(const Model&, TreeData<lanes::LanesF>&);
template void articulatedBodyForward(const Model&, TreeData<double>&);
template void articulatedBodyForward(const Model&, TreeData<lanes::LanesD>&);
template void articulatedBodyForward(const Model&, TreeData<lanes::LanesF>&);

}  // namespace engine
