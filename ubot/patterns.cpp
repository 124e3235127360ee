#include "patterns.hpp"

#include <tbb/parallel_for.h>

#include <cmath>

namespace ubot {

const std::vector<Pattern>& allPatterns() {
  static const std::vector<Pattern> all = {Pattern::None,           Pattern::Caterpillar, Pattern::RollingLoop,
                                           Pattern::LateralRolling, Pattern::Sidewinding, Pattern::Circling,
                                           Pattern::Undulating,     Pattern::Other};
  return all;
}

std::string patternName(Pattern p) {
  switch (p) {
    case Pattern::None: return "none";
    case Pattern::Caterpillar: return "caterpillar";
    case Pattern::RollingLoop: return "rolling-loop";
    case Pattern::LateralRolling: return "lateral-rolling";
    case Pattern::Sidewinding: return "sidewinding";
    case Pattern::Circling: return "circling";
    case Pattern::Undulating: return "undulating";
    case Pattern::Other: return "other";
  }
  return "other";
}

namespace {

// The rules both sets end with, for a robot that travels without rolling:
// lying fallen, sideways, a vertical body wave that lifts the COG, a
// horizontal body wave, or none of these.
Pattern travellingPattern(const MotionFeatures& f) {
  if (f.fall_fraction > kFallenFraction) return Pattern::Other;
  if (f.lateral_ratio >= kSidewaysRatio) return Pattern::Sidewinding;
  if (f.vertical_wave >= std::max(f.lateral_wave, kMinWave) && f.height_amplitude >= kMinHeightAmplitude)
    return Pattern::Caterpillar;
  if (f.lateral_wave > f.vertical_wave && f.lateral_wave >= kMinWave) return Pattern::Undulating;
  return Pattern::Other;
}

}  // namespace

// The rules in order; the first that holds gives the class (docs/patterns.md).
Pattern classifyPatternFirstRules(const MotionFeatures& f) {
  constexpr double kFirstRollingTurns = 1.0, kFirstCirclingTurns = 0.75;
  const double roll = std::abs(f.roll_turns), twist = std::abs(f.twist_turns);
  if (std::max(roll, twist) >= kFirstRollingTurns)
    return twist > roll || f.lateral_ratio >= kSidewaysRatio ? Pattern::LateralRolling : Pattern::RollingLoop;
  if (std::abs(f.heading_turns) >= kFirstCirclingTurns) return Pattern::Circling;
  if (f.distance < kMinDistance) return Pattern::None;
  return travellingPattern(f);
}

Pattern classifyPattern(const MotionFeatures& f) {
  // 1. The path turns steadily one way round a circle wider than the
  // distance that counts as travel (a whole lap ends where it began).
  if (std::abs(f.path_turns) >= kCirclingPathTurns && f.path_steadiness >= kMinSteadiness &&
      f.turning_radius >= kMinDistance)
    return Pattern::Circling;
  // 2. No net travel (a thrashing body's boxes may turn a lot in place).
  if (f.distance < kMinDistance) return Pattern::None;
  // 3. Head and tail held together: the worm has closed into a loop.
  if (f.loop_fraction >= kLoopFraction) return Pattern::RollingLoop;
  // 4. A winding path that does not circle: irregular motion.
  if (f.straightness < kMinStraightness) return Pattern::Other;
  // 5-6. Rolling over and over: about the body or the travel axis (or
  // broadside) is lateral rolling, else end over end along the body.
  const double roll = std::abs(f.roll_turns), lateral = std::max(std::abs(f.twist_turns), std::abs(f.body_axis_turns));
  if (std::max(roll, lateral) >= kRollingTurns)
    return lateral > roll || f.lateral_ratio >= kSidewaysRatio ? Pattern::LateralRolling : Pattern::RollingLoop;
  // 7-11.
  return travellingPattern(f);
}

std::vector<GaitPattern> classifyGaits(const FitnessOracle& oracle, std::span<const double> genes, int count) {
  const std::size_t G = static_cast<std::size_t>(oracle.geneCount());
  if (count < 1 || genes.size() != G * static_cast<std::size_t>(count))
    throw InputError("patterns: expected " + std::to_string(count) + " x " + std::to_string(G) + " genes");
  for (int i = 0; i < count; ++i)
    checkGenes(oracle.controller(), oracle.robot(), std::vector<double>(genes.begin() + i * G, genes.begin() + (i + 1) * G));
  std::vector<GaitPattern> out(count);
  // One episode per gait: its result cannot depend on the other rows or the threads.
  tbb::parallel_for(0, count, [&](int i) {
    const Trajectory tr =
        sampleTrajectory(oracle.robot(), oracle.controller(), genes.data() + i * G, oracle.settings());
    out[i].features = motionFeatures(tr);
    out[i].pattern = classifyPattern(out[i].features);
  });
  return out;
}

}  // namespace ubot
