// The checks of a configuration that need more than one field: faces used
// once, a tree of connections in one piece, no overlap in the zero pose, and
// a controller that fits.
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <tuple>

#include "configuration.hpp"
#include "controller_expression.hpp"
#include "robot.hpp"

namespace ubot {
namespace {

using engine::Mat3;
using engine::Pose;
using engine::Vec3;

// Docked faces touch exactly; anything deeper than this is an overlap.
constexpr double kOverlapTolerance = 1e-6;  // m

struct Checker {
  const ModuleDescription& d;
  Configuration& c;

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError((c.file.empty() ? c.name : c.file) + ": field '" + field + "': " + what);
  }
  static std::string conn(std::size_t k) { return "connections[" + std::to_string(k) + "]"; }

  void facesOnce() const {
    std::map<std::pair<int, std::string>, std::string> used;  // (module, face) -> field that uses it
    for (std::size_t k = 0; k < c.connections.size(); ++k) {
      const Connection& x = c.connections[k];
      for (const auto& [m, face, side] : {std::tuple{x.a, x.a_face, "a_face"}, std::tuple{x.b, x.b_face, "b_face"}}) {
        const std::string field = conn(k) + "." + side;
        const auto [it, fresh] = used.emplace(std::pair{m, face}, field);
        if (!fresh)
          fail(field, "face " + face + " of module " + std::to_string(m) + " is already used by " + it->second +
                          "; a face docks to one face only, so choose another of module " + std::to_string(m) +
                          "'s faces");
      }
    }
  }

  // The modules on the path from `from` to `to` over connections [0, upto).
  std::vector<int> path(int from, int to, std::size_t upto) const {
    std::vector<int> prev(c.modules.size(), -1);
    std::deque<int> todo{from};
    prev[from] = from;
    while (!todo.empty()) {
      const int m = todo.front();
      todo.pop_front();
      for (std::size_t k = 0; k < upto; ++k) {
        const Connection& x = c.connections[k];
        const int other = x.a == m ? x.b : x.b == m ? x.a : -1;
        if (other < 0 || prev[other] >= 0) continue;
        prev[other] = m;
        todo.push_back(other);
      }
    }
    std::vector<int> p{to};
    while (p.back() != from) p.push_back(prev[p.back()]);
    return p;
  }

  void noLoop() const {
    std::vector<int> root(c.modules.size());
    for (std::size_t m = 0; m < root.size(); ++m) root[m] = static_cast<int>(m);
    auto find = [&](int m) {
      while (root[m] != m) m = root[m] = root[root[m]];
      return m;
    };
    for (std::size_t k = 0; k < c.connections.size(); ++k) {
      const Connection& x = c.connections[k];
      if (find(x.a) != find(x.b)) {
        root[find(x.a)] = find(x.b);
        continue;
      }
      std::string loop;
      for (int m : path(x.b, x.a, k)) loop += std::to_string(m) + " - ";
      loop += std::to_string(x.a);
      fail(conn(k), "closes a loop of connections (modules " + loop +
                        "); the engine simulates trees only and cannot simulate a closed loop: remove one "
                        "connection of the loop");
    }
  }

  // Module poses in module 0's frame, breadth first; placed_by[m] is the
  // connection that placed module m.
  std::vector<int> place() const {
    const int n = static_cast<int>(c.modules.size());
    std::vector<int> placed_by(n, -2);
    c.module_pose.assign(n, Pose{});
    placed_by[0] = -1;
    std::deque<int> todo{0};
    while (!todo.empty()) {
      const int m = todo.front();
      todo.pop_front();
      for (std::size_t k = 0; k < c.connections.size(); ++k) {
        const Connection& x = c.connections[k];
        if (x.a != m && x.b != m) continue;
        const int other = x.a == m ? x.b : x.a;
        if (placed_by[other] != -2) continue;
        const Pose X_ab = dockedPose(d.faces.at(x.a_face), d.faces.at(x.b_face), x.turn_deg);
        c.module_pose[other] = c.module_pose[m] * (x.a == m ? X_ab : X_ab.inverse());
        placed_by[other] = static_cast<int>(k);
        todo.push_back(other);
      }
    }
    std::string lost;
    for (int m = 0; m < n; ++m)
      if (placed_by[m] == -2) lost += (lost.empty() ? "" : ", ") + std::to_string(m);
    if (!lost.empty())
      fail("connections", "the robot is in several pieces: module(s) " + lost +
                              " are not connected to module 0; add connections so that every module is reached");
    return placed_by;
  }

  struct WorldBox {
    int module;
    std::string body;
    Pose pose;
    Vec3 half;
  };

  // How deep two boxes overlap along their least-overlapping separating axis
  // (the 15 axes of the separating-axis test); < 0 when they are apart.
  static double overlapDepth(const WorldBox& A, const WorldBox& B) {
    std::vector<Vec3> axes;
    for (int i = 0; i < 3; ++i) axes.push_back(A.pose.R.col(i)), axes.push_back(B.pose.R.col(i));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const Vec3 L = A.pose.R.col(i).cross(B.pose.R.col(j));
        if (L.norm() > 1e-9) axes.push_back(L.normalized());
      }
    const Vec3 t = B.pose.p - A.pose.p;
    double depth = INFINITY;
    for (const Vec3& L : axes) {
      double ra = 0, rb = 0;
      for (int k = 0; k < 3; ++k)
        ra += A.half[k] * std::abs(L.dot(A.pose.R.col(k))), rb += B.half[k] * std::abs(L.dot(B.pose.R.col(k)));
      depth = std::min(depth, ra + rb - std::abs(L.dot(t)));
    }
    return depth;
  }

  void noOverlap(const std::vector<int>& placed_by) const {
    std::vector<WorldBox> boxes;
    for (int m = 0; m < static_cast<int>(c.modules.size()); ++m)
      for (const std::string& body : d.body_order) {
        const BodySpec& s = d.bodies.at(body);
        if (s.collides) boxes.push_back({m, body, c.module_pose[m] * Pose{Mat3::Identity(), s.centre}, 0.5 * s.collision_box});
      }
    for (std::size_t i = 0; i < boxes.size(); ++i)
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        const WorldBox &A = boxes[i], &B = boxes[j];
        if (A.module == B.module) continue;
        const double depth = overlapDepth(A, B);
        if (depth <= kOverlapTolerance) continue;
        // Blame the connection that placed the later of the two modules.
        const WorldBox& late = placed_by[A.module] > placed_by[B.module] ? A : B;
        const WorldBox& early = &late == &A ? B : A;
        char mm[32];
        std::snprintf(mm, sizeof mm, "%.1f mm", depth * 1000);
        fail(conn(placed_by[late.module]),
             "places module " + std::to_string(late.module) + " so that its " + late.body + " overlaps module " +
                 std::to_string(early.module) + "'s " + early.body + " by " + mm +
                 " in the zero pose; choose other faces or another turn (faces may touch, boxes may not overlap)");
      }
  }
};

}  // namespace

std::string controllerMismatch(const Configuration& c, const Controller& type) {
  bool any00 = false, any10 = false;
  for (const ConfigModule& m : c.modules) any00 = any00 || m.loco00, any10 = any10 || m.loco10;
  if (!any00) return "no module has a locomotive joint, so no controller can move the robot; make J00 of some module locomotive";
  if (type.isExpression()) {
    std::string why;
    type.expression()->drivenBy(c, &why);
    return why;
  }
  if (type.type() == ControllerType::TwoJointWave && !any10)
    return "two-joint-wave (eq. 10) drives J00 and J10, but no module has a locomotive J10; allowed here: "
           "independent, wave (or make J10 of some modules locomotive)";
  return "";
}

void checkConfiguration(const ModuleDescription& d, Configuration& c) {
  const Checker ck{d, c};
  ck.facesOnce();
  ck.noLoop();
  ck.noOverlap(ck.place());
  if (const std::string why = controllerMismatch(c, c.controller); !why.empty()) ck.fail("controller.type", why);
}

}  // namespace ubot
