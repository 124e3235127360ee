#pragma once
// The changing data of a batch of robots of one model, in structure-of-arrays
// form: row k of a field holds that quantity for every lane (robot index
// innermost), so one SIMD lane is one robot. It also owns the step's scratch.
#include <cstdint>
#include <new>
#include <type_traits>
#include <vector>

#include "block_workspace.hpp"
#include "model.hpp"
#include "robot_state.hpp"

namespace engine {

// Storage on cache-line boundaries.
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlign{64};
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlign); }
  friend bool operator==(const CacheLineAllocator&, const CacheLineAllocator&) { return true; }
};
// Per-lane values that blocks write lane by lane: each block's lanes start
// on a cache line of their own.
template <class T>
using LaneVector = std::vector<T, CacheLineAllocator<T>>;

// rows x lanes doubles, lane index innermost. Each row starts on a cache
// line and is padded to a whole number of float blocks, so that two blocks
// stepped on two threads never write the same cache line (false sharing
// cost a 2-block batch most of its second thread).
class Soa {
 public:
  Soa(int rows, int lanes)
      : rows_(rows), stride_(paddedLanes(lanes)), data_(static_cast<std::size_t>(rows) * stride_, 0.0) {}
  double& operator()(int row, int lane) { return data_[static_cast<std::size_t>(row) * stride_ + lane]; }
  double operator()(int row, int lane) const { return data_[static_cast<std::size_t>(row) * stride_ + lane]; }
  double* row(int r) { return data_.data() + static_cast<std::size_t>(r) * stride_; }
  const double* row(int r) const { return data_.data() + static_cast<std::size_t>(r) * stride_; }
  int rows() const { return rows_; }

  // Row r of lanes [first, first + count): T = double reads lane `first`
  // alone; T = Lanes a block, whose padding lanes past `count` repeat lane
  // `first` (they are stepped and thrown away).
  template <class T>
  T load(int r, int first, int count) const {
    const double* p = row(r) + first;
    if constexpr (std::is_same_v<T, double>) {
      return p[0];
    } else {
      T x;
      if (count == static_cast<int>(T::size())) {
        x.copy_from(p, lanes::stdx::element_aligned);
      } else {
        for (int l = 0; l < static_cast<int>(T::size()); ++l) x[l] = static_cast<typename T::value_type>(p[l < count ? l : 0]);
      }
      return x;
    }
  }

 private:
  static int paddedLanes(int lanes) {
    const int w = lanes::kFloatWidth;
    return (lanes + w - 1) / w * w;
  }
  int rows_, stride_;
  LaneVector<double> data_;
};

struct BatchState {
  BatchState(const Model& m, int lanes);

  int lanes;
  double time = 0;  // s, the same for every lane
  long steps = 0;
  // Generalized state (RobotState's fields, lane-major).
  Soa root_p, root_quat, root_w, root_v, q, qd;  // quat rows: w, x, y, z
  // Inputs, set before each step: servo targets (rad) and extra joint torques (N m).
  Soa target, torque;
  // Persistent contact state of every box vertex: its ground anchor (in W),
  // mode (0 free, 1 sliding, 2 sticking) and last normal force.
  Soa anchor, ground_mode, ground_force;
  // The spatial momentum that the integrator conserves, about W's origin in
  // double, about the lane's root origin in float (docs/precision.md), and
  // 1 once it is set (the first step takes it from the state).
  Soa momentum, momentum_valid;
  // The COM less the root origin (W's axes) at the state's positions, kept
  // with the momentum: the step moves the momentum's reference with the COM
  // (docs/engine.md, "Momentum").
  Soa cog_offset;
  // Per lane: failure (NaN or runaway speed; the lane is then frozen) and the
  // step it happened at, and the running count of ground + self contact points.
  LaneVector<std::uint8_t> failed;
  LaneVector<long> failed_step;
  LaneVector<double> contact_points;
  // Scratch for the step, one workspace per block of blockWidth() lanes
  // (one SIMD lane each; blocks run in parallel), in the model's precision:
  // `scratch` for double, `scratch_float` for float, the other one empty.
  // Never resized after construction.
  std::vector<BlockWorkspaceT<lanes::LanesD>> scratch;
  std::vector<BlockWorkspaceT<lanes::LanesF>> scratch_float;
  Precision precision;
  int blocks() const { return static_cast<int>(scratch.size() + scratch_float.size()); }
  int blockWidth() const { return blockWidth(precision); }
  static int blockWidth(Precision p) { return p == Precision::Float ? lanes::kFloatWidth : lanes::kDoubleWidth; }

  // The generalized state of lanes [first, first + count) (Soa::load): the
  // one way a lane's state is read, by the step (T = lanes), by observers
  // and by get (T = double).
  template <class T>
  void read(int first, int count, TreeState<T>& x) const;
  RobotState get(const Model& m, int lane) const;
  // Sets a lane's state and clears its contact state and failure.
  void set(const Model& m, int lane, const RobotState& s);
};

// The pass counts of every block of s, summed.
PassCounts passCounts(const BatchState& s);

}  // namespace engine
