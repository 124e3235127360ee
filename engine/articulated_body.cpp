// The articulated-body algorithm (tree.hpp, docs/engine.md), for one robot
// and for a block of lanes.
#include "tree.hpp"

namespace engine {

using namespace algebra;

namespace {

// kGeneral: sliding friction tied to the implicit normal force makes the
// implicit terms, so IA, not symmetric; then the row S^T IA is not U^T and
// the root's solve is an LU one. Otherwise W is U (a separate instance, so
// the symmetric pass keeps its code and bits).
template <bool kGeneral, class T>
void inertias(const Model& m, TreeData<T>& t) {
  const int nb = m.numBodies();
  // Sized with the tree data when the model has the law; once here if it was
  // switched on after.
  if constexpr (kGeneral)
    if (static_cast<int>(t.W.size()) != nb) t.W.resize(nb);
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
    if constexpr (kGeneral) t.W[i] = mulTransposed(t.IA[i], S);
    t.D[i] = dot(S, t.U[i]) + t.implicit[j];
    const T invD = 1.0 / t.D[i];
    t.invD[i] = invD;
    const V6<T>& U = t.U[i];
    const V6<T>& W = kGeneral ? t.W[i] : U;
    V6<T> Wd;  // W / D
    for (int k = 0; k < 6; ++k) Wd.e[k] = W.e[k] * invD;
    M6<T>& Ip = t.IA[par];
    const M6<T>& Ic = t.IA[i];
    // Ia = IA - U W^T / D, added to the parent, and Ia c for its bias.
    V6<T> Iac = zero6<T>();
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        const T ia = Ic(r, c) - U.e[r] * Wd.e[c];
        Ip(r, c) += ia;
        Iac.e[r] += ia * t.c[i].e[c];
      }
    t.Iac[i] = Iac;
  }
  if (m.options.fixed_base) return;
  if constexpr (kGeneral)
    luFactor(t.IA[0], t.root_factor);
  else
    choleskyFactor(t.IA[0], t.root_factor);
}

template <bool kGeneral, class T>
void forces(const Model& m, TreeData<T>& t) {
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
  else if constexpr (kGeneral)
    t.a[0] = luSolve(t.root_factor, zero6<T>() - t.pA[0]);
  else
    t.a[0] = choleskySolve(t.root_factor, zero6<T>() - t.pA[0]);
  // Root to leaves: accelerations.
  for (int i = 1; i < nb; ++i) {
    const int j = i - 1;
    const V6<T> a = t.a[m.parent[i]] + t.c[i];
    t.qdd[j] = (t.u[i] - dot(kGeneral ? t.W[i] : t.U[i], a)) / t.D[i];
    t.a[i] = a + t.qdd[j] * t.S[j];
  }
}

}  // namespace

template <class T>
void articulatedInertias(const Model& m, TreeData<T>& t) {
  if (m.options.sliding_friction_implicit)
    inertias<true>(m, t);
  else
    inertias<false>(m, t);
}

template <class T>
void articulatedForces(const Model& m, TreeData<T>& t) {
  if (m.options.sliding_friction_implicit)
    forces<true>(m, t);
  else
    forces<false>(m, t);
}

template <class T>
void articulatedBodyForward(const Model& m, TreeData<T>& t) {
  articulatedInertias(m, t);
  articulatedForces(m, t);
}

#define UBOT_ARTICULATED_BODY(T)                                  \
  template void articulatedInertias(const Model&, TreeData<T>&);  \
  template void articulatedForces(const Model&, TreeData<T>&);    \
  template void articulatedBodyForward(const Model&, TreeData<T>&);
UBOT_ARTICULATED_BODY(double)
UBOT_FOR_EACH_LANES(UBOT_ARTICULATED_BODY)
#undef UBOT_ARTICULATED_BODY

}  // namespace engine
