#include "gait_view.hpp"

#include "report_figures.hpp"
#include "trajectory_encoding.hpp"
#include "web_page.hpp"

namespace ubot {

nlohmann::json replayJson(const std::string& title, const Trajectory& t, double distance) {
  return {{"title", title}, {"distance", roundedNumber(distance)}, {"trajectory", encodeTrajectory(t)}};
}

namespace {

double netTravel(const Trajectory& t) {
  if (t.samples.empty()) return 0;
  const engine::Vec3 d = t.samples.back().cog - t.samples.front().cog;
  return std::hypot(d.x(), d.y());
}

}  // namespace

std::string gaitViewHtml(const GaitViewInput& g) {
  WebPage p;
  p.title = "ubot view: " + g.title;
  p.libraries = {"three/three.min.js", "three/examples/js/controls/OrbitControls.js"};
  p.scripts = {"replay.js", "view.js"};
  p.styles = {"page.css"};
  p.body = "<header><h1>" + htmlEscape(g.title) + "</h1></header>\n" + webAsset("replay.html");
  p.data = {{"kind", "view"}, {"replays", nlohmann::json::array({replayJson(g.title, g.trajectory, netTravel(g.trajectory))})}};
  return renderPage(p);
}

}  // namespace ubot
