// ubot report and ubot view in a real browser (headless Chromium): every
// plot and the replay drew (data-ready), no script failed (data-errors), and
// in a screenshot none of the drawn areas is blank (docs/report.md, "Tests").
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

// Grey levels (0-255): a drawn chart or scene has edges and fills far above
// this; an empty canvas, or a page's background, is at 0.
constexpr double kMinStdDev = 8.0;
constexpr int kPageWidth = 1200, kPageHeight = 2600;  // CSS px, device scale 1
constexpr int kVirtualMs = 500;  // virtual time before the page is read: it is ready when its scripts end

std::string output(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>/dev/null").c_str(), "r");
  std::string out;
  char buf[65536];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  pclose(p);
  return out;
}

// `virtual_time`: for DOM reads only. Chromium 156's headless shell never
// returns from --screenshot under a virtual-time budget; a screenshot is taken
// after the load event, when the pages have drawn (their scripts are not deferred).
std::string chromium(const std::string& profile, int width, int height, bool virtual_time) {
  // SwiftShader gives WebGL without a GPU; the sandbox needs a non-root user.
  return "timeout 90 " + std::string(UBOT_CHROMIUM) + " --headless --no-sandbox --use-angle=swiftshader "
         "--enable-unsafe-swiftshader --hide-scrollbars --no-first-run --user-data-dir=" + profile +
         " --window-size=" + std::to_string(width) + "," + std::to_string(height) +
         (virtual_time ? " --virtual-time-budget=" + std::to_string(kVirtualMs) : "");
}

struct Body {
  std::string ready, errors;
  nlohmann::json areas;  // id -> [x, y, w, h]
};

// Plain string search, not std::regex: the two pages are read on two threads,
// and libstdc++'s regex compiler fills a shared ctype cache without a lock.
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = tag.find(key);
  if (at == std::string::npos) return "<absent>";
  const std::size_t from = at + key.size(), to = tag.find('"', from);
  if (to == std::string::npos) return "<absent>";
  std::string value = tag.substr(from, to - from);
  for (std::size_t q = value.find("&quot;"); q != std::string::npos; q = value.find("&quot;", q + 1))
    value.replace(q, 6, "\"");
  return value;
}

Body renderedBody(const std::string& url, const std::string& profile, int width, int height) {
  const std::string dom = output(chromium(profile, width, height, true) + " --dump-dom '" + url + "'");
  Body b;
  const std::size_t open = dom.find("<body");
  const std::size_t close = open == std::string::npos ? open : dom.find('>', open);
  if (close == std::string::npos) return {"<no body>", "", nullptr};
  const std::string tag = dom.substr(open, close + 1 - open);
  b.ready = attribute(tag, "data-ready");
  b.errors = attribute(tag, "data-errors");
  const std::string areas = attribute(tag, "data-areas");
  b.areas = nlohmann::json::parse(areas, nullptr, false);
  return b;
}

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

Image readPng(const std::string& path) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  Image out;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return out;
  img.format = PNG_FORMAT_RGB;
  out.rgb.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr)) return {};
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  return out;
}

// Standard deviation of the grey level over a rectangle (clipped to the image).
double greyStdDev(const Image& im, int x0, int y0, int w, int h) {
  double sum = 0, sum2 = 0, n = 0;
  for (int y = std::max(0, y0); y < std::min(im.height, y0 + h); ++y)
    for (int x = std::max(0, x0); x < std::min(im.width, x0 + w); ++x) {
      const unsigned char* p = &im.rgb[3 * (static_cast<std::size_t>(y) * im.width + x)];
      const double g = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
      sum += g;
      sum2 += g * g;
      ++n;
    }
  return n > 1 ? std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n))) : 0.0;
}

// Every area drawn and not blank; and, as a control that the check can
// fail, the empty page below the last area is blank. `dom_hash` "": the
// replay plays while the DOM is read (each software-rendered frame is slow,
// so the report is read paused and the view playing).
void expectDrawn(const std::string& page, const std::string& dir, int width, int height, const std::string& dom_hash) {
  const std::string url = "file://" + page;
  const Body b = renderedBody(url + dom_hash, dir + "/profile-dom", width, height);
  EXPECT_EQ(b.ready, "true") << page;
  EXPECT_EQ(b.errors, "") << page;
  ASSERT_TRUE(b.areas.is_object()) << page;
  fs::create_directories(dir);
  const std::string png = dir + "/" + fs::path(page).stem().string() + ".png";
  fs::remove(png);
  output(chromium(dir + "/profile-shot", width, height, false) + " --screenshot=" + png + " '" + url + "#t=1'");
  const Image im = readPng(png);
  ASSERT_EQ(im.width, width) << png;
  int bottom = 0;
  for (const auto& [id, r] : b.areas.items()) {
    const int x = r[0], y = r[1], w = r[2], h = r[3];
    ASSERT_LT(y + h, height) << id << " is below the screenshot";
    // The replay's upper left holds the text readout: judge the scene below it.
    const int top = id == "replay-view" ? y + h / 4 : y;
    EXPECT_GT(greyStdDev(im, x, top, w, y + h - top), kMinStdDev) << id << " looks blank in " << png;
    bottom = std::max(bottom, y + h);
  }
  if (bottom + 60 < height) {
    EXPECT_LT(greyStdDev(im, 0, bottom + 40, width, height - bottom - 40), 1.0) << png;
  }
}

TEST(ReportBrowser, ReportAndViewDrawWithoutErrors) {
  const std::string dir = fs::absolute(std::string(UBOT_BINARY_DIR) + "/report-browser-test").string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string exp = dir + "/bsb";
  const cli::Result e = cli::run("evolve --robot worm-4 --controller wave --particles 4 --generations 3 --runs 2 "
                                 "--seconds 2 --seed 4 --threads 1 --algorithm bsb-pso --out " + exp);
  ASSERT_EQ(e.code, 0) << e.out;
  const cli::Result r = cli::run("report " + exp + " --out " + dir + "/report.html --threshold 0.3");
  ASSERT_EQ(r.code, 0) << r.out;
  const cli::Result v = cli::run("view --robot worm-4 --controller wave --genes -0.3,1.2,0.9 --seconds 2 --out " + dir +
                                 "/view.html");
  ASSERT_EQ(v.code, 0) << v.out;
  // The two pages in two browsers at once: most of the time is Chromium starting.
  auto report = std::async(std::launch::async, [&] {
    expectDrawn(dir + "/report.html", dir + "/report", kPageWidth, kPageHeight, "#t=0.5");
  });
  expectDrawn(dir + "/view.html", dir + "/view", 1000, 800, "");
  report.get();
}

}  // namespace
