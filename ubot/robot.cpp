#include "robot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/model_builder.hpp"

namespace ubot {

using engine::Mat3;
using engine::Pose;
using engine::Vec3;

engine::Pose dockedPose(const FaceSpec& fa, const FaceSpec& fb, int turn_deg) {
  if (turn_deg % 90 != 0 || turn_deg < 0 || turn_deg > 270)
    throw InputError("connection turn " + std::to_string(turn_deg) + ": allowed 0, 90, 180, 270");
  const double turn = turn_deg * std::numbers::pi / 180.0;
  const Vec3 up_a = Eigen::AngleAxisd(turn, fa.normal) * fa.up;
  // R maps b's face frame (n_b, up_b, n_b x up_b) onto (-n_a, up_a, -n_a x up_a).
  Mat3 Fa, Fb;
  Fa << -fa.normal, up_a, (-fa.normal).cross(up_a);
  Fb << fb.normal, fb.up, fb.normal.cross(fb.up);
  Pose X;
  X.R = Fa * Fb.transpose();
  X.p = fa.centre - X.R * fb.centre;
  return X;
}

namespace {

struct ModuleIds {
  int body[3];   // P00, axis, P10
  int joint[2];  // J00, J10
  int box[3];    // -1 where the body has no box
};

// Adds one module whose frame is the bodies' frame; joints at their `through` point.
ModuleIds addModule(engine::ModelBuilder& b, const ModuleDescription& d, int index) {
  ModuleIds ids{};
  std::string tag = "[";  // built in steps: GCC 12 warns falsely (-Wrestrict) on "[" + string
  tag += std::to_string(index) + "]";
  for (int k = 0; k < 3; ++k) {
    const std::string& name = d.body_order[k];
    const BodySpec& s = d.bodies.at(name);
    ids.body[k] = b.addBody(name + tag, {s.mass, s.centre, engine::solidBoxInertia(s.mass, s.inertia_box)});
    ids.box[k] = s.collides ? b.addBox(ids.body[k], 0.5 * s.collision_box, Pose{Mat3::Identity(), s.centre}, name + tag) : -1;
  }
  auto bodyId = [&](const std::string& name) {
    for (int k = 0; k < 3; ++k)
      if (d.body_order[k] == name) return ids.body[k];
    return -1;
  };
  for (int k = 0; k < 2; ++k) {
    const std::string& name = d.joint_order[k];
    const JointSpec& js = d.joints.at(name);
    const Pose at{Mat3::Identity(), js.through};
    ids.joint[k] = b.addRevolute(name + tag, bodyId(js.parent), bodyId(js.child), at, at, js.axis, js.q_min, js.q_max);
    b.setServo(ids.joint[k], d.servo);
  }
  for (const auto& [x, y] : d.exclude) {
    const int bx = ids.box[bodyId(x) - ids.body[0]], by = ids.box[bodyId(y) - ids.body[0]];
    if (bx >= 0 && by >= 0) b.excludeBoxPair(bx, by);
  }
  return ids;
}

engine::Options worldOptions(const ModuleDescription& d) {
  engine::Options o = d.options;
  o.ground = true;
  o.ground_normal = Vec3::UnitZ();
  o.ground_offset = 0.0;
  return o;
}

// Height of module 0's frame at rest (see buildRobot).
double restHeight(const ModuleDescription& d, const Configuration& c) {
  bool level = true;
  double lowest = INFINITY;
  for (const Pose& X : c.module_pose) {
    level = level && std::abs(X.p.z()) < 1e-9;
    for (const std::string& name : d.body_order) {
      const BodySpec& s = d.bodies.at(name);
      if (!s.collides) continue;
      for (int v = 0; v < 8; ++v) {
        const Vec3 corner = engine::boxCorner(0.5 * s.collision_box, v);
        lowest = std::min(lowest, (X * (s.centre + corner)).z());
      }
    }
  }
  return level || !std::isfinite(lowest) ? d.rest_height : -lowest;
}

}  // namespace

Robot buildRobot(const ModuleDescription& d, const Configuration& c) {
  const int n = static_cast<int>(c.modules.size());
  engine::ModelBuilder b;
  b.options() = worldOptions(d);
  std::vector<ModuleIds> mods;
  for (int i = 0; i < n; ++i) mods.push_back(addModule(b, d, i));
  auto bodyOf = [&](int module, const std::string& face) {
    const std::string& body = d.faces.at(face).body;
    for (int k = 0; k < 3; ++k)
      if (d.body_order[k] == body) return mods[module].body[k];
    return -1;
  };
  // Docked faces make their two bodies one rigid body.
  for (const Connection& x : c.connections)
    b.addWeld(bodyOf(x.a, x.a_face), bodyOf(x.b, x.b_face),
              dockedPose(d.faces.at(x.a_face), d.faces.at(x.b_face), x.turn_deg));
  b.setRoot(mods[0].body[0]);

  Robot r;
  r.name = c.name;
  r.model = b.build();
  if (!d.self_collision) r.model.box_pairs.clear();
  r.modules = n;
  for (const ModuleIds& m : mods) {
    r.j00.push_back(r.model.joint_of_input[m.joint[0]]);
    r.j10.push_back(r.model.joint_of_input[m.joint[1]]);
  }
  for (int i = 0; i < n; ++i)
    for (const std::string& name : d.body_order) r.body_names.push_back(name + "[" + std::to_string(i) + "]");
  r.rest.p = Vec3(0, 0, restHeight(d, c));
  r.rest.q.assign(r.model.numJoints(), 0.0);
  r.rest.qd.assign(r.model.numJoints(), 0.0);
  r.config = c;
  return r;
}

Robot buildWorm(const ModuleDescription& d, int n) { return buildRobot(d, wormConfiguration(d, n)); }

}  // namespace ubot
