#pragma once
// The changing data of a batch of robots of one model, in structure-of-arrays
// form: row k of a field holds that quantity for every lane (robot index
// innermost), so one SIMD lane is one robot. It also owns the step's scratch.
#include <cstdint>
#include <memory>
#include <new>
#include <tuple>
#include <type_traits>
#include <vector>

#include "apart.hpp"
#include "block_plan.hpp"
#include "block_workspace.hpp"
#include "model.hpp"
#include "robot_state.hpp"

namespace engine {

// Per-lane values, on kApartBytes boundaries. Indexed by lane, so blocks
// share their pages: only for what a step reads and writes only when a lane
// fails.
template <class T>
using LaneVector = ApartVector<T>;

// rows x lanes doubles, block-major: each block's rows together, lane
// index innermost (a row of a block is its lanes side by side, on a cache
// line of its own), and each block's rows kApartBytes from any other
// block's. So two blocks stepped on two threads never touch each other's
// lines, nor pages (apart.hpp).
class Soa {
 public:
  Soa(int rows, std::shared_ptr<const BlockPlan> plan);
  double& operator()(int row, int lane) { return data_[index(row, lane)]; }
  double operator()(int row, int lane) const { return data_[index(row, lane)]; }
  int rows() const { return rows_; }

  // Block b's rows: row r's lanes at p + r * stride.
  template <class P>
  struct RowsOf {
    P* p;
    std::size_t stride;
    P* row(int r) const { return p + static_cast<std::size_t>(r) * stride; }
  };
  RowsOf<double> block(int b) { return {data_.data() + base_[b], stride_[b]}; }
  RowsOf<const double> block(int b) const { return {data_.data() + base_[b], stride_[b]}; }

  // The `count` lanes of one block from p on: T = double reads the first
  // alone; T = Lanes a block, whose padding lanes past `count` repeat the
  // first (they are stepped and thrown away).
  template <class T>
  static T load(const double* p, int count) {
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
  std::size_t index(int row, int lane) const {
    const int b = plan_->block_of_lane[lane];
    return base_[b] + static_cast<std::size_t>(row) * stride_[b] + static_cast<std::size_t>(lane - plan_->blocks[b].first);
  }
  int rows_;
  std::shared_ptr<const BlockPlan> plan_;
  std::vector<std::size_t> base_, stride_;  // per block, in doubles
  LaneVector<double> data_;
};

// The lane type of a block: a whole register, half of one or a quarter, in
// each precision (lanes.hpp; UBOT_BLOCK_KIND is this order).
enum class BlockKind : std::uint8_t { Double, DoubleHalf, DoubleQuarter, Float, FloatHalf, FloatQuarter };

// Aligned so that no other object shares its pages: the blocks' threads
// read its fields at every step.
struct alignas(kApartBytes) BatchState {
  // threads: how many threads the batch is meant to keep busy on its own,
  // stepped so (planBlocks); the results depend on neither.
  BatchState(const Model& m, int lanes, int threads = 1, Stepping stepping = Stepping::Lockstep);

  int lanes;
  double time = 0;  // s, the same for every lane
  long steps = 0;
  // Its blocks and where each lane sits in a row.
  std::shared_ptr<const BlockPlan> plan;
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
  // step it happened at.
  LaneVector<std::uint8_t> failed;
  LaneVector<long> failed_step;
  Precision precision;

  // The blocks (planBlocks), each with its kind and its workspace: the
  // step's scratch, in the block's lane type (never resized after
  // construction).
  struct Block {
    int first = 0, count = 0;  // lanes [first, first + count)
    BlockKind kind = BlockKind::Double;
    int index = 0;             // in workspaces<its lane type>()
  };
  int blocks() const { return static_cast<int>(blocks_.size()); }
  const Block& block(int b) const { return blocks_[b]; }
  int blockOfLane(int lane) const { return plan->block_of_lane[lane]; }
  // Lanes of a whole block: one register of doubles, or twice as many floats.
  static int blockWidth(Precision p) { return p == Precision::Float ? lanes::kFloatWidth : lanes::kDoubleWidth; }
  template <class L>
  ApartVector<BlockWorkspaceT<L>>& workspaces() {
    return std::get<ApartVector<BlockWorkspaceT<L>>>(scratch_);
  }
  template <class L>
  const ApartVector<BlockWorkspaceT<L>>& workspaces() const {
    return std::get<ApartVector<BlockWorkspaceT<L>>>(scratch_);
  }
  // Lane l's box-box contact points in the last step, and its running count
  // of ground + box-box contact points (kept in its block's workspace: a
  // block writes only its own lines).
  int selfContacts(int lane) const;
  double contactPoints(int lane) const;

  // The generalized state of lanes [first, first + count) (Soa::load): the
  // one way a lane's state is read, by the step (T = lanes), by observers
  // and by get (T = double).
  template <class T>
  void read(int first, int count, TreeState<T>& x) const;
  // engine::runBlocks' scratch: each block's steps done in the current call,
  // its time, and whether a thread is stepping it.
  struct Progress {
    long done = 0;
    double t = 0;
    bool running = false;
  };
  std::vector<Progress> progress;
  // The pass counts of every block, summed.
  PassCounts passCounts() const;
  RobotState get(const Model& m, int lane) const;
  // Sets a lane's state and clears its contact state and failure.
  void set(const Model& m, int lane, const RobotState& s);

 private:
  std::vector<Block> blocks_;
  std::tuple<ApartVector<BlockWorkspaceT<lanes::LanesD>>, ApartVector<BlockWorkspaceT<lanes::LanesDHalf>>,
             ApartVector<BlockWorkspaceT<lanes::LanesDQuarter>>, ApartVector<BlockWorkspaceT<lanes::LanesF>>,
             ApartVector<BlockWorkspaceT<lanes::LanesFHalf>>, ApartVector<BlockWorkspaceT<lanes::LanesFQuarter>>>
      scratch_;
};

}  // namespace engine
