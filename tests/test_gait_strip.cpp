// The snapshot strip a person labels gaits from: every box drawn in every
// view of every instant, the travel printed, no classification shown; and the
// SVG that `ubot classify --strip` writes renders in a real SVG renderer
// (rsvg-convert, Debian's librsvg2-bin) to a PNG of its stated size.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "cli_runner.hpp"
#include "ubot/gait_strip.hpp"
#include "ubot/patterns.hpp"

namespace ubot {
namespace {

std::size_t count(const std::string& s, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = s.find(part); at != std::string::npos; at = s.find(part, at + 1)) ++n;
  return n;
}

// Two boxes sliding 1 m along x in 2 s, one of them turning about x.
Trajectory slidingPair() {
  Trajectory t;
  t.half = {engine::Vec3(0.05, 0.04, 0.04), engine::Vec3(0.05, 0.04, 0.04)};
  for (int k = 0; k <= 100; ++k) {
    TrajectorySample s;
    s.t = k * 0.02;
    const double x = k / 100.0;
    s.boxes.push_back({engine::Vec3(x, 0, 0.04), engine::Quat::Identity()});
    s.boxes.push_back({engine::Vec3(x + 0.1, 0, 0.04),
                       engine::Quat(Eigen::AngleAxisd(0.03 * k, engine::Vec3::UnitX()))});
    s.cog = meanBoxCentre(s);
    t.samples.push_back(s);
  }
  return t;
}

TEST(GaitStrip, EveryBoxInEveryViewAndInstantAndNoClassShown) {
  StripOptions o;
  o.frames = 6;
  o.title = "pair";
  const std::string svg = drawGaitStripSvg(slidingPair(), o);
  EXPECT_EQ(count(svg, "<polygon"), 2u * 6u * 5u);  // boxes x instants x rows
  EXPECT_NE(svg.find("net travel 1.00 m in 2.0 s"), std::string::npos);
  EXPECT_EQ(count(svg, "<svg"), 1u);
  EXPECT_EQ(count(svg, "</svg>"), 1u);
  for (Pattern p : allPatterns()) EXPECT_EQ(svg.find(">" + patternName(p)), std::string::npos) << patternName(p);
  Trajectory one = slidingPair();
  one.samples.resize(1);
  EXPECT_THROW(drawGaitStripSvg(one, o), InputError);
}

TEST(GaitStrip, ClassifyWritesAStripThatRsvgRendersAtItsSize) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(UBOT_BINARY_DIR) / "strip-tests";
  fs::create_directories(dir);
  const std::string svg = (dir / "wave.svg").string(), png = (dir / "wave.png").string();
  fs::remove(png);
  const cli::Result r = cli::run("classify --robot worm-4 --controller wave --genes 0.1,1.0,0.9 --seconds 2 --strip " + svg);
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex("width=\"([0-9.]+)\" height=\"([0-9.]+)\"")));
  ASSERT_EQ(std::system(("rsvg-convert '" + svg + "' -o '" + png + "'").c_str()), 0) << "rsvg-convert failed";
  std::ifstream image(png, std::ios::binary);
  unsigned char head[24] = {};
  image.read(reinterpret_cast<char*>(head), sizeof head);
  ASSERT_EQ(std::string(reinterpret_cast<char*>(head) + 1, 3), "PNG");
  const auto be32 = [&](int at) { return (head[at] << 24) | (head[at + 1] << 16) | (head[at + 2] << 8) | head[at + 3]; };
  EXPECT_EQ(be32(16), static_cast<int>(std::lround(std::stod(m[1]))));  // IHDR width
  EXPECT_EQ(be32(20), static_cast<int>(std::lround(std::stod(m[2]))));  // IHDR height
}

}  // namespace
}  // namespace ubot
