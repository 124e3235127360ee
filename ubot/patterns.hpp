#pragma once
// Locomotion patterns: one class per gait from its motion features, by the
// ordered rules of docs/patterns.md, and the oracle's batch call for them.
#include <span>
#include <string>
#include <vector>

#include "fitness_oracle.hpp"
#include "motion_features.hpp"

namespace ubot {

enum class Pattern { None, Caterpillar, RollingLoop, LateralRolling, Sidewinding, Circling, Undulating, Other };

// The vocabulary, in enum order: "none", "caterpillar", "rolling-loop",
// "lateral-rolling", "sidewinding", "circling", "undulating", "other".
const std::vector<Pattern>& allPatterns();
std::string patternName(Pattern p);

// The rule thresholds (docs/patterns.md gives the reasons; "second rules":
// revised on half of the labelled gaits, scored on the other half).
inline constexpr double kMinDistance = 0.25;        // m: less net travel than this is not locomotion
inline constexpr double kLoopFraction = 0.25;       // 1: head and tail together this much of the time: a loop
inline constexpr double kCirclingPathTurns = 0.4;   // turns: the COG path's turning of a circler
inline constexpr double kMinSteadiness = 0.6;       // 1: ... turning one way (path_steadiness)
inline constexpr double kMinStraightness = 0.5;     // 1: a path more winding than this is irregular
inline constexpr double kRollingTurns = 2.0;        // turns: a roller turns over at least twice
inline constexpr double kSidewaysRatio = 2.0;       // 1: lateral / axial displacement of a sideways mover
inline constexpr double kFallenFraction = 0.5;      // 1: fall_fraction above which the robot lies fallen
inline constexpr double kMinWave = 0.005;           // m: a body wave smaller than this is no wave
inline constexpr double kMinHeightAmplitude = 0.002;  // m: a COG height oscillation smaller than this is none

// The rules as they stood before any gait was labelled, kept to score them.
Pattern classifyPatternFirstRules(const MotionFeatures& f);
Pattern classifyPattern(const MotionFeatures& f);

struct GaitPattern {
  Pattern pattern = Pattern::None;
  MotionFeatures features;
};

// Re-simulates every row of genes (count rows of oracle.geneCount() values;
// InputError for a bad gene) at kTrajectoryRate, in parallel over oneTBB.
// Each gait's answer depends only on its own row.
std::vector<GaitPattern> classifyGaits(const FitnessOracle& oracle, std::span<const double> genes, int count);

}  // namespace ubot
