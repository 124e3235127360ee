// Motion features and locomotion classes: synthetic trajectories with known
// answers, and a re-simulated real gait that agrees with the oracle.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>

#include <tbb/global_control.h>

#include <cstring>

#include "test_models.hpp"
#include "ubot/patterns.hpp"

namespace {

using engine::Quat;
using engine::Vec3;
using ubot::Pattern;

constexpr double kPi = std::numbers::pi;
constexpr double kSeconds = 10.0;
constexpr int kBoxes = 8;
constexpr double kSpacing = 0.09;  // m between box centres, as in a worm
constexpr double kHalf = 0.04;     // m, a UBot box's half side
constexpr double kExact = 1e-9;    // what the features of exact motions may differ by
constexpr double kRoundOff = 1e-12;  // relative: the same COG reached by the oracle's path and the observer's

// A box's pose at time t, given its index.
using Motion = std::function<ubot::BoxPose(int box, double t)>;

// Box b's offset along a straight chain centred on its middle.
double chainOffset(int b) { return (b - 0.5 * (kBoxes - 1)) * kSpacing; }

// The motion sampled at 50 Hz over kSeconds, the COG the mean box centre.
ubot::Trajectory synthetic(const Motion& motion) {
  ubot::Trajectory tr;
  tr.half.assign(kBoxes, Vec3::Constant(kHalf));
  const int K = static_cast<int>(std::lround(kSeconds * ubot::kTrajectoryRate));
  for (int k = 0; k <= K; ++k) {
    ubot::TrajectorySample s;
    s.t = k / ubot::kTrajectoryRate;
    for (int b = 0; b < kBoxes; ++b) s.boxes.push_back(motion(b, s.t));
    s.cog = ubot::meanBoxCentre(s);
    tr.samples.push_back(std::move(s));
  }
  return tr;
}

// A rigid straight chain along `along` turning `turns` times about `axis`
// while its centre moves from `start` at `velocity`.
Motion rigidChain(const Vec3& along, const Vec3& axis, double turns, const Vec3& start, const Vec3& velocity) {
  return [=](int b, double t) {
    const Quat q(Eigen::AngleAxisd(2 * kPi * turns * t / kSeconds, axis.normalized()));
    return ubot::BoxPose{start + velocity * t + q * (chainOffset(b) * along), q};
  };
}

const Vec3 kX = Vec3::UnitX(), kY = Vec3::UnitY(), kZ = Vec3::UnitZ();
const Vec3 kResting(0, 0, kHalf);  // a box centre on the ground

TEST(MotionFeatures, RollingEndOverEndCountsTheTurns) {
  // Along x, travelling +x, turning about x cross z = -y: forward rolling.
  const double turns = 3;
  const auto f = ubot::motionFeatures(synthetic(rigidChain(kX, -kY, turns, Vec3(0, 0, 0.5), 0.3 * kX)));
  EXPECT_NEAR(f.roll_turns, turns, kExact);
  EXPECT_NEAR(f.twist_turns, 0, kExact);
  EXPECT_NEAR(f.heading_turns, 0, kExact);
  EXPECT_NEAR(f.distance, 0.3 * kSeconds, kExact);
  EXPECT_LT(f.lateral_ratio, 0.1);
  EXPECT_NEAR(f.straightness, 1, kExact);
  EXPECT_NEAR(f.path_turns, 0, kExact);
  EXPECT_EQ(ubot::classifyPattern(f), Pattern::RollingLoop);
}

TEST(MotionFeatures, RollingBroadsideIsLateralRolling) {
  // Along y, rolling about its own long axis and so travelling sideways (+x).
  const double turns = 3;
  const auto f = ubot::motionFeatures(synthetic(rigidChain(kY, -kY, turns, kResting, 0.2 * kX)));
  EXPECT_NEAR(f.roll_turns, turns, kExact);
  EXPECT_NEAR(std::abs(f.body_axis_turns), turns, kExact);  // the axis is the body's own
  EXPECT_GT(f.lateral_ratio, 10.0);
  EXPECT_EQ(ubot::classifyPattern(f), Pattern::LateralRolling);
}

TEST(MotionFeatures, ScrewingAboutTheTravelAxisIsLateralRolling) {
  const double turns = -3;  // the sign is the sense of turning
  const auto f = ubot::motionFeatures(synthetic(rigidChain(kX, kX, turns, kResting, 0.1 * kX)));
  EXPECT_NEAR(f.twist_turns, turns, kExact);
  EXPECT_NEAR(std::abs(f.body_axis_turns), std::abs(turns), kExact);  // the body axis lies along the travel
  EXPECT_NEAR(f.roll_turns, 0, kExact);
  EXPECT_EQ(ubot::classifyPattern(f), Pattern::LateralRolling);
}

TEST(MotionFeatures, SidewaysSlideIsSidewinding) {
  const auto f = ubot::motionFeatures(synthetic(rigidChain(kY, kZ, 0, kResting, 0.1 * kX)));
  EXPECT_NEAR(f.lateral_displacement, 0.1 * kSeconds, kExact);
  EXPECT_NEAR(f.axial_displacement, 0, kExact);
  EXPECT_GT(f.lateral_ratio, 50.0);
  EXPECT_NEAR(f.contact_duty, 1.0, kExact);  // every box lies on the ground throughout
  EXPECT_NEAR(f.fall_fraction, 0, kExact);
  EXPECT_EQ(ubot::classifyPattern(f), Pattern::Sidewinding);
}

TEST(MotionFeatures, CircleRecoversLapsAndRadius) {
  const double radius = 1.5, laps = 2;
  const auto f = ubot::motionFeatures(synthetic([&](int b, double t) {
    const double phi = 2 * kPi * laps * t / kSeconds;
    const Quat q(Eigen::AngleAxisd(phi + kPi / 2, kZ));  // the chain along the tangent
    const Vec3 centre(radius * std::cos(phi), radius * std::sin(phi), kHalf);
    return ubot::BoxPose{centre + q * (chainOffset(b) * kX), q};
  }));
  EXPECT_NEAR(f.heading_turns, laps, kExact);
  EXPECT_NEAR(f.turning_radius, radius, kExact);
  EXPECT_NEAR(f.path_length, 2 * kPi * radius * laps, 1e-3);  // chords of the 50 Hz samples
  EXPECT_NEAR(f.distance, 0, kExact);
  EXPECT_NEAR(f.roll_turns, 0, kExact);
  // The path every 0.5 s: 20 chords, each turning 2 pi laps / 20 from the last.
  EXPECT_NEAR(f.path_turns, laps * 19.0 / 20.0, kExact);
  EXPECT_NEAR(f.path_steadiness, 1.0, kExact);
  EXPECT_NEAR(f.straightness, 0.0, kExact);
  EXPECT_EQ(ubot::classifyPattern(f), Pattern::Circling);
}

TEST(MotionFeatures, GoingAndComingBackIsNoTurnAndNoTravel) {
  // 5 s along +x at 0.2 m/s, then 5 s back: the path reverses once.
  const auto f = ubot::motionFeatures(synthetic([&](int b, double t) {
    const double x = 0.2 * (t <= 5 ? t : 10 - t);
    return ubot::BoxPose{kResting + Vec3(x + chainOffset(b), 0, 0), Quat::Identity()};
  }));
  EXPECT_NEAR(f.distance, 0, kExact);
  EXPECT_NEAR(f.path_length, 2.0, kExact);
  EXPECT_NEAR(f.straightness, 0, kExact);
  EXPECT_NEAR(f.path_turns, 0, kExact);      // a reversal has no sense of turning
  EXPECT_NEAR(f.path_steadiness, 0, kExact);
  EXPECT_EQ(ubot::classifyPattern(f), Pattern::None);
}

TEST(MotionFeatures, StandingStillIsNone) {
  const auto f = ubot::motionFeatures(synthetic(rigidChain(kX, kZ, 0, kResting, Vec3::Zero())));
  EXPECT_EQ(f.distance, 0);
  EXPECT_EQ(f.path_length, 0);
  EXPECT_EQ(f.roll_turns, 0);
  EXPECT_EQ(f.heading_turns, 0);
  EXPECT_NEAR(f.height_amplitude, 0, kExact);
  EXPECT_EQ(f.contact_duty, 1);
  EXPECT_NEAR(f.head_tail_min, (kBoxes - 1) * kSpacing, kExact);
  EXPECT_EQ(f.loop_fraction, 0);
  for (const ubot::NamedFeature& n : ubot::namedFeatures(f)) EXPECT_TRUE(std::isfinite(n.value)) << n.name;
  EXPECT_EQ(ubot::classifyPattern(f), Pattern::None);
}

// A travelling wave along a chain lying along x: box b at x_b is displaced
// by A sin(k x_b - w t) along `direction`, while the chain creeps along x.
Motion travellingWave(const Vec3& direction, double amplitude, double wavelength, double hz, double speed) {
  return [=](int b, double t) {
    const double x = chainOffset(b);
    const double s = amplitude * std::sin(2 * kPi * (x / wavelength - hz * t));
    return ubot::BoxPose{kResting + Vec3(x + speed * t, 0, 0) + amplitude * kZ.cwiseProduct(direction) + s * direction,
                         Quat::Identity()};
  };
}

TEST(MotionFeatures, VerticalTravellingWaveIsCaterpillar) {
  const double A = 0.02, wavelength = 1.0, hz = 1.0, speed = 0.05;
  const auto f = ubot::motionFeatures(synthetic(travellingWave(kZ, A, wavelength, hz, speed)));
  // The COG height is A times |mean_b exp(i k x_b)| times a sine at the wave's frequency.
  std::complex<double> m = 0;
  for (int b = 0; b < kBoxes; ++b) m += std::polar(1.0, 2 * kPi * chainOffset(b) / wavelength) / double(kBoxes);
  const double resolution = 1.0 / (kSeconds + 1.0 / ubot::kTrajectoryRate);  // Hz, the DFT's bin width
  EXPECT_NEAR(f.height_frequency, hz, resolution);
  EXPECT_NEAR(f.height_amplitude, A * std::abs(m), 0.02 * A * std::abs(m));
  EXPECT_NEAR(f.lateral_wave, 0, kExact);
  EXPECT_GT(f.vertical_wave, 0.005);
  EXPECT_LT(f.lateral_ratio, 0.01);
  EXPECT_NEAR(f.distance, speed * kSeconds, kExact);
  EXPECT_GT(f.contact_duty, 0.0);
  EXPECT_LT(f.contact_duty, 1.0);  // boxes lift off as the wave passes
  EXPECT_EQ(ubot::classifyPattern(f), Pattern::Caterpillar);
}

TEST(MotionFeatures, HorizontalTravellingWaveIsUndulating) {
  const auto f = ubot::motionFeatures(synthetic(travellingWave(kY, 0.05, 1.0, 1.0, 0.05)));
  EXPECT_GT(f.lateral_wave, 0.01);
  EXPECT_NEAR(f.vertical_wave, 0, kExact);
  EXPECT_NEAR(f.contact_duty, 1.0, kExact);
  EXPECT_EQ(ubot::classifyPattern(f), Pattern::Undulating);
}

TEST(MotionFeatures, ARingHasItsEndsTouching) {
  // Eight boxes around a vertical ring of circumference 8 spacings, rolling two turns.
  const double r = kBoxes * kSpacing / (2 * kPi), turns = 2;
  const auto f = ubot::motionFeatures(synthetic([&](int b, double t) {
    const double turn = 2 * kPi * turns * t / kSeconds;
    const Quat q(Eigen::AngleAxisd(2 * kPi * b / kBoxes + turn, -kY));
    return ubot::BoxPose{Vec3(r * turn, 0, r + kHalf) + q * Vec3(0, 0, -r), q};
  }));
  EXPECT_NEAR(f.head_tail_min, 2 * r * std::sin(kPi / kBoxes), kExact);  // the chord between neighbours
  EXPECT_EQ(f.loop_fraction, 1.0);
  EXPECT_NEAR(f.roll_turns, turns, kExact);
  EXPECT_EQ(ubot::classifyPattern(f), Pattern::RollingLoop);
}

TEST(MotionFeatures, RefusesTooFewSamples) {
  ubot::Trajectory tr = synthetic(rigidChain(kX, kZ, 0, kResting, Vec3::Zero()));
  tr.samples.resize(1);
  EXPECT_THROW(ubot::motionFeatures(tr), std::invalid_argument);
}

TEST(Patterns, NamesCoverTheVocabulary) {
  std::vector<std::string> names;
  for (Pattern p : ubot::allPatterns()) names.push_back(ubot::patternName(p));
  EXPECT_EQ(names, (std::vector<std::string>{"none", "caterpillar", "rolling-loop", "lateral-rolling", "sidewinding",
                                             "circling", "undulating", "other"}));
}

TEST(Patterns, RealGaitAgreesWithTheOracle) {
  const ubot::ModuleDescription d = testing_models::moduleDescription();
  const ubot::FitnessOracle oracle(ubot::buildWorm(d, 8), ubot::ControllerType::Wave,
                                   {d.episode_seconds, d.sample_period});
  const std::vector<double> genes = {-0.3, 1.2, 0.9, 0.4, 0.8, -1.5};
  const auto gaits = ubot::classifyGaits(oracle, genes, 2);
  const auto records = oracle.evaluate(genes, 2);
  ASSERT_EQ(gaits.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    for (const ubot::NamedFeature& n : ubot::namedFeatures(gaits[i].features))
      EXPECT_TRUE(std::isfinite(n.value)) << n.name;
    EXPECT_NEAR(gaits[i].features.distance, records[i].distance, kRoundOff * (1 + records[i].distance));
  }
  // A row's answer is its own: alone it is the same.
  const auto alone = ubot::classifyGaits(oracle, std::span<const double>(genes).subspan(3), 1);
  EXPECT_EQ(alone[0].features.distance, gaits[1].features.distance);
  EXPECT_EQ(alone[0].pattern, gaits[1].pattern);
}

TEST(Patterns, SameBitsWhateverTheThreads) {
  const ubot::ModuleDescription d = testing_models::moduleDescription();
  const ubot::FitnessOracle oracle(ubot::buildWorm(d, 4), ubot::ControllerType::TwoJointWave, {2.0, 1.0});
  std::vector<double> genes;
  for (int i = 0; i < 6; ++i) genes.insert(genes.end(), {0.1 * i - 0.2, 0.5 + 0.1 * i, 0.9 - 0.3 * i, 0.2 * i});
  auto run = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return ubot::classifyGaits(oracle, genes, 6);
  };
  const auto one = run(1), two = run(2);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(one[i].pattern, two[i].pattern);
    EXPECT_EQ(std::memcmp(&one[i].features, &two[i].features, sizeof(ubot::MotionFeatures)), 0) << "gait " << i;
  }
}

TEST(Patterns, BadGenesAreInputErrors) {
  const ubot::ModuleDescription d = testing_models::moduleDescription();
  const ubot::FitnessOracle oracle(ubot::buildWorm(d, 4), ubot::ControllerType::Wave, {1.0, 1.0});
  EXPECT_THROW(ubot::classifyGaits(oracle, std::vector<double>{0, 1}, 1), ubot::InputError);
  EXPECT_THROW(ubot::classifyGaits(oracle, std::vector<double>{0, 9, 0}, 1), ubot::InputError);
}

}  // namespace
