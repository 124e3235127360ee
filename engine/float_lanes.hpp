#pragma once
// Float lanes that take doubles as freely as double lanes do. The block
// code mixes lanes with the model's double constants (k * x, x > 0.0,
// Lanes(1.0)); std::experimental::simd refuses a double where a float is
// wanted (the conversion is not value-preserving), so this type rounds it
// to float instead, and keeps every result in its own type so that those
// mixed operations keep working on results. Its operations are the simd's.
#include <experimental/simd>

namespace engine::lanes {

// On the target's ABI for N floats (in a register where one holds them), as LanesD.
template <int N>
using FloatLanesBase = std::experimental::simd<float, std::experimental::simd_abi::deduce_t<float, N>>;

template <int N>
class FloatLanes : public FloatLanesBase<N> {
 public:
  using Base = FloatLanesBase<N>;
  using typename Base::mask_type;
  using typename Base::value_type;
  using Base::Base;

  FloatLanes() = default;
  FloatLanes(const Base& b) : Base(b) {}
  FloatLanes(double x) : Base(static_cast<float>(x)) {}
  FloatLanes(float x) : Base(x) {}
  FloatLanes(int x) : Base(static_cast<float>(x)) {}

  const Base& base() const { return *this; }
  FloatLanes operator-() const { return -base(); }

#define UBOT_FLOAT_LANES_OP(op)                                                                            \
  friend FloatLanes operator op(const FloatLanes& a, const FloatLanes& b) { return a.base() op b.base(); } \
  friend FloatLanes& operator op##=(FloatLanes& a, const FloatLanes& b) { return a = a.base() op b.base(); }
  UBOT_FLOAT_LANES_OP(+)
  UBOT_FLOAT_LANES_OP(-)
  UBOT_FLOAT_LANES_OP(*)
  UBOT_FLOAT_LANES_OP(/)
#undef UBOT_FLOAT_LANES_OP
#define UBOT_FLOAT_LANES_CMP(op) \
  friend mask_type operator op(const FloatLanes& a, const FloatLanes& b) { return a.base() op b.base(); }
  UBOT_FLOAT_LANES_CMP(<)
  UBOT_FLOAT_LANES_CMP(>)
  UBOT_FLOAT_LANES_CMP(<=)
  UBOT_FLOAT_LANES_CMP(>=)
  UBOT_FLOAT_LANES_CMP(==)
  UBOT_FLOAT_LANES_CMP(!=)
#undef UBOT_FLOAT_LANES_CMP
};

// Its math, found by qualified lookup (lanes::sqrt) and by ADL alike.
#define UBOT_FLOAT_LANES_FN(name)                                   \
  template <int N>                                                  \
  inline FloatLanes<N> name(const FloatLanes<N>& x) {               \
    return std::experimental::name(x.base());                       \
  }
UBOT_FLOAT_LANES_FN(sqrt)
UBOT_FLOAT_LANES_FN(sin)
UBOT_FLOAT_LANES_FN(cos)
UBOT_FLOAT_LANES_FN(abs)
#undef UBOT_FLOAT_LANES_FN
template <int N>
inline FloatLanes<N> min(const FloatLanes<N>& a, const FloatLanes<N>& b) {
  return std::experimental::min(a.base(), b.base());
}
template <int N>
inline FloatLanes<N> max(const FloatLanes<N>& a, const FloatLanes<N>& b) {
  return std::experimental::max(a.base(), b.base());
}
template <int N>
inline typename FloatLanes<N>::mask_type isfinite(const FloatLanes<N>& x) {
  return std::experimental::isfinite(x.base());
}

}  // namespace engine::lanes
