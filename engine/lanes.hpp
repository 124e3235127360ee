#pragma once
// The SIMD lane types of the batched step: one element of a lane value is
// one robot of a block, so every operation advances a block of robots at
// once, in lockstep, with no branch that depends on a lane's data
// (docs/engine.md, "The batch state"). GCC's std::experimental::simd: the
// width follows the target (-march), the code does not.
//
// Two precisions: LanesD, one register of doubles, and LanesF, twice as
// many floats in the same bits. The block code (block_step.cpp and the
// files it calls) is compiled once for each: UBOT_FLOAT_LANES selects which
// one `Lanes` is, inside an inline namespace of its own (f64 or f32), so
// the two builds of a name never meet in the linker.
//
// The scalar primitives below come in two forms, for a double (one robot,
// with a bool for a mask) and for lanes, so that a law written once as a
// template on T (algebra.hpp, tree.hpp, actuation.hpp) serves both.
#include <experimental/simd>

#include "float_lanes.hpp"

namespace engine::lanes {

namespace stdx = std::experimental;

// Doubles per block: UBOT_LANES if set (CMake -DUBOT_LANES=N), else one
// native register of doubles but at least 4 (two SSE registers without
// -march; 4 with AVX2, 8 with AVX-512). Floats per block: twice that.
#if defined(UBOT_LANES) && UBOT_LANES > 0
inline constexpr int kDoubleWidth = UBOT_LANES;
#else
inline constexpr int kDoubleWidth =
    static_cast<int>(stdx::native_simd<double>::size()) < 4 ? 4 : static_cast<int>(stdx::native_simd<double>::size());
#endif
inline constexpr int kFloatWidth = 2 * kDoubleWidth;
using LanesD = stdx::fixed_size_simd<double, kDoubleWidth>;
using LanesF = FloatLanes<kFloatWidth>;

// a where m, else b.
inline double select(bool m, double a, double b) { return m ? a : b; }
template <class L>
inline L select(const typename L::mask_type& m, const L& a, const L& b) {
  L r = b;
  stdx::where(m, r) = a;
  return r;
}
inline LanesD select(const LanesD::mask_type& m, const LanesD& a, const LanesD& b) { return select<LanesD>(m, a, b); }
inline LanesF select(const LanesF::mask_type& m, const LanesF& a, const LanesF& b) { return select<LanesF>(m, a, b); }

// The math of the block code, by one name for both precisions.
inline LanesD sqrt(const LanesD& x) { return stdx::sqrt(x); }
inline LanesD sin(const LanesD& x) { return stdx::sin(x); }
inline LanesD cos(const LanesD& x) { return stdx::cos(x); }
inline LanesD abs(const LanesD& x) { return stdx::abs(x); }
inline LanesD min(const LanesD& a, const LanesD& b) { return stdx::min(a, b); }
inline LanesD max(const LanesD& a, const LanesD& b) { return stdx::max(a, b); }
inline LanesD::mask_type isfinite(const LanesD& x) { return stdx::isfinite(x); }

#ifdef UBOT_FLOAT_LANES
inline namespace f32 {
using Lanes = LanesF;
#else
inline namespace f64 {
using Lanes = LanesD;
#endif
// The precision of this build of the block code.
inline constexpr int kLaneWidth = static_cast<int>(Lanes::size());
using Mask = Lanes::mask_type;
using Real = Lanes::value_type;
inline Lanes onlyWhere(const Mask& m, const Lanes& a) { return select(m, a, Lanes(0.0)); }
inline Lanes maskToLanes(const Mask& m) { return onlyWhere(m, Lanes(1.0)); }
}  // namespace f32 / f64

}  // namespace engine::lanes
