#include "episode.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "engine/robot_kinematics.hpp"
#include "engine/step.hpp"

namespace ubot {

void checkGeneRows(const Controller& c, const Robot& r, const std::vector<double>& genes, int count) {
  checkControllerFits(c, r);
  const std::size_t G = geneRanges(c, r).size();
  if (count < 1 || genes.size() != G * static_cast<std::size_t>(count))
    throw InputError("episodes: expected " + std::to_string(count) + " x " + std::to_string(G) + " genes");
  for (int l = 0; l < count; ++l)
    checkGenes(c, r, std::vector<double>(genes.begin() + l * G, genes.begin() + (l + 1) * G));
}

std::vector<EpisodeResult> runEpisodes(const Robot& r, const Controller& c, const std::vector<double>& genes,
                                       int count, const EpisodeSettings& set, const StepObserver& observe) {
  const engine::Model& m = r.model;
  checkGeneRows(c, r, genes, count);
  const std::size_t G = geneRanges(c, r).size();

  const auto batch = std::make_unique<engine::BatchState>(
      m, count, std::max(1, set.threads), observe ? engine::Stepping::Lockstep : engine::Stepping::Sliced);
  engine::BatchState& s = *batch;
  engine::RobotKinematics kin0(m);
  std::vector<engine::Vec3> cog0(count);
  for (int l = 0; l < count; ++l) {
    s.set(m, l, r.rest);
    cog0[l] = kin0.compute(s, l).centerOfMass();
  }
  if (observe) observe(s);

  const long steps = std::lround(set.seconds / m.options.dt);
  const long per_sample = std::max(1L, std::lround(set.sample_period / m.options.dt));
  std::vector<EpisodeResult> out(count);
  for (EpisodeResult& e : out) e.cog.reserve(steps / per_sample);
  const int blocks = s.blocks();
  // Apart, so that blocks on two threads never write the same page.
  std::vector<engine::LaneVector<double>> targets(blocks, engine::LaneVector<double>(m.numJoints()));
  std::vector<ControllerTargets> controllers;  // one per block: an expression's parsers hold state
  controllers.reserve(blocks);
  for (int b = 0; b < blocks; ++b) controllers.emplace_back(c, r);
  std::vector<engine::RobotKinematics> kin(blocks, engine::RobotKinematics(m));
  // The controller's targets for lanes [first, first + n) at time t, before
  // step k. A target that is not a number (an expression's sqrt(-1), say)
  // fails its robot there: the servo's clamp would turn it into a limit.
  auto setTargets = [&](int first, int n, double t, long k) {
    const int b = s.blockOfLane(first);
    engine::LaneVector<double>& tg = targets[b];
    for (int l = first; l < first + n; ++l) {
      if (s.failed[l]) continue;
      controllers[b](genes.data() + l * G, t, tg.data());
      bool finite = true;
      for (int j = 0; j < m.numJoints(); ++j) finite = finite && std::isfinite(tg[j]), s.target(j, l) = tg[j];
      if (!finite) s.failed[l] = 1, s.failed_step[l] = k - 1;
    }
  };
  auto sample = [&](int first, int n, long k) {
    if ((k + 1) % per_sample != 0) return;
    engine::RobotKinematics& ws = kin[s.blockOfLane(first)];
    for (int l = first; l < first + n; ++l) {
      const engine::Vec3 d = ws.compute(s, l).centerOfMass() - cog0[l];
      out[l].cog.push_back({d.x(), d.y()});
    }
  };
  if (observe) {  // the whole batch after every step: one step at a time
    for (long k = 0; k < steps; ++k) {
      setTargets(0, count, s.time, k);
      engine::step(m, s);
      observe(s);
      sample(0, count, k);
    }
  } else {  // every block runs its episode in slices, with no join between blocks
    engine::runBlocks(
        m, s, steps, [&](int first, int n, long k, double t) { setTargets(first, n, t, k); },
        [&](int first, int n, long k, double) { sample(first, n, k); }, per_sample);
  }
  for (int l = 0; l < count; ++l) {
    out[l].failed = s.failed[l] != 0;
    out[l].failed_time = s.failed[l] ? (s.failed_step[l] + 1) * m.options.dt : -1.0;
    out[l].mean_contacts = steps > 0 ? s.contactPoints(l) / steps : 0.0;
  }
  return out;
}

}  // namespace ubot
