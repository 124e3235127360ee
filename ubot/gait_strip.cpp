#include "gait_strip.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "search/input_error.hpp"
#include "svg_geometry.hpp"
#include "xml_text.hpp"

namespace ubot {
namespace {

using engine::Vec3;
using svg::f1;
using svg::Point;

constexpr double kGridStep = 0.1;  // m between ground grid lines
constexpr double kLabelPx = 16;    // height of a row's caption

// The travel frame: d along the net COG travel (world x when the robot
// stays put), l = z × d to its left.
struct Frame {
  Vec3 d, l, z{0, 0, 1};
};

Frame travelFrame(const Trajectory& t) {
  Vec3 d = t.samples.back().cog - t.samples.front().cog;
  d.z() = 0;
  Frame f;
  f.d = d.norm() > 1e-6 ? Vec3(d / d.norm()) : Vec3(1, 0, 0);
  f.l = f.z.cross(f.d);
  return f;
}

// A view: screen right and up as world directions, and the direction
// towards the viewer (nearer boxes drawn last).
struct View {
  const char* name;
  Vec3 right, up, towards;
  bool on_ground;  // up is z: the ground is a line at the panel's foot
};

std::string colour(std::size_t box, std::size_t boxes) {
  const double s = boxes > 1 ? static_cast<double>(box) / static_cast<double>(boxes - 1) : 0.0;
  const int r = static_cast<int>(std::lround(220 * (1 - s) + 40 * s));
  const int g = static_cast<int>(std::lround(60 + 60 * std::sin(M_PI * s)));
  const int b = static_cast<int>(std::lround(40 * (1 - s) + 220 * s));
  return "rgb(" + std::to_string(r) + "," + std::to_string(g) + "," + std::to_string(b) + ")";
}

// Pixels per metre, one scale for every view and instant: the robot's widest
// reach from its COG and its highest corner over the episode fit a panel.
double scaleFor(const Trajectory& t, const StripOptions& o) {
  double reach = 0.05, height = 0.05;
  for (const TrajectorySample& s : t.samples)
    for (std::size_t b = 0; b < s.boxes.size(); ++b) {
      const Vec3 corner_reach = (s.boxes[b].q.toRotationMatrix().cwiseAbs() * t.half[b]);
      const Vec3 off = s.boxes[b].p - s.cog;
      reach = std::max(reach, std::hypot(off.x(), off.y()) + corner_reach.head<2>().norm());
      height = std::max(height, s.boxes[b].p.z() + corner_reach.z() - t.ground_height);
    }
  const double usable = o.panel_px - 12;
  return std::min(usable / (2 * reach), (usable - 4) / height);
}

void drawInstant(std::ostringstream& out, const Trajectory& t, const TrajectorySample& s, const View& v, double x0,
                 double y0, double size, double scale) {
  const Vec3 centre = s.cog;
  const double foot = y0 + size - 6;
  auto at = [&](const Vec3& w) {
    const double sx = x0 + size / 2 + (w - centre).dot(v.right) * scale;
    const double sy = v.on_ground ? foot - (w.z() - t.ground_height) * scale
                                  : y0 + size / 2 - (w - centre).dot(v.up) * scale;
    return Point{sx, sy};
  };
  out << "<g clip-path=\"url(#p" << static_cast<long>(x0) << "_" << static_cast<long>(y0) << ")\">\n";
  // Grid fixed to the ground, so travel shows as the grid sliding by.
  const double half = size / 2 / scale + kGridStep;
  const double c_right = centre.dot(v.right);
  for (double g = std::floor((c_right - half) / kGridStep) * kGridStep; g <= c_right + half; g += kGridStep) {
    const double sx = x0 + size / 2 + (g - c_right) * scale;
    out << "<line class=\"grid\" x1=\"" << f1(sx) << "\" y1=\"" << f1(v.on_ground ? foot : y0) << "\" x2=\"" << f1(sx)
        << "\" y2=\"" << f1(v.on_ground ? foot + 5 : y0 + size) << "\"/>";
  }
  if (!v.on_ground) {
    const double c_up = centre.dot(v.up);
    for (double g = std::floor((c_up - half) / kGridStep) * kGridStep; g <= c_up + half; g += kGridStep) {
      const double sy = y0 + size / 2 - (g - c_up) * scale;
      out << "<line class=\"grid\" x1=\"" << f1(x0) << "\" y1=\"" << f1(sy) << "\" x2=\"" << f1(x0 + size)
          << "\" y2=\"" << f1(sy) << "\"/>";
    }
  } else {
    out << "<line class=\"ground\" x1=\"" << f1(x0) << "\" y1=\"" << f1(foot) << "\" x2=\"" << f1(x0 + size)
        << "\" y2=\"" << f1(foot) << "\"/>";
  }
  out << "\n";
  std::vector<std::size_t> order(s.boxes.size());
  for (std::size_t b = 0; b < order.size(); ++b) order[b] = b;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return s.boxes[a].p.dot(v.towards) < s.boxes[b].p.dot(v.towards);
  });
  for (std::size_t b : order) {
    const auto R = s.boxes[b].q.toRotationMatrix();
    const Vec3& h = t.half[b];
    std::vector<Point> corners;
    for (int i = 0; i < 8; ++i)
      corners.push_back(at(s.boxes[b].p + R * Vec3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                                  (i & 4) ? h.z() : -h.z())));
    out << "<polygon fill=\"" << colour(b, s.boxes.size()) << "\" points=\"";
    for (const Point& p : svg::hull(corners)) out << f1(p.x) << ',' << f1(p.y) << ' ';
    out << "\"/>";
    // The face that pointed up at t = 0: R_b R_b0ᵀ z, at the face centre.
    const Vec3 up0 = R * (t.samples.front().boxes[b].q.toRotationMatrix().transpose() * Vec3(0, 0, 1));
    const Vec3 local = R.transpose() * up0;
    const Point dot = at(s.boxes[b].p + up0 * std::abs(local.dot(h)));
    if (up0.dot(v.towards) > -0.2)  // hidden behind its own box otherwise
      out << "<circle class=\"up\" cx=\"" << f1(dot.x) << "\" cy=\"" << f1(dot.y) << "\" r=\"2.2\"/>";
  }
  const Point c = at(centre);
  out << "<path class=\"cog\" d=\"M" << f1(c.x - 4) << ',' << f1(c.y) << "h8M" << f1(c.x) << ',' << f1(c.y - 4)
      << "v8\"/>\n</g>\n";
}

void drawPath(std::ostringstream& out, const Trajectory& t, const Frame& f, double x0, double y0, double size) {
  double lo_d = 0, hi_d = 0, lo_l = 0, hi_l = 0;
  const Vec3 start = t.samples.front().cog;
  for (const TrajectorySample& s : t.samples) {
    const Vec3 r = s.cog - start;
    lo_d = std::min(lo_d, r.dot(f.d));
    hi_d = std::max(hi_d, r.dot(f.d));
    lo_l = std::min(lo_l, r.dot(f.l));
    hi_l = std::max(hi_l, r.dot(f.l));
  }
  const double span = std::max({hi_d - lo_d, hi_l - lo_l, 0.2});
  const double scale = (size - 30) / span;
  const double mid_d = (lo_d + hi_d) / 2, mid_l = (lo_l + hi_l) / 2;
  auto at = [&](const Vec3& w) {
    const Vec3 r = w - start;
    return Point{x0 + size / 2 + (r.dot(f.d) - mid_d) * scale, y0 + size / 2 - (r.dot(f.l) - mid_l) * scale};
  };
  out << "<polyline class=\"trail\" points=\"";
  for (const TrajectorySample& s : t.samples) {
    const Point p = at(s.cog);
    out << f1(p.x) << ',' << f1(p.y) << ' ';
  }
  out << "\"/>\n";
  const Point a = at(t.samples.front().cog), b = at(t.samples.back().cog);
  out << "<circle class=\"start\" cx=\"" << f1(a.x) << "\" cy=\"" << f1(a.y) << "\" r=\"4\"/><circle class=\"end\" cx=\""
      << f1(b.x) << "\" cy=\"" << f1(b.y) << "\" r=\"4\"/>\n";
  // Scale bar: the largest of 1 m .. 1 cm (1-2-5 steps) that fits in a third of the panel.
  double bar = 0.01;
  for (double c : {1.0, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01})
    if (c * scale <= size / 3) {
      bar = c;
      break;
    }
  const double by = y0 + size - 8;
  out << "<line class=\"bar\" x1=\"" << f1(x0 + 8) << "\" y1=\"" << f1(by) << "\" x2=\"" << f1(x0 + 8 + bar * scale)
      << "\" y2=\"" << f1(by) << "\"/><text x=\"" << f1(x0 + 12 + bar * scale) << "\" y=\"" << f1(by + 4) << "\">"
      << bar << " m</text>\n";
}

}  // namespace

std::string drawGaitStripSvg(const Trajectory& t, const StripOptions& o) {
  if (t.samples.size() < 2 || t.samples.front().boxes.size() != t.half.size())
    throw InputError("gait strip: the trajectory has no samples or its boxes do not match their sizes");
  const Frame f = travelFrame(t);
  const View views[] = {{"from above", f.d, f.l, f.z, false},
                        {"from the right of the travel", f.d, f.z, -f.l, true},
                        {"from ahead", -f.l, f.z, f.d, true}};
  const int frames = std::max(1, o.frames);
  const double size = o.panel_px;
  const double scale = scaleFor(t, o);
  const double top = 30, width = frames * size + size * 1.6 + 20;
  constexpr int kRows = 5;
  const double height = top + kRows * (size + kLabelPx) + 10;
  const double duration = t.samples.back().t - t.samples.front().t;
  const Vec3 travel = t.samples.back().cog - t.samples.front().cog;

  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << f1(width) << "\" height=\"" << f1(height)
      << "\" viewBox=\"0 0 " << f1(width) << ' ' << f1(height) << "\">\n<style>"
      << "text{font:12px sans-serif;fill:#222} .grid{stroke:#ccc;stroke-width:1} .ground{stroke:#555;stroke-width:1.5}"
      << " polygon{stroke:#222;stroke-width:0.8;fill-opacity:0.92} .up{fill:#000} .cog{stroke:#0a0;stroke-width:1.5}"
      << " .trail{fill:none;stroke:#0a0;stroke-width:1.5} .start{fill:#fff;stroke:#000} .end{fill:#000}"
      << " .bar{stroke:#000;stroke-width:2} .frame{fill:none;stroke:#999}</style>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n<defs>";
  for (int row = 0; row < kRows; ++row)
    for (int k = 0; k < frames; ++k) {
      const double x0 = 10 + k * size, y0 = top + row * (size + kLabelPx) + kLabelPx;
      out << "<clipPath id=\"p" << static_cast<long>(x0) << "_" << static_cast<long>(y0) << "\"><rect x=\"" << f1(x0)
          << "\" y=\"" << f1(y0) << "\" width=\"" << f1(size) << "\" height=\"" << f1(size) << "\"/></clipPath>";
    }
  char travelled[64];
  std::snprintf(travelled, sizeof travelled, "net travel %.2f m in %.1f s — ", travel.head<2>().norm(), duration);
  out << "</defs>\n<text x=\"10\" y=\"18\">" << travelled << xml::escape(o.title) << "</text>\n";
  // Rows 0-2 span the episode; rows 3-4 (above, right) its last
  // close_seconds, where a body wave's shape and direction show.
  const double close = std::min(o.close_seconds, duration);
  for (int row = 0; row < kRows; ++row) {
    const bool whole = row < 3;
    const View& view = views[whole ? row : row - 3];
    const double y0 = top + row * (size + kLabelPx);
    const double from = whole ? 0.0 : duration - close, span = whole ? duration : close;
    char caption[96];
    std::snprintf(caption, sizeof caption, "%s, the last %.1f s, from t %.1f s", view.name, close, from);
    out << "<text x=\"10\" y=\"" << f1(y0 + 12) << "\">" << (whole ? view.name : caption) << "</text>\n";
    for (int k = 0; k < frames; ++k) {
      const double when = from + (frames == 1 ? 0.0 : span * k / (frames - 1));
      const auto index = static_cast<std::size_t>(std::lround(when / duration * (t.samples.size() - 1)));
      const TrajectorySample& s = t.samples[std::min(index, t.samples.size() - 1)];
      const double x0 = 10 + k * size;
      drawInstant(out, t, s, view, x0, y0 + kLabelPx, size, scale);
      out << "<rect class=\"frame\" x=\"" << f1(x0) << "\" y=\"" << f1(y0 + kLabelPx) << "\" width=\"" << f1(size)
          << "\" height=\"" << f1(size) << "\"/>";
      if (row == 0 || (row == 3 && k > 1))  // row 3's first instant is in its caption
        out << "<text text-anchor=\"end\" x=\"" << f1(x0 + size - 4) << "\" y=\"" << f1(y0 + 12) << "\">t "
            << f1(s.t) << " s</text>";
      out << "\n";
    }
  }
  const double px = 20 + frames * size, pw = size * 1.6 - 10;
  out << "<text x=\"" << f1(px) << "\" y=\"" << f1(top + 12) << "\">COG path from above (o start, • end)</text>\n"
      << "<rect class=\"frame\" x=\"" << f1(px) << "\" y=\"" << f1(top + kLabelPx) << "\" width=\"" << f1(pw)
      << "\" height=\"" << f1(pw) << "\"/>\n";
  drawPath(out, t, f, px, top + kLabelPx, pw);
  out << "</svg>\n";
  return out.str();
}

}  // namespace ubot
