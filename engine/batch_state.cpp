#include "batch_state.hpp"

#include <stdexcept>

namespace engine {

BatchState::BatchState(const Model& m, int n)
    : lanes(n), root_p(3, n), root_quat(4, n), root_w(3, n), root_v(3, n), q(m.numJoints(), n),
      qd(m.numJoints(), n), target(m.numJoints(), n), torque(m.numJoints(), n),
      anchor(3 * m.numGroundPoints(), n), ground_mode(m.numGroundPoints(), n),
      ground_force(m.numGroundPoints(), n), momentum(6, n), momentum_valid(1, n), cog_offset(3, n), failed(n, 0),
      failed_step(n, -1), contact_points(n, 0.0), precision(m.options.precision) {
  if (n < 1) throw std::invalid_argument("batch: needs at least one lane");
  for (int l = 0; l < n; ++l) root_quat(0, l) = 1.0;
  const int width = blockWidth(), blocks = (n + width - 1) / width;
  const auto make = [&](auto& workspaces) {
    workspaces.reserve(blocks);
    for (int b = 0; b < blocks; ++b) workspaces.emplace_back(m);
  };
  if (precision == Precision::Float)
    make(scratch_float);
  else
    make(scratch);
}

template <class T>
void BatchState::read(int first, int count, TreeState<T>& x) const {
  for (int k = 0; k < 3; ++k) {
    x.root_p.e[k] = root_p.load<T>(k, first, count);
    x.root_twist.e[k] = root_w.load<T>(k, first, count);
    x.root_twist.e[3 + k] = root_v.load<T>(k, first, count);
  }
  for (int k = 0; k < 4; ++k) x.root_quat[k] = root_quat.load<T>(k, first, count);
  for (int j = 0; j < q.rows(); ++j) {
    x.q[j] = q.load<T>(j, first, count);
    x.qd[j] = qd.load<T>(j, first, count);
  }
}

template void BatchState::read(int, int, TreeState<double>&) const;
template void BatchState::read(int, int, TreeState<lanes::LanesD>&) const;
template void BatchState::read(int, int, TreeState<lanes::LanesF>&) const;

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
  contact_points[l] = 0.0;
}

PassCounts passCounts(const BatchState& s) {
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
  for (const auto& w : s.scratch) add(w.pass_counts);
  for (const auto& w : s.scratch_float) add(w.pass_counts);
  return sum;
}

}  // namespace engine
