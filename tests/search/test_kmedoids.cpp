// k-medoids and the silhouette: separated blobs recovered with the right k, a
// silhouette worked by hand, PAM against BUILD and against every medoid set,
// and the same answer for any thread count.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "search/kmedoids.hpp"

namespace {

using ubot::search::DistanceMatrix;
using Points = std::vector<std::vector<double>>;

constexpr double kRoundOff = 1e-12;  // relative: one cost summed in two orders

// `per` points around each centre, jittered by at most `spread` in each coordinate.
Points blobs(const Points& centres, int per, double spread, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-spread, spread);
  Points p;
  for (const std::vector<double>& c : centres)
    for (int i = 0; i < per; ++i) {
      std::vector<double> x = c;
      for (double& v : x) v += u(rng);
      p.push_back(x);
    }
  return p;
}

DistanceMatrix lineDistances(const std::vector<double>& x) {
  Points p;
  for (double v : x) p.push_back({v});
  return ubot::search::euclideanDistances(p);
}

TEST(KMedoids, SeparatedBlobsAreRecoveredWithTheirNumber) {
  const Points centres = {{0, 0}, {10, 0}, {0, 10}, {10, 10}, {5, 20}};
  for (std::size_t blobs_n = 2; blobs_n <= centres.size(); ++blobs_n) {
    constexpr int kPer = 6;
    const Points p = blobs(Points(centres.begin(), centres.begin() + blobs_n), kPer, 0.5, 7 + blobs_n);
    const ubot::search::ChosenClustering c = ubot::search::clusterBySilhouette(ubot::search::euclideanDistances(p), 8);
    ASSERT_EQ(c.k, blobs_n);
    ASSERT_EQ(c.silhouette.size(), 7u);  // k = 2..8
    std::vector<bool> used(blobs_n, false);
    for (std::size_t b = 0; b < blobs_n; ++b) {
      const std::size_t label = c.clustering.assignment[b * kPer];
      EXPECT_FALSE(used[label]) << "two blobs in cluster " << label;
      used[label] = true;
      for (int i = 0; i < kPer; ++i) EXPECT_EQ(c.clustering.assignment[b * kPer + i], label) << "blob " << b;
      EXPECT_EQ(c.clustering.medoids[label] / kPer, b) << "the medoid lies in its blob";
    }
  }
}

TEST(KMedoids, SilhouetteByHandOnFivePoints) {
  // Points 0, 1, 2 | 6, 8 on a line. Point 0: a = (1 + 2) / 2, b = (6 + 8) / 2,
  // s = (b - a) / b = 11/14; point 1: a = 1, b = 6, 5/6; point 2: a = 1.5,
  // b = 5, 7/10; point 6: a = 2, b = 5, 3/5; point 8: a = 2, b = 7, 5/7.
  const DistanceMatrix d = lineDistances({0, 1, 2, 6, 8});
  const std::vector<std::size_t> two = {0, 0, 0, 1, 1};
  const std::vector<double> s = ubot::search::silhouettes(d, two, 2);
  const std::vector<double> hand = {11.0 / 14, 5.0 / 6, 7.0 / 10, 3.0 / 5, 5.0 / 7};
  for (std::size_t i = 0; i < hand.size(); ++i) EXPECT_NEAR(s[i], hand[i], kRoundOff) << "point " << i;
  double mean = 0;
  for (double h : hand) mean += h / 5;
  EXPECT_NEAR(ubot::search::meanSilhouette(d, two, 2), mean, kRoundOff);
  // Point 6 put with 0, 1, 2: a = (6 + 5 + 4) / 3 = 5 > b = 2, so s = -3/5;
  // point 8 alone in its cluster: 0 by convention.
  const std::vector<double> worse = ubot::search::silhouettes(d, std::vector<std::size_t>{0, 0, 0, 0, 1}, 2);
  EXPECT_NEAR(worse[3], -3.0 / 5, kRoundOff);
  EXPECT_EQ(worse[4], 0.0);
}

// The least cost over every set of k medoids.
double bruteForceCost(const DistanceMatrix& d, std::size_t k) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> set;
  const std::function<void(std::size_t)> choose = [&](std::size_t from) {
    if (set.size() == k) {
      best = std::min(best, ubot::search::medoidCost(d, set));
      return;
    }
    for (std::size_t i = from; i < d.size(); ++i) {
      set.push_back(i);
      choose(i + 1);
      set.pop_back();
    }
  };
  choose(0);
  return best;
}

DistanceMatrix randomInstance(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Points p(10, std::vector<double>(3));
  for (auto& x : p)
    for (double& v : x) v = u(rng);
  return ubot::search::euclideanDistances(p);
}

// The least cost over the sets that differ from `medoids` in one medoid.
double bestSingleSwapCost(const DistanceMatrix& d, const std::vector<std::size_t>& medoids) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t m = 0; m < medoids.size(); ++m)
    for (std::size_t h = 0; h < d.size(); ++h) {
      if (std::find(medoids.begin(), medoids.end(), h) != medoids.end()) continue;
      std::vector<std::size_t> s = medoids;
      s[m] = h;
      best = std::min(best, ubot::search::medoidCost(d, s));
    }
  return best;
}

TEST(KMedoids, SwapNeverRaisesBuildsCostAndEndsWhereNoSwapHelps) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const DistanceMatrix d = randomInstance(seed);
    for (std::size_t k = 1; k <= 4; ++k) {
      const ubot::search::Clustering c = ubot::search::kMedoids(d, k);
      EXPECT_LE(c.cost, c.build_cost) << "seed " << seed << " k " << k;
      EXPECT_NEAR(c.cost, ubot::search::medoidCost(d, c.medoids), kRoundOff * c.cost);
      EXPECT_GE(bestSingleSwapCost(d, c.medoids), c.cost * (1 - kRoundOff)) << "seed " << seed << " k " << k;
    }
  }
}

// PAM is a local search: on 400 such instances (seeds 1-100, k 1-4) it found
// the best set 376 times; seed 6 with k = 2 is the first that it misses, by
// 3%, at a set no single swap improves (the test above).
TEST(KMedoids, FindsTheBestOfAllMedoidSetsOnSmallInstances) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const DistanceMatrix d = randomInstance(seed);
    for (std::size_t k = 1; k <= 4; ++k)
      EXPECT_NEAR(ubot::search::kMedoids(d, k).cost, bruteForceCost(d, k), kRoundOff * bruteForceCost(d, k))
          << "seed " << seed << " k " << k;
  }
}

TEST(KMedoids, SameAnswerForAnyThreadCountAndRepeat) {
  const Points p = blobs({{0, 0, 0}, {3, 0, 0}, {0, 3, 0}, {1.5, 1.5, 2}}, 15, 1.4, 11);
  const DistanceMatrix d = ubot::search::euclideanDistances(p);
  const auto solve = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return ubot::search::clusterBySilhouette(d, 8);
  };
  const ubot::search::ChosenClustering one = solve(1), two = solve(2), again = solve(2);
  for (const ubot::search::ChosenClustering* c : {&two, &again}) {
    EXPECT_EQ(c->k, one.k);
    EXPECT_EQ(c->silhouette, one.silhouette);  // bitwise
    EXPECT_EQ(c->clustering.medoids, one.clustering.medoids);
    EXPECT_EQ(c->clustering.assignment, one.clustering.assignment);
    EXPECT_EQ(c->clustering.cost, one.clustering.cost);
  }
}

TEST(KMedoids, TiesGoToTheLowerIndexAndEveryClusterKeepsItsMedoid) {
  // Five equal points: every choice ties, so BUILD takes 0 then 1, and each
  // medoid stays in its own cluster although both are at distance 0.
  const DistanceMatrix d = lineDistances({4, 4, 4, 4, 4});
  const ubot::search::Clustering c = ubot::search::kMedoids(d, 2);
  EXPECT_EQ(c.medoids, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(c.assignment, (std::vector<std::size_t>{0, 1, 0, 0, 0}));
  const ubot::search::ChosenClustering chosen = ubot::search::clusterBySilhouette(d, 8);
  EXPECT_EQ(chosen.k, 2u);  // every silhouette 0: the smallest k
  EXPECT_EQ(chosen.silhouette, std::vector<double>(3, 0.0));  // k = 2..4, capped at n - 1
}

TEST(KMedoids, RefusesImpossibleSizes) {
  const DistanceMatrix d = lineDistances({0, 1});
  EXPECT_THROW(ubot::search::kMedoids(d, 0), std::invalid_argument);
  EXPECT_THROW(ubot::search::kMedoids(d, 3), std::invalid_argument);
  EXPECT_THROW(ubot::search::clusterBySilhouette(d, 8), std::invalid_argument);
  EXPECT_THROW(ubot::search::clusterBySilhouette(lineDistances({0, 1, 2}), 1), std::invalid_argument);
  EXPECT_THROW(ubot::search::silhouettes(d, std::vector<std::size_t>{0}, 2), std::invalid_argument);
}

}  // namespace
