#include "drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "controller.hpp"
#include "svg_geometry.hpp"
#include "xml_text.hpp"

namespace ubot {
namespace {

using engine::Pose;
using engine::Vec3;

using svg::f1;
using svg::hull;
using svg::Point;

// One view: world point -> screen point; `depth` orders drawing (far first).
struct View {
  std::string title;
  int u, v;      // world axes shown right and up
  int depth;     // world axis pointing away from the viewer...
  double sign;   // ...with this sign
  double x0, y0; // screen position of the world point (lo[u], hi[v])
  double lo_u, hi_v, scale;
  Point at(const Vec3& w) const { return {x0 + (w[u] - lo_u) * scale, y0 + (hi_v - w[v]) * scale}; }
  double far(const Vec3& w) const { return sign * w[depth]; }
};

struct Drawer {
  const ModuleDescription& d;
  const Robot& r;
  std::vector<Pose> module;  // world poses at rest
  std::set<std::pair<int, std::string>> docked;
  std::ostringstream svg;

  void boxes(const View& view) {
    struct Item { double far; int m; std::string body; std::vector<Point> poly; };
    std::vector<Item> items;
    for (int m = 0; m < r.modules; ++m)
      for (const std::string& body : d.body_order) {
        const BodySpec& s = d.bodies.at(body);
        if (!s.collides) continue;
        std::vector<Point> corners;
        for (int k = 0; k < 8; ++k) {
          const Vec3 c = engine::boxCorner(0.5 * s.collision_box, k);
          corners.push_back(view.at(module[m] * (s.centre + c)));
        }
        items.push_back({view.far(module[m] * s.centre), m, body, hull(corners)});
      }
    std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.far > b.far; });
    for (const Item& it : items) {
      svg << "<polygon class=\"" << (it.body == d.body_order.front() ? "p00" : "p10") << "\" points=\"";
      for (const Point& p : it.poly) svg << f1(p.x) << ',' << f1(p.y) << ' ';
      svg << "\"><title>module " << it.m << ", " << xml::escape(it.body) << "</title></polygon>\n";
    }
  }

  void faces(const View& view) {
    for (int m = 0; m < r.modules; ++m)
      for (const auto& [name, f] : d.faces) {
        const Vec3 c = module[m] * f.centre;
        const Point p = view.at(c), q = view.at(c + 0.012 * (module[m].R * f.normal));
        const bool dock = docked.count({m, name}) > 0;
        svg << "<g class=\"" << (dock ? "docked" : "free") << "\"><title>module " << m << ", face "
            << xml::escape(name) << (dock ? " (docked)" : " (free)") << "</title><line x1=\"" << f1(p.x) << "\" y1=\""
            << f1(p.y) << "\" x2=\"" << f1(q.x) << "\" y2=\"" << f1(q.y) << "\"/><circle cx=\"" << f1(p.x)
            << "\" cy=\"" << f1(p.y) << "\" r=\"3\"/></g>\n";
      }
  }

  // A joint axis through the module origin: a line, or a ring where it points at the viewer.
  void joints(const View& view) {
    const Configuration& c = r.config;
    for (int m = 0; m < r.modules; ++m)
      for (int k = 0; k < 2; ++k) {
        const JointSpec& js = d.joints.at(d.joint_order[k]);
        const bool loco = k == 0 ? c.modules[m].loco00 : c.modules[m].loco10;
        const std::string cls = std::string(k == 0 ? "j00" : "j10") + (loco ? " loco" : " held");
        const Vec3 o = module[m] * js.through, a = module[m].R * js.axis;
        const Point p = view.at(o - 0.03 * a), q = view.at(o + 0.03 * a);
        svg << "<g class=\"" << cls << "\"><title>module " << m << ", " << d.joint_order[k]
            << (loco ? " (locomotive)" : " (held at 0)") << "</title>";
        if (std::hypot(q.x - p.x, q.y - p.y) < 4)
          svg << "<circle cx=\"" << f1(p.x) << "\" cy=\"" << f1(p.y) << "\" r=\"" << (k == 0 ? 7 : 10) << "\"/>";
        else
          svg << "<line x1=\"" << f1(p.x) << "\" y1=\"" << f1(p.y) << "\" x2=\"" << f1(q.x) << "\" y2=\"" << f1(q.y)
              << "\"/>";
        svg << "</g>\n";
      }
    for (int m = 0; m < r.modules; ++m) {
      const Point p = view.at(module[m].p);
      svg << "<text class=\"num\" x=\"" << f1(p.x) << "\" y=\"" << f1(p.y - 12) << "\">" << m << "</text>\n";
    }
  }
};

}  // namespace

std::string drawSvg(const ModuleDescription& d, const Robot& r) {
  Drawer w{d, r, {}, {}, {}};
  const Pose root{r.rest.quat.toRotationMatrix(), r.rest.p};
  for (const Pose& X : r.config.module_pose) w.module.push_back(root * X);
  for (const Connection& x : r.config.connections) w.docked.insert({x.a, x.a_face}), w.docked.insert({x.b, x.b_face});

  // The extent of every box corner, with a margin for marks and labels.
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const Pose& X : w.module)
    for (const auto& [name, s] : d.bodies)
      if (s.collides)
        for (int k = 0; k < 8; ++k) {
          const Vec3 c = X * (s.centre + engine::boxCorner(0.5 * s.collision_box, k));
          lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
        }
  lo -= Vec3::Constant(0.03), hi += Vec3::Constant(0.03);
  const Vec3 size = hi - lo;
  const double scale = std::min(2000.0, 760.0 / std::max(size.x(), size.y()));  // px per m
  const double pad = 20, head = 66, gap = 40, width = std::max(size.x() * scale + 2 * pad, 560.0);
  View top{"top view (x right, y up)", 0, 1, 2, -1.0, pad, head, lo.x(), hi.y(), scale};
  View side{"side view from -y (x right, z up)", 0, 2, 1, 1.0, pad, head + size.y() * scale + gap, lo.x(), hi.z(), scale};
  const double legend_y = side.y0 + size.z() * scale + 30, height = legend_y + 80;

  std::ostringstream& s = w.svg;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << f1(width) << "\" height=\"" << f1(height)
    << "\" viewBox=\"0 0 " << f1(width) << ' ' << f1(height) << "\">\n"
    << "<style>\n"
    << "  text { font-family: sans-serif; font-size: 13px; fill: #222; }\n"
    << "  .num { font-size: 15px; font-weight: bold; text-anchor: middle; paint-order: stroke; stroke: #fff;"
       " stroke-width: 3px; }\n"
    << "  .p00 { fill: #a9c8ec; stroke: #234; stroke-width: 1; }\n"
    << "  .p10 { fill: #f3c48e; stroke: #234; stroke-width: 1; }\n"
    << "  .docked line, .free line { stroke-width: 2; }\n"
    << "  .docked line { stroke: #1a7f37; } .docked circle { fill: #1a7f37; }\n"
    << "  .free line { stroke: #888; } .free circle { fill: #fff; stroke: #888; stroke-width: 1.5; }\n"
    << "  .j00 line, .j00 circle, .j10 line, .j10 circle { fill: none; stroke-width: 3; }\n"
    << "  .j00.loco line, .j00.loco circle { stroke: #d1242f; }\n"
    << "  .j10.loco line, .j10.loco circle { stroke: #6639ba; }\n"
    << "  .held line, .held circle { stroke: #999; stroke-width: 1.5; stroke-dasharray: 3 2; }\n"
    << "</style>\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << pad << "\" y=\"20\" style=\"font-size:16px;font-weight:bold\">" << xml::escape(r.name)
    << "</text>\n<text x=\"" << pad << "\" y=\"36\">" << r.modules << (r.modules == 1 ? " module" : " modules")
    << ", controller " << controllerName(r.config.controller) << ", zero pose at rest; grid 0.1 m</text>\n";
  for (const View* v : {&top, &side}) {
    const double h = (v == &top ? size.y() : size.z()) * scale;
    s << "<text x=\"" << pad << "\" y=\"" << f1(v->y0 - 8) << "\">" << v->title << "</text>\n";
    s << "<rect x=\"" << f1(v->x0) << "\" y=\"" << f1(v->y0) << "\" width=\"" << f1(size.x() * scale)
      << "\" height=\"" << f1(h) << "\" fill=\"none\" stroke=\"#ddd\"/>\n";
    for (double g = std::ceil(lo.x() * 10) / 10; g <= hi.x(); g += 0.1) {
      const double x = v->x0 + (g - lo.x()) * scale;
      s << "<line x1=\"" << f1(x) << "\" y1=\"" << f1(v->y0) << "\" x2=\"" << f1(x) << "\" y2=\"" << f1(v->y0 + h)
        << "\" stroke=\"#eee\"/>\n";
    }
    if (v == &side && lo.z() <= 0) {  // the ground
      const double y = v->y0 + hi.z() * scale;
      s << "<line x1=\"" << f1(v->x0) << "\" y1=\"" << f1(y) << "\" x2=\"" << f1(v->x0 + size.x() * scale)
        << "\" y2=\"" << f1(y) << "\" stroke=\"#795\" stroke-width=\"2\"/>\n";
    }
    w.boxes(*v);
    w.faces(*v);
    w.joints(*v);
  }
  // Legend.
  const double y = legend_y;
  s << "<polygon class=\"p00\" points=\"" << pad << ',' << y << ' ' << pad + 16 << ',' << y << ' ' << pad + 16 << ','
    << y + 12 << ' ' << pad << ',' << y + 12 << "\"/><text x=\"" << pad + 22 << "\" y=\"" << y + 11 << "\">P00</text>\n"
    << "<polygon class=\"p10\" points=\"" << pad + 70 << ',' << y << ' ' << pad + 86 << ',' << y << ' ' << pad + 86
    << ',' << y + 12 << ' ' << pad + 70 << ',' << y + 12 << "\"/><text x=\"" << pad + 92 << "\" y=\"" << y + 11
    << "\">P10</text>\n"
    << "<g class=\"docked\"><circle cx=\"" << pad + 148 << "\" cy=\"" << y + 6 << "\" r=\"3\"/></g><text x=\""
    << pad + 156 << "\" y=\"" << y + 11 << "\">docked face</text>\n"
    << "<g class=\"free\"><circle cx=\"" << pad + 258 << "\" cy=\"" << y + 6 << "\" r=\"3\"/></g><text x=\""
    << pad + 266 << "\" y=\"" << y + 11 << "\">free face (tick: outward normal)</text>\n"
    << "<g class=\"j00 loco\"><line x1=\"" << pad << "\" y1=\"" << y + 36 << "\" x2=\"" << pad + 20 << "\" y2=\""
    << y + 36 << "\"/></g><text x=\"" << pad + 26 << "\" y=\"" << y + 41 << "\">J00 axis, locomotive</text>\n"
    << "<g class=\"j10 loco\"><line x1=\"" << pad + 180 << "\" y1=\"" << y + 36 << "\" x2=\"" << pad + 200
    << "\" y2=\"" << y + 36 << "\"/></g><text x=\"" << pad + 206 << "\" y=\"" << y + 41
    << "\">J10 axis, locomotive</text>\n"
    << "<g class=\"j00 held\"><line x1=\"" << pad + 360 << "\" y1=\"" << y + 36 << "\" x2=\"" << pad + 380
    << "\" y2=\"" << y + 36 << "\"/></g><text x=\"" << pad + 386 << "\" y=\"" << y + 41
    << "\">held at 0</text>\n"
    << "<text x=\"" << pad << "\" y=\"" << y + 66
    << "\">A ring is an axis pointing at the viewer (small: J00, large: J10); numbers are module numbers.</text>\n"
    << "</svg>\n";
  return s.str();
}

}  // namespace ubot
