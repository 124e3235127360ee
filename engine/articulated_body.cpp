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

// Body i's IA before its children add to it: its rigid inertia plus its
// implicit contact term.
template <class T>
void ownInertia(TreeData<T>& t, int i) {
  if (t.has_implicit[i])
    for (int k = 0; k < 36; ++k) t.IA[i].e[k] = t.I[i].e[k] + t.implicit_body[i].e[k];
  else
    t.IA[i] = t.I[i];
}

// Body i's articulated terms from its final IA (U = IA S, W, D, 1/D, Ia c),
// and its share Ia = IA - U W^T / D added to its parent's IA.
template <bool kGeneral, class T>
void handOn(const Model& m, TreeData<T>& t, int i) {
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
  V6<T> Iac = zero6<T>();
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) {
      const T ia = Ic(r, c) - U.e[r] * Wd.e[c];
      Ip(r, c) += ia;
      Iac.e[r] += ia * t.c[i].e[c];
    }
  t.Iac[i] = Iac;
}

// The share of a body whose terms are unchanged, added again to its
// parent's rebuilt IA: the same products as handOn's.
template <bool kGeneral, class T>
void handOnAgain(const Model& m, TreeData<T>& t, int i) {
  const V6<T>& U = t.U[i];
  const V6<T>& W = kGeneral ? t.W[i] : U;
  const T invD = t.invD[i];
  V6<T> Wd;
  for (int k = 0; k < 6; ++k) Wd.e[k] = W.e[k] * invD;
  M6<T>& Ip = t.IA[m.parent[i]];
  const M6<T>& Ic = t.IA[i];
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) Ip(r, c) += Ic(r, c) - U.e[r] * Wd.e[c];
}

template <bool kGeneral, class T>
void factorRoot(const Model& m, TreeData<T>& t) {
  if (m.options.fixed_base) return;
  if constexpr (kGeneral)
    luFactor(t.IA[0], t.root_factor);
  else
    choleskyFactor(t.IA[0], t.root_factor);
}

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
    ownInertia(t, i);
    t.bias_v[i] = crossForce(t.v[i], mul(t.I[i], t.v[i]));
  }
  // Leaves to root. Every quantity is in L: a child adds to its parent as it is.
  for (int i = nb - 1; i >= 1; --i) handOn<kGeneral>(m, t, i);
  factorRoot<kGeneral>(m, t);
}

// A body is rebuilt when its own implicit term changed or the share of one
// of its children did (the child rebuilt, or its joint's D changed); a
// parent's shares are added in the order inertias adds them (children by
// descending index), so the rebuilt IA has the same bits.
template <bool kGeneral, class T>
void inertiasChanged(const Model& m, TreeData<T>& t, const unsigned char* body_changed,
                     const unsigned char* joint_changed, unsigned char* rebuild) {
  const int nb = m.numBodies();
  if constexpr (kGeneral)
    if (static_cast<int>(t.W.size()) != nb) return inertias<kGeneral>(m, t);  // no pass yet under this law
  for (int i = 0; i < nb; ++i) rebuild[i] = body_changed[i];
  for (int i = nb - 1; i >= 1; --i)
    if (rebuild[i] || joint_changed[i - 1]) rebuild[m.parent[i]] = 1;
  for (int i = 0; i < nb; ++i)
    if (rebuild[i]) ownInertia(t, i);
  for (int i = nb - 1; i >= 1; --i) {
    if (!rebuild[m.parent[i]]) continue;  // then i's share is unchanged too
    if (rebuild[i] || joint_changed[i - 1])
      handOn<kGeneral>(m, t, i);
    else
      handOnAgain<kGeneral>(m, t, i);
  }
  if (rebuild[0]) factorRoot<kGeneral>(m, t);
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
void articulatedInertiasChanged(const Model& m, TreeData<T>& t, const unsigned char* body_changed,
                                const unsigned char* joint_changed, unsigned char* rebuild) {
  if (m.options.sliding_friction_implicit)
    inertiasChanged<true>(m, t, body_changed, joint_changed, rebuild);
  else
    inertiasChanged<false>(m, t, body_changed, joint_changed, rebuild);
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
  template void articulatedInertiasChanged(const Model&, TreeData<T>&, const unsigned char*, const unsigned char*, \
                                           unsigned char*);                                                  \
  template void articulatedBodyForward(const Model&, TreeData<T>&);
UBOT_ARTICULATED_BODY(double)
UBOT_FOR_EACH_LANES(UBOT_ARTICULATED_BODY)
#undef UBOT_ARTICULATED_BODY

}  // namespace engine
