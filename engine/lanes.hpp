#pragma once
// The SIMD lane types of the batched step: one element of a lane value is
// one robot of a block, so every operation advances a block of robots at
// once, in lockstep, with no branch that depends on a lane's data
// (docs/engine.md, "The batch state"). GCC's std::experimental::simd: the
// width follows the target (-march), the code does not.
//
// Two precisions: LanesD, one register of doubles, and LanesF, twice as
// many floats in the same bits; each also at half and a quarter of that
// width, for the short blocks that take a batch's last few robots
// (block_plan.hpp). The block code (block_step.cpp and the files it calls)
// is compiled once for each of the six: UBOT_BLOCK_KIND (a BlockKind)
// selects which one `Lanes` is, inside an inline namespace of its own
// (UBOT_LANES_NS), so the builds of a name never meet in the linker.
//
// The scalar primitives below come in two forms, for a double (one robot,
// with a bool for a mask) and for lanes, so that a law written once as a
// template on T (algebra.hpp, tree.hpp, actuation.hpp) serves both.
#include <experimental/simd>

#include "float_lanes.hpp"

namespace engine::lanes {

namespace stdx = std::experimental;

// Doubles per block: UBOT_LANES if set (CMake -DUBOT_LANES=N, a power of 2,
// at least 4), else one native register of doubles but at least 4 (two SSE
// registers without -march; 4 with AVX2, 8 with AVX-512). Floats per block:
// twice that.
#if defined(UBOT_LANES) && UBOT_LANES > 0
inline constexpr int kDoubleWidth = UBOT_LANES;
#else
inline constexpr int kDoubleWidth =
    static_cast<int>(stdx::native_simd<double>::size()) < 4 ? 4 : static_cast<int>(stdx::native_simd<double>::size());
#endif
inline constexpr int kFloatWidth = 2 * kDoubleWidth;
static_assert(kDoubleWidth >= 4 && (kDoubleWidth & (kDoubleWidth - 1)) == 0, "UBOT_LANES: a power of 2, at least 4");
// The ABI the target has for that many doubles (one register: passed in
// it, not through memory as fixed_size's are), fixed_size if none.
template <int N>
using DoubleLanes = stdx::simd<double, stdx::simd_abi::deduce_t<double, N>>;
using LanesD = DoubleLanes<kDoubleWidth>;
using LanesDHalf = DoubleLanes<kDoubleWidth / 2>;
using LanesDQuarter = DoubleLanes<kDoubleWidth / 4>;
using LanesF = FloatLanes<kFloatWidth>;
using LanesFHalf = FloatLanes<kFloatWidth / 2>;
using LanesFQuarter = FloatLanes<kFloatWidth / 4>;

// X(type) for every lane type, for explicit instantiations.
#define UBOT_FOR_EACH_LANES(X)                                                                    \
  X(::engine::lanes::LanesD) X(::engine::lanes::LanesDHalf) X(::engine::lanes::LanesDQuarter)     \
  X(::engine::lanes::LanesF) X(::engine::lanes::LanesFHalf) X(::engine::lanes::LanesFQuarter)

// a where m, else b.
inline double select(bool m, double a, double b) { return m ? a : b; }
template <class L>
inline L select(const typename L::mask_type& m, const L& a, const L& b) {
  L r = b;
  stdx::where(m, r) = a;
  return r;
}

// The math of the block code, by one name for every lane type. No block
// is planned narrower than 2 lanes (block_plan.cpp): a single lane is
// std::experimental's scalar type, whose sin, cos, min and max are the C
// library's and round otherwise than the vector code of wider blocks.
#define UBOT_DOUBLE_LANES_MATH(L)                                                                        \
  inline L select(const L::mask_type& m, const L& a, const L& b) { return select<L>(m, a, b); }        \
  inline L sqrt(const L& x) { return stdx::sqrt(x); }                                                   \
  inline L sin(const L& x) { return stdx::sin(x); }                                                     \
  inline L cos(const L& x) { return stdx::cos(x); }                                                     \
  inline L abs(const L& x) { return stdx::abs(x); }                                                     \
  inline L min(const L& a, const L& b) { return stdx::min(a, b); }                                      \
  inline L max(const L& a, const L& b) { return stdx::max(a, b); }                                      \
  inline L::mask_type isfinite(const L& x) { return stdx::isfinite(x); }
UBOT_DOUBLE_LANES_MATH(LanesD)
UBOT_DOUBLE_LANES_MATH(LanesDHalf)
UBOT_DOUBLE_LANES_MATH(LanesDQuarter)
#undef UBOT_DOUBLE_LANES_MATH
// Float lanes' math is FloatLanes' own (float_lanes.hpp); select by name here.
#define UBOT_FLOAT_LANES_SELECT(L) \
  inline L select(const L::mask_type& m, const L& a, const L& b) { return select<L>(m, a, b); }
UBOT_FLOAT_LANES_SELECT(LanesF)
UBOT_FLOAT_LANES_SELECT(LanesFHalf)
UBOT_FLOAT_LANES_SELECT(LanesFQuarter)
#undef UBOT_FLOAT_LANES_SELECT

// The lane type of this build of the block code (BlockKind's order).
#ifndef UBOT_BLOCK_KIND
#define UBOT_BLOCK_KIND 0
#endif
#if UBOT_BLOCK_KIND == 0
#define UBOT_LANES_NS f64
#define UBOT_LANES_TYPE LanesD
#elif UBOT_BLOCK_KIND == 1
#define UBOT_LANES_NS f64h
#define UBOT_LANES_TYPE LanesDHalf
#elif UBOT_BLOCK_KIND == 2
#define UBOT_LANES_NS f64q
#define UBOT_LANES_TYPE LanesDQuarter
#elif UBOT_BLOCK_KIND == 3
#define UBOT_LANES_NS f32
#define UBOT_LANES_TYPE LanesF
#elif UBOT_BLOCK_KIND == 4
#define UBOT_LANES_NS f32h
#define UBOT_LANES_TYPE LanesFHalf
#elif UBOT_BLOCK_KIND == 5
#define UBOT_LANES_NS f32q
#define UBOT_LANES_TYPE LanesFQuarter
#else
#error "UBOT_BLOCK_KIND: 0 .. 5"
#endif
inline namespace UBOT_LANES_NS {
using Lanes = UBOT_LANES_TYPE;
// The precision of this build of the block code.
inline constexpr int kLaneWidth = static_cast<int>(Lanes::size());
using Mask = Lanes::mask_type;
using Real = Lanes::value_type;
inline Lanes onlyWhere(const Mask& m, const Lanes& a) { return select(m, a, Lanes(0.0)); }
inline Lanes maskToLanes(const Mask& m) { return onlyWhere(m, Lanes(1.0)); }
}  // namespace UBOT_LANES_NS

}  // namespace engine::lanes
