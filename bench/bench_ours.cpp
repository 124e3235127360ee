// Our engine in `ubot bench`: the episodes exactly as search evaluates them
// (ubot::runEpisodes: controller targets, then engine::step, every step).
#include <cmath>

#include "bench_case.hpp"
#include "engine/batch_state.hpp"
#include "engine/robot_kinematics.hpp"
#include "ubot/episode.hpp"

namespace bench {

namespace {

// One COG sample, at the end: the distance is all the bench needs.
ubot::EpisodeSettings episodeSettings(const BenchCase& c) { return {c.seconds, c.seconds, c.threads}; }

}  // namespace

EngineResult runOurs(const BenchCase& c) {
  EngineResult out;
  out.engine = "ours";
  const engine::Precision p = c.robot.model.options.precision;
  out.settings = std::string(p == engine::Precision::Float ? "float" : "double") + " lanes (" +
                 std::to_string(engine::BatchState::blockWidth(p)) +
                 " robots per block), penalty ground contacts (implicit), velocity-level box-box contacts, "
                 "implicit joint limits (docs/engine.md)";
  out.robot_steps = c.steps() * c.batch;
  std::vector<ubot::EpisodeResult> runs;
  out.wall = timeRepetitions(c.repetitions, {}, [&](int) {
    runs = ubot::runEpisodes(c.robot, c.controller, c.genes, c.batch, episodeSettings(c));
  });
  for (const ubot::EpisodeResult& r : runs) {
    out.distance.push_back(ubot::distance(r.cog));
    out.mean_contacts += r.mean_contacts / c.batch;
    out.failed += r.failed ? 1 : 0;
  }
  return out;
}

DepthStats oursGroundDepth(const BenchCase& c) {
  const engine::Model& m = c.robot.model;
  DepthStats depth;
  if (!m.options.ground) return depth;
  engine::RobotKinematics ws(m);
  const engine::Vec3& n = m.options.ground_normal;
  // After every step: every box vertex below the plane n.x = offset.
  const ubot::StepObserver observe = [&](const engine::BatchState& s) {
    if (s.steps == 0) return;
    for (int l = 0; l < s.lanes; ++l) {
      ws.compute(s, l);
      for (const engine::Box& box : m.boxes)
        for (int k = 0; k < 8; ++k) {
          const engine::Vec3 corner = engine::boxCorner(box.half, k);
          const engine::Vec3 x = ws.boxPoseW(box) * corner;
          const double d = m.options.ground_offset - n.dot(x);
          if (d > 0) depth.add(d);
        }
    }
  };
  ubot::runEpisodes(c.robot, c.controller, c.genes, c.batch, episodeSettings(c), observe);
  return depth;
}

}  // namespace bench
