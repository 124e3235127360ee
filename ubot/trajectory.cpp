#include "trajectory.hpp"

#include <cmath>

#include "engine/robot_kinematics.hpp"

namespace ubot {

engine::Vec3 meanBoxCentre(const TrajectorySample& s) {
  engine::Vec3 c = engine::Vec3::Zero();
  for (const BoxPose& b : s.boxes) c += b.p;
  return s.boxes.empty() ? c : engine::Vec3(c / static_cast<double>(s.boxes.size()));
}

Trajectory sampleTrajectory(const Robot& r, const Controller& c, const double* genes, const EpisodeSettings& set) {
  const engine::Model& m = r.model;
  const std::vector<double> row(genes, genes + geneRanges(c, r).size());
  Trajectory out;
  for (const engine::Box& b : m.boxes) out.half.push_back(b.half);
  out.ground_height = m.options.ground_offset;
  out.samples.reserve(static_cast<std::size_t>(set.seconds * kTrajectoryRate) + 2);
  engine::RobotKinematics kin(m);
  const long every = std::max(1L, std::lround(1.0 / (kTrajectoryRate * m.options.dt)));
  auto observe = [&](const engine::BatchState& s) {
    if (s.steps % every != 0) return;
    kin.compute(s, 0);
    TrajectorySample k;
    k.t = s.time;
    k.cog = kin.centerOfMass();
    k.boxes.reserve(m.boxes.size());
    for (const engine::Box& b : m.boxes) {
      const engine::Pose X_WX = kin.boxPoseW(b);  // the box's centre frame in W
      k.boxes.push_back({X_WX.p, engine::Quat(X_WX.R).normalized()});
    }
    out.samples.push_back(std::move(k));
  };
  runEpisodes(r, c, row, 1, set, observe);
  return out;
}

}  // namespace ubot
