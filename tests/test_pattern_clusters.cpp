// Clusters of gaits by motion features: three made-up kinds of gait are
// found as three clusters with their rule classes counted, the
// standardisation drops features without spread, and bad sizes are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ubot/pattern_clusters.hpp"

namespace {

using ubot::MotionFeatures;
using ubot::Pattern;

constexpr int kPer = 5;               // gaits of each kind
constexpr double kRoundOff = 1e-12;   // on a mean of 0 and an sd of 1 from 15 values

// Three kinds, far apart in distance, roll, vertical wave and lateral ratio
// (z-scores rescale each feature, so a feature that varied within the kinds
// only would weigh as much as any); a small variation within each kind;
// every other feature 0 for all.
std::vector<MotionFeatures> threeKinds() {
  std::vector<MotionFeatures> gaits;
  for (int kind = 0; kind < 3; ++kind)
    for (int i = 0; i < kPer; ++i) {
      MotionFeatures f;
      const double jitter = 0.01 * i;
      f.distance = 1.0 + 0.5 * kind + 0.1 * jitter;
      f.roll_turns = kind == 0 ? 3.0 + jitter : jitter;
      f.vertical_wave = kind == 1 ? 0.07 + 0.001 * jitter : 0.001 * jitter;
      f.lateral_ratio = kind == 2 ? 5.0 - jitter : 0.2 + jitter;
      gaits.push_back(f);
    }
  return gaits;
}

TEST(PatternClusters, ThreeKindsOfGaitAreThreeClusters) {
  const std::vector<MotionFeatures> gaits = threeKinds();
  std::vector<Pattern> classes;
  for (int i = 0; i < kPer; ++i) classes.push_back(Pattern::RollingLoop);
  for (int i = 0; i < kPer; ++i) classes.push_back(i == 0 ? Pattern::Other : Pattern::Caterpillar);
  for (int i = 0; i < kPer; ++i) classes.push_back(Pattern::Sidewinding);
  const ubot::GaitClusters c = ubot::clusterGaits(gaits, classes, 8);
  ASSERT_EQ(c.k, 3u);
  ASSERT_EQ(c.silhouette.size(), 7u);
  ASSERT_EQ(c.clusters.size(), 3u);
  for (std::size_t kind = 0; kind < 3; ++kind) {
    const ubot::GaitCluster& g = c.clusters[kind];  // clusters in medoid order, so in kind order here
    EXPECT_EQ(g.size, static_cast<std::size_t>(kPer));
    EXPECT_EQ(g.medoid / kPer, kind);
    for (int i = 0; i < kPer; ++i) EXPECT_EQ(c.cluster[kind * kPer + i], kind);
  }
  const auto count = [&](std::size_t cluster, Pattern p) { return c.clusters[cluster].classes[static_cast<std::size_t>(p)]; };
  EXPECT_EQ(count(0, Pattern::RollingLoop), kPer);
  EXPECT_EQ(count(1, Pattern::Caterpillar), kPer - 1);
  EXPECT_EQ(count(1, Pattern::Other), 1);
  EXPECT_EQ(count(2, Pattern::Sidewinding), kPer);
  // The rolling kind's medoid stands out most in roll_turns.
  const std::vector<ubot::FeatureScore> top = ubot::distinctiveFeatures(c, c.clusters[0].medoid, 2);
  ASSERT_EQ(top.size(), 2u);
  EXPECT_EQ(top[0].feature, "roll_turns");
  EXPECT_GT(top[0].z, 0);
  EXPECT_GE(std::abs(top[0].z), std::abs(top[1].z));
}

TEST(PatternClusters, FeaturesWithoutSpreadAreLeftOutAndTheRestStandardised) {
  const std::vector<MotionFeatures> gaits = threeKinds();
  const ubot::GaitClusters c = ubot::clusterGaits(gaits, std::vector<Pattern>(gaits.size(), Pattern::None), 8);
  EXPECT_EQ(c.features, (std::vector<std::string>{"distance", "roll_turns", "lateral_ratio", "vertical_wave"}));
  for (std::size_t f = 0; f < c.features.size(); ++f) {
    double sum = 0, squares = 0;
    for (const std::vector<double>& z : c.z) sum += z[f], squares += z[f] * z[f];
    const double n = static_cast<double>(c.z.size());
    EXPECT_NEAR(sum / n, 0.0, kRoundOff) << c.features[f];
    EXPECT_NEAR(squares / n, 1.0, kRoundOff) << c.features[f];  // population sd 1
  }
}

TEST(PatternClusters, RefusesTooFewGaitsAndTooSmallKmax) {
  const std::vector<MotionFeatures> gaits = threeKinds();
  const std::vector<Pattern> classes(gaits.size(), Pattern::None);
  EXPECT_THROW(ubot::clusterGaits(std::span(gaits).first(2), std::span(classes).first(2), 8), ubot::InputError);
  EXPECT_THROW(ubot::clusterGaits(gaits, classes, 1), ubot::InputError);
  EXPECT_THROW(ubot::clusterGaits(gaits, std::span(classes).first(3), 8), std::invalid_argument);
}

}  // namespace
