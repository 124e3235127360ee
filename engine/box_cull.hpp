#pragma once
// A cull in lanes before the box-box narrow phase (block_contacts.cpp): the
// lanes in which a face axis of one of the two boxes separates them by more
// than `margin`. There collideBoxes, whose first tests are the same axes on
// the same poses, finds no contact either, so skipping those lanes keeps the
// bits (tests/test_box_box.cpp, BoxCull).
#include "algebra.hpp"
#include "lanes.hpp"

namespace engine {

// ra, rb: the boxes' axes (columns) in a common frame; ha, hb: their half
// extents; d: from a's centre to b's.
template <class L>
typename L::mask_type separatedOnFaceAxes(const algebra::M3<L>& ra, const Vec3& ha, const algebra::M3<L>& rb,
                                          const Vec3& hb, const algebra::V3<L>& d, double margin) {
  typename L::mask_type apart(false);
  for (int box = 0; box < 2; ++box)
    for (int k = 0; k < 3; ++k) {
      const algebra::M3<L>& g = box == 0 ? ra : rb;
      const algebra::V3<L> n = {{g(0, k), g(1, k), g(2, k)}};
      const algebra::V3<L> pa = algebra::mulTransposed(ra, n), pb = algebra::mulTransposed(rb, n);
      L reach(0.0);
      for (int j = 0; j < 3; ++j) reach += lanes::abs(pa.e[j]) * ha[j] + lanes::abs(pb.e[j]) * hb[j];
      apart = apart || reach - lanes::abs(algebra::dot(n, d)) < -margin;
    }
  return apart;
}

}  // namespace engine
