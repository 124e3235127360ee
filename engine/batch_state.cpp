#include "batch_state.hpp"

#include <stdexcept>

namespace engine {

namespace {

std::shared_ptr<const BlockPlan> makePlan(const Model& m, int n, int threads, Stepping stepping) {
  if (n < 1) throw std::invalid_argument("batch: needs at least one lane");
  if (threads < 1) throw std::invalid_argument("batch: needs at least one thread");
  return std::make_shared<const BlockPlan>(
      planBlocks(n, BatchState::blockWidth(m.options.precision), threads, stepping));
}

BlockKind kindOf(Precision p, int width) {
  const int whole = BatchState::blockWidth(p);
  const int k = width == whole ? 0 : width == whole / 2 ? 1 : 2;
  return static_cast<BlockKind>((p == Precision::Float ? 3 : 0) + k);
}

}  // namespace

Soa::Soa(int rows, std::shared_ptr<const BlockPlan> plan) : rows_(rows), plan_(std::move(plan)) {
  constexpr std::size_t kLine = 64 / sizeof(double), kApart = kApartBytes / sizeof(double);
  std::size_t size = 0;
  for (const PlannedBlock& b : plan_->blocks) {
    const std::size_t stride = (static_cast<std::size_t>(b.count) + kLine - 1) / kLine * kLine;
    base_.push_back(size);
    stride_.push_back(stride);
    size += (static_cast<std::size_t>(rows) * stride + kApart - 1) / kApart * kApart;
  }
  data_.assign(size, 0.0);
}

namespace {

// f(the workspaces of one lane type: the vector of that kind).
template <class Scratch, class F>
decltype(auto) withKind(Scratch& scratch, BlockKind kind, F f) {
  switch (kind) {
    case BlockKind::Double: return f(std::get<0>(scratch));
    case BlockKind::DoubleHalf: return f(std::get<1>(scratch));
    case BlockKind::DoubleQuarter: return f(std::get<2>(scratch));
    case BlockKind::Float: return f(std::get<3>(scratch));
    case BlockKind::FloatHalf: return f(std::get<4>(scratch));
    case BlockKind::FloatQuarter: break;
  }
  return f(std::get<5>(scratch));
}

}  // namespace

BatchState::BatchState(const Model& m, int n, int threads, Stepping stepping)
    : lanes(n), plan(makePlan(m, n, threads, stepping)), root_p(3, plan), root_quat(4, plan), root_w(3, plan),
      root_v(3, plan), q(m.numJoints(), plan), qd(m.numJoints(), plan), target(m.numJoints(), plan),
      torque(m.numJoints(), plan), anchor(3 * m.numGroundPoints(), plan), ground_mode(m.numGroundPoints(), plan),
      ground_force(m.numGroundPoints(), plan), momentum(6, plan), momentum_valid(1, plan), cog_offset(3, plan),
      failed(n, 0), failed_step(n, -1), precision(m.options.precision) {
  for (int l = 0; l < n; ++l) root_quat(0, l) = 1.0;
  int counts[6] = {};
  for (const PlannedBlock& p : plan->blocks) {
    const BlockKind kind = kindOf(precision, p.width);
    blocks_.push_back({p.first, p.count, kind, counts[static_cast<int>(kind)]++});
  }
  progress.resize(blocks_.size());
  for (int k = 0; k < 6; ++k)
    withKind(scratch_, static_cast<BlockKind>(k), [&](auto& v) {
      v.reserve(counts[k]);
      for (int b = 0; b < counts[k]; ++b) v.emplace_back(m);
    });
}

int BatchState::selfContacts(int l) const {
  const Block& b = blocks_[blockOfLane(l)];
  return withKind(scratch_, b.kind, [&](const auto& v) { return v[b.index].contacts[l - b.first]; });
}

double BatchState::contactPoints(int l) const {
  const Block& b = blocks_[blockOfLane(l)];
  return withKind(scratch_, b.kind, [&](const auto& v) { return v[b.index].contact_points[l - b.first]; });
}

template <class T>
void BatchState::read(int first, int count, TreeState<T>& x) const {
  const int b = blockOfLane(first), k0 = first - blocks_[b].first;  // a block's lanes lie side by side
  const auto load = [&](const Soa& a, int row) { return Soa::load<T>(a.block(b).row(row) + k0, count); };
  for (int k = 0; k < 3; ++k) {
    x.root_p.e[k] = load(root_p, k);
    x.root_twist.e[k] = load(root_w, k);
    x.root_twist.e[3 + k] = load(root_v, k);
  }
  for (int k = 0; k < 4; ++k) x.root_quat[k] = load(root_quat, k);
  for (int j = 0; j < q.rows(); ++j) {
    x.q[j] = load(q, j);
    x.qd[j] = load(qd, j);
  }
}

#define UBOT_BATCH_READ(T) template void BatchState::read(int, int, TreeState<T>&) const;
UBOT_BATCH_READ(double)
UBOT_FOR_EACH_LANES(UBOT_BATCH_READ)
#undef UBOT_BATCH_READ

RobotState BatchState::get(const Model& m, int l) const {
  TreeState<double> x(m);
  read(l, 1, x);
  return robotState(x);
}

void BatchState::set(const Model& m, int l, const RobotState& s) {
  if (static_cast<int>(s.q.size()) != m.numJoints() || static_cast<int>(s.qd.size()) != m.numJoints())
    throw std::invalid_argument("batch: state has the wrong number of joints");
  const Quat qn = s.quat.normalized();
  for (int k = 0; k < 3; ++k) {
    root_p(k, l) = s.p[k];
    root_w(k, l) = s.w[k];
    root_v(k, l) = s.v[k];
  }
  root_quat(0, l) = qn.w();
  root_quat(1, l) = qn.x();
  root_quat(2, l) = qn.y();
  root_quat(3, l) = qn.z();
  for (int j = 0; j < m.numJoints(); ++j) {
    q(j, l) = s.q[j];
    qd(j, l) = s.qd[j];
  }
  for (int r = 0; r < anchor.rows(); ++r) anchor(r, l) = 0.0;
  for (int r = 0; r < ground_mode.rows(); ++r) {
    ground_mode(r, l) = 0.0;
    ground_force(r, l) = 0.0;
  }
  for (int r = 0; r < 6; ++r) momentum(r, l) = 0.0;
  momentum_valid(0, l) = 0.0;
  for (int r = 0; r < 3; ++r) cog_offset(r, l) = 0.0;
  failed[l] = 0;
  failed_step[l] = -1;
  const Block& b = blocks_[blockOfLane(l)];
  withKind(scratch_, b.kind, [&](auto& v) { v[b.index].contact_points[l - b.first] = 0.0; });
}

PassCounts BatchState::passCounts() const {
  PassCounts sum;
  auto add = [&](const PassCounts& c) {
    sum.steps += c.steps;
    sum.passes += c.passes;
    sum.slips += c.slips;
    sum.limits += c.limits;
    sum.pushes += c.pushes;
    sum.normals += c.normals;
    sum.landings += c.landings;
    sum.lanes_needing += c.lanes_needing;
  };
  for (const Block& b : blocks_)
    withKind(scratch_, b.kind, [&](const auto& v) { add(v[b.index].pass_counts); });
  return sum;
}

}  // namespace engine
