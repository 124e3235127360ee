// The fitness oracle: records that match the episode they come from, bits
// that do not depend on the batch, and clear errors for bad genes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <thread>

#include "test_models.hpp"
#include "ubot/fitness_oracle.hpp"

using namespace testing_models;

namespace {

ubot::FitnessOracle wormOracle(double seconds) {
  ubot::EpisodeSettings s;
  s.seconds = seconds;
  s.sample_period = 0.5;
  return ubot::FitnessOracle(ubot::buildWorm(moduleDescription(), 4), ubot::ControllerType::Wave, s);
}

// Row i of a batch: wave genes spread over their ranges.
std::vector<double> waveGenes(const ubot::FitnessOracle& o, int count) {
  std::vector<double> g;
  for (int i = 0; i < count; ++i)
    for (int k = 0; k < o.geneCount(); ++k) {
      const ubot::GeneRange& r = o.geneRanges()[k];
      g.push_back(r.lo + (r.hi - r.lo) * std::fmod(0.137 * (i + 1) * (k + 2), 1.0));
    }
  return g;
}

bool sameBits(const ubot::BehaviourRecord& a, const ubot::BehaviourRecord& b) {
  if (a.cog.size() != b.cog.size() || a.failed != b.failed) return false;
  return std::memcmp(a.cog.data(), b.cog.data(), a.cog.size() * sizeof(ubot::CogSample)) == 0;
}

TEST(FitnessOracle, RecordsHoldTheSamplesAndTheFourBehaviours) {
  const ubot::FitnessOracle o = wormOracle(2.0);
  ASSERT_EQ(o.samples(), 4);
  const auto rec = o.evaluate(waveGenes(o, 3), 3);
  ASSERT_EQ(rec.size(), 3u);
  for (const ubot::BehaviourRecord& r : rec) {
    ASSERT_EQ(r.cog.size(), 4u);
    EXPECT_EQ(r.behaviours[0].size(), 8u);
    EXPECT_EQ(r.behaviours[1].size(), 8u);
    EXPECT_EQ(r.behaviours[2].size(), 2u);
    ASSERT_EQ(r.behaviours[3].size(), 1u);
    EXPECT_EQ(r.behaviours[2][0], r.cog.back().x);
    EXPECT_EQ(r.behaviours[3][0], std::hypot(r.cog.back().x, r.cog.back().y));
    EXPECT_EQ(r.distance, r.behaviours[3][0]);
    // Behaviour 2's steps add up to behaviour 3's end point.
    double x = 0;
    for (int k = 0; k < 4; ++k) x += r.behaviours[1][2 * k];
    EXPECT_NEAR(x, r.cog.back().x, 1e-15);
    EXPECT_FALSE(r.failed);
    EXPECT_GT(r.distance, 0.0);
    EXPECT_GT(r.mean_contacts, 0.0);
  }
}

TEST(FitnessOracle, ARowGetsTheSameBitsAloneOrInAnyBatchAndFromManyThreads) {
  const ubot::FitnessOracle o = wormOracle(1.0);
  const std::vector<double> genes = waveGenes(o, 7);
  const auto batch = o.evaluate(genes, 7);
  const int G = o.geneCount();
  // Row 5 alone, and first in a batch of two with row 2.
  const auto alone = o.evaluate(std::span(genes).subspan(5 * G, G), 1);
  std::vector<double> pair(genes.begin() + 5 * G, genes.begin() + 6 * G);
  pair.insert(pair.end(), genes.begin() + 2 * G, genes.begin() + 3 * G);
  const auto two = o.evaluate(pair, 2);
  EXPECT_TRUE(sameBits(batch[5], alone[0]));
  EXPECT_TRUE(sameBits(batch[5], two[0]));
  EXPECT_TRUE(sameBits(batch[2], two[1]));
  // Two threads calling the one oracle at once.
  std::vector<ubot::BehaviourRecord> a, b;
  std::thread ta([&] { a = o.evaluate(genes, 7); });
  std::thread tb([&] { b = o.evaluate(genes, 7); });
  ta.join();
  tb.join();
  for (int i = 0; i < 7; ++i) {
    EXPECT_TRUE(sameBits(batch[i], a[i])) << i;
    EXPECT_TRUE(sameBits(batch[i], b[i])) << i;
  }
}

TEST(FitnessOracle, BadGenesAreInputErrorsNamingTheGene) {
  const ubot::FitnessOracle o = wormOracle(1.0);
  std::vector<double> genes = waveGenes(o, 2);
  EXPECT_THROW(o.evaluate(genes, 3), ubot::InputError);
  genes[1] = o.geneRanges()[1].hi + 1.0;
  try {
    o.evaluate(genes, 2);
    FAIL() << "no error for a gene out of range";
  } catch (const ubot::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(o.geneRanges()[1].name), std::string::npos) << e.what();
  }
}

}  // namespace
