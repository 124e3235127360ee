#include "trajectory_csv.hpp"

#include <charconv>
#include <fstream>
#include <map>
#include <sstream>

#include "search/input_error.hpp"

namespace ubot {

namespace {

constexpr const char* kHeader = "t,body,x,y,z,qw,qx,qy,qz";

double number(const std::string& text, const std::string& where) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) throw InputError(where + ": not a number '" + text + "'");
  return v;
}

// Box poses and the COG from every builder body's pose in W.
TrajectorySample sampleFromBodies(const Robot& r, double t, const std::vector<engine::Pose>& X_Wb) {
  const engine::Model& m = r.model;
  std::vector<engine::Pose> X_WM(m.numBodies());  // model bodies, from any builder body welded into each
  for (std::size_t b = 0; b < m.parts.size(); ++b) X_WM[m.parts[b].body] = X_Wb[b] * m.parts[b].pose.inverse();
  TrajectorySample s;
  s.t = t;
  for (const engine::Box& box : m.boxes) {
    const engine::Pose X = X_WM[box.body] * box.pose;
    s.boxes.push_back({X.p, engine::Quat(X.R).normalized()});
  }
  for (int i = 0; i < m.numBodies(); ++i) s.cog += m.inertia[i].mass * (X_WM[i] * m.inertia[i].com);
  s.cog /= m.total_mass;
  return s;
}

}  // namespace

Trajectory readPoseCsv(const Robot& r, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the trajectory file");
  std::map<std::string, std::size_t> body;
  for (std::size_t b = 0; b < r.body_names.size(); ++b) body[r.body_names[b]] = b;
  Trajectory out;
  for (const engine::Box& b : r.model.boxes) out.half.push_back(b.half);
  out.ground_height = r.model.options.ground_offset;

  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw InputError(path + ": line 1: expected the header " + std::string(kHeader) + " (ubot sim --trajectory)");
  std::vector<engine::Pose> poses(r.body_names.size());
  std::vector<bool> seen(r.body_names.size(), false);
  std::size_t count = 0;
  double t = 0;
  auto finish = [&](const std::string& where) {
    if (count == 0) return;
    if (count != poses.size()) throw InputError(where + ": the sample at t = " + std::to_string(t) + " has " +
                                                std::to_string(count) + " of the robot's " +
                                                std::to_string(poses.size()) + " bodies");
    out.samples.push_back(sampleFromBodies(r, t, poses));
    seen.assign(seen.size(), false);
    count = 0;
  };
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::string where = path + ": line " + std::to_string(n);
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string item; std::getline(ss, item, ',');) f.push_back(item);
    if (f.size() != 9) throw InputError(where + ": expected 9 fields, got " + std::to_string(f.size()));
    const double tk = number(f[0], where);
    if (count > 0 && tk != t) finish(where);
    t = tk;
    const auto b = body.find(f[1]);
    if (b == body.end()) throw InputError(where + ": robot " + r.name + " has no body '" + f[1] + "'");
    if (seen[b->second]) throw InputError(where + ": body '" + f[1] + "' twice at t = " + f[0]);
    engine::Pose X;
    X.p = engine::Vec3(number(f[2], where), number(f[3], where), number(f[4], where));
    const engine::Quat q(number(f[5], where), number(f[6], where), number(f[7], where), number(f[8], where));
    if (!(q.norm() > 0.5)) throw InputError(where + ": the quaternion is not of unit length");
    X.R = q.normalized().toRotationMatrix();
    poses[b->second] = X;
    seen[b->second] = true;
    ++count;
  }
  finish(path + ": end");
  if (out.samples.size() < 2) throw InputError(path + ": fewer than two samples");
  return out;
}

}  // namespace ubot
