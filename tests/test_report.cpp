// The pieces of the report pages: the trajectory encoding, the page's
// script safety, the 95 % band, and reading back ubot sim's poses.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ubot/catalogue.hpp"
#include "ubot/module_description.hpp"
#include "ubot/report_figures.hpp"
#include "ubot/trajectory_csv.hpp"
#include "ubot/trajectory_encoding.hpp"
#include "ubot/web_page.hpp"

namespace {

using ubot::Trajectory;

// A box sliding along x and spinning about z, sampled at 50 Hz for 2 s.
Trajectory spinningBox() {
  Trajectory t;
  t.half = {engine::Vec3(0.04, 0.04, 0.04)};
  for (int k = 0; k <= 100; ++k) {
    ubot::TrajectorySample s;
    s.t = k / 50.0;
    const double angle = 3.0 * s.t;  // rad; passes π, where w changes sign
    s.boxes.push_back({engine::Vec3(0.7 * s.t, -0.2, 0.04),
                       engine::Quat(Eigen::AngleAxisd(angle, engine::Vec3::UnitZ()))});
    s.cog = s.boxes[0].p;
    t.samples.push_back(s);
  }
  return t;
}

TEST(Base64, KnownVectors) {
  EXPECT_EQ(ubot::base64Encode(""), "");
  EXPECT_EQ(ubot::base64Encode("M"), "TQ==");
  EXPECT_EQ(ubot::base64Encode("Ma"), "TWE=");
  EXPECT_EQ(ubot::base64Encode("Man"), "TWFu");
  EXPECT_EQ(ubot::base64Decode("TWFuTWE="), "ManMa");
  std::string all;
  for (int c = 0; c < 256; ++c) all.push_back(static_cast<char>(c));
  EXPECT_EQ(ubot::base64Decode(ubot::base64Encode(all)), all);
}

TEST(TrajectoryEncoding, ResamplesTo25HzAndRoundTripsWithinTheQuantum) {
  const Trajectory t = spinningBox();
  const nlohmann::json e = ubot::encodeTrajectory(t);
  EXPECT_EQ(e["rate"].get<double>(), 25.0);
  ASSERT_EQ(e["samples"].get<std::size_t>(), 51u);  // every second of 101
  const double unit = e["unit"].get<double>();
  const Trajectory d = ubot::decodeTrajectory(e);
  ASSERT_EQ(d.samples.size(), 51u);
  for (std::size_t k = 0; k < d.samples.size(); ++k) {
    const ubot::TrajectorySample& a = t.samples[2 * k];
    const ubot::TrajectorySample& b = d.samples[k];
    EXPECT_DOUBLE_EQ(b.t, a.t);
    EXPECT_LE((b.boxes[0].p - a.boxes[0].p).cwiseAbs().maxCoeff(), unit / 2 + 1e-15);
    EXPECT_LE((b.cog - a.cog).cwiseAbs().maxCoeff(), unit / 2 + 1e-15);
    // q and -q are the same rotation: compare the rotations.
    EXPECT_LT(b.boxes[0].q.angularDistance(a.boxes[0].q), 1e-4) << k;
  }
}

TEST(TrajectoryEncoding, SameInputSameBytes) {
  EXPECT_EQ(ubot::encodeTrajectory(spinningBox()).dump(), ubot::encodeTrajectory(spinningBox()).dump());
}

TEST(WebPage, ScriptEndTagsAreEscaped) {
  EXPECT_EQ(ubot::scriptSafe("a</script>b</SCRIPT>c</div>"), "a<\\/script>b<\\/SCRIPT>c</div>");
  EXPECT_EQ(ubot::htmlEscape("<a & \"b\">"), "&lt;a &amp; &quot;b&quot;&gt;");
}

TEST(ReportFigures, ConfidenceBandMatchesR) {
  // R: qt(0.975, 4) * sd(1:5) / sqrt(5) = 1.963243
  const std::vector<double> x = {1, 2, 3, 4, 5};
  EXPECT_NEAR(ubot::meanConfidence95(x), 1.963243, 1e-6);
  EXPECT_TRUE(std::isnan(ubot::meanConfidence95(std::vector<double>{1})));
  EXPECT_EQ(ubot::roundedNumber(1.23456).get<double>(), 1.2346);
  EXPECT_TRUE(ubot::roundedNumber(-INFINITY).is_null());
}

// ubot sim --trajectory writes builder bodies' poses; read back as boxes they
// must be the box poses sampleTrajectory takes from the kinematics directly.
TEST(PoseCsv, BodyPosesGiveTheBoxPosesOfTheSimulation) {
  const ubot::ModuleDescription d = ubot::loadModuleDescription(ubot::defaultModuleFile());
  const ubot::Robot r = ubot::buildNamedRobot(d, "worm-4");
  const std::vector<double> genes = {-0.3, 1.2, 0.9};
  const std::string csv = std::string(UBOT_BINARY_DIR) + "/report-pose-test.csv";
  const std::string cmd = std::string(UBOT_BINARY_DIR) +
                          "/tools/ubot sim --robot worm-4 --controller wave --genes -0.3,1.2,0.9 --seconds 1 "
                          "--trajectory " + csv + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Trajectory read = ubot::readPoseCsv(r, csv);
  const Trajectory sim = ubot::sampleTrajectory(r, ubot::ControllerType::Wave, genes.data(), {1.0, d.sample_period});
  ASSERT_EQ(read.samples.size(), sim.samples.size());
  constexpr double kPrinted = 1e-6;  // m and rad: the CSV's 9 significant digits
  for (std::size_t k = 0; k < sim.samples.size(); ++k) {
    EXPECT_NEAR(read.samples[k].t, sim.samples[k].t, 1e-9);
    EXPECT_LT((read.samples[k].cog - sim.samples[k].cog).norm(), kPrinted);
    for (std::size_t b = 0; b < sim.half.size(); ++b) {
      EXPECT_LT((read.samples[k].boxes[b].p - sim.samples[k].boxes[b].p).norm(), kPrinted) << k << " " << b;
      EXPECT_LT(read.samples[k].boxes[b].q.angularDistance(sim.samples[k].boxes[b].q), kPrinted);
    }
  }
}

}  // namespace
