// MJCF (MuJoCo) export of a built robot: one <body> per model body, nested as
// the model's tree, the root free (or fixed) at its rest pose.
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "export.hpp"
#include "xml_text.hpp"

namespace ubot {
namespace {

using xml::escape;
using xml::num;
using xml::vec;

struct Writer {
  const Robot& r;
  const engine::Model& m;
  std::ostringstream out;

  void inertial(int b, const std::string& pad) {
    const engine::RigidInertia& I = m.inertia[b];
    const engine::Mat3& J = I.inertia_com;
    out << pad << "<inertial pos=\"" << vec(I.com) << "\" mass=\"" << num(I.mass) << "\" fullinertia=\""
        << num(J(0, 0)) << ' ' << num(J(1, 1)) << ' ' << num(J(2, 2)) << ' ' << num(J(0, 1)) << ' ' << num(J(0, 2))
        << ' ' << num(J(1, 2)) << "\"/>\n";
  }

  void geoms(int b, const std::string& pad) {
    for (const engine::Box& box : m.boxes) {
      if (box.body != b) continue;
      out << pad << "<geom name=\"" << escape(box.name) << "\" type=\"box\" size=\"" << vec(box.half) << "\" pos=\""
          << vec(box.pose.p) << "\" quat=\"" << xml::quat(box.pose.R) << "\"/>\n";
    }
  }

  // Body b and its subtree; the model's bodies are in topological order.
  void body(int b, int depth) {
    const std::string pad(2 * depth + 4, ' ');
    const engine::Pose X = b == 0 ? engine::Pose{r.rest.quat.toRotationMatrix(), r.rest.p} : m.joint_frame[b - 1];
    out << pad << "<body name=\"" << escape(m.body_names[b]) << "\" pos=\"" << vec(X.p) << "\" quat=\""
        << xml::quat(X.R) << "\">\n";
    if (b == 0 && !m.options.fixed_base) out << pad << "  <freejoint name=\"root\"/>\n";
    if (b > 0) {
      const int j = b - 1;
      out << pad << "  <joint name=\"" << escape(m.joint_names[j]) << "\" type=\"hinge\" pos=\"0 0 0\" axis=\""
          << vec(m.joint_axis[j]) << "\" limited=\"true\" range=\"" << num(m.q_min[j]) << ' ' << num(m.q_max[j])
          << "\"/>\n";
    }
    inertial(b, pad + "  ");
    geoms(b, pad + "  ");
    for (int c = b + 1; c < m.numBodies(); ++c)
      if (m.parent[c] == b) body(c, depth + 1);
    out << pad << "</body>\n";
  }

  // MuJoCo filters contacts per body pair; ours are per box pair. A body pair
  // with some but not all of its box pairs allowed is excluded, and its
  // allowed box pairs are listed explicitly.
  void contacts() {
    std::set<std::pair<int, int>> allowed(m.box_pairs.begin(), m.box_pairs.end());
    std::ostringstream body;
    // An explicit pair has its own friction (5 values), not its geoms'.
    const std::string mu = num(m.options.contact.self_friction);
    for (int a = 0; a < m.numBodies(); ++a)
      for (int b = a + 1; b < m.numBodies(); ++b) {
        std::vector<std::pair<int, int>> all, ok;
        for (int x = 0; x < m.numBoxes(); ++x)
          for (int y = 0; y < m.numBoxes(); ++y)
            if (m.boxes[x].body == a && m.boxes[y].body == b) {
              all.emplace_back(std::min(x, y), std::max(x, y));
              if (allowed.count(all.back())) ok.push_back(all.back());
            }
        if (all.empty() || ok.size() == all.size()) continue;
        body << "    <exclude body1=\"" << escape(m.body_names[a]) << "\" body2=\"" << escape(m.body_names[b])
             << "\"/>\n";
        for (const auto& [x, y] : ok)
          body << "    <pair geom1=\"" << escape(m.boxes[x].name) << "\" geom2=\"" << escape(m.boxes[y].name)
               << "\" condim=\"3\" friction=\"" << mu << ' ' << mu << " 0.005 0.0001 0.0001\"/>\n";
      }
    if (!body.str().empty()) out << "  <contact>\n" << body.str() << "  </contact>\n";
  }

  // The servo as MuJoCo's affine actuator: tau = kp (u - q) - kd qdot, clamped
  // to the stall torque. MuJoCo has no torque-speed envelope: with a finite
  // no-load speed the exported servo is stronger at speed than ours.
  void actuators() {
    out << "  <actuator>\n";
    for (int j = 0; j < m.numJoints(); ++j) {
      const engine::ServoParams& s = m.servo[j];
      if (!s.enabled) continue;
      out << "    <general name=\"" << escape(m.joint_names[j]) << "\" joint=\"" << escape(m.joint_names[j])
          << "\" gainprm=\"" << num(s.kp) << "\" biastype=\"affine\" biasprm=\"0 " << num(-s.kp) << ' ' << num(-s.kd)
          << "\" ctrllimited=\"true\" ctrlrange=\"" << num(m.q_min[j]) << ' ' << num(m.q_max[j])
          << "\" forcelimited=\"true\" forcerange=\"" << num(-s.stall_torque) << ' ' << num(s.stall_torque)
          << "\"/>\n";
    }
    out << "  </actuator>\n";
  }
};

// MuJoCo's preallocated contact and constraint buffers (2.2: 100 and 500 by
// default, too few for a long worm lying on the ground). A box touches the
// ground in up to 4 points and a neighbour in up to 8; a pyramidal friction
// cone takes 4 rows per contact, a joint limit 1 row per side.
int contactBuffer(const engine::Model& m) {
  return std::max(100, 12 * static_cast<int>(m.boxes.size()));
}
int constraintBuffer(const engine::Model& m) {
  return std::max(500, 4 * contactBuffer(m) + 2 * m.numJoints());
}

}  // namespace

std::string exportMjcf(const Robot& r) {
  Writer w{r, r.model, {}};
  const engine::Options& o = r.model.options;
  const engine::ContactParams& c = o.contact;
  std::ostringstream& out = w.out;
  out << "<mujoco model=\"" << escape(r.name) << "\">\n"
      << "  <!-- Written by 'ubot export' from the engine model of " << escape(r.name)
      << ": welded bodies are merged. Contact softness is engine-specific and left at MuJoCo's defaults. -->\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      << "  <size nconmax=\"" << contactBuffer(r.model) << "\" njmax=\"" << constraintBuffer(r.model) << "\"/>\n"
      << "  <option timestep=\"" << num(o.dt) << "\" gravity=\"" << vec(o.gravity) << "\">\n"
      << "    <flag filterparent=\"disable\"/>\n"
      << "  </option>\n"
      << "  <default>\n"
      << "    <geom friction=\"" << num(c.self_friction) << " 0.005 0.0001\"/>\n"
      << "  </default>\n"
      << "  <worldbody>\n";
  if (o.ground) {
    // priority: the ground's friction, not the box's, rules box-ground contacts.
    out << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" pos=\"" << vec(o.ground_offset * o.ground_normal)
        << "\" zaxis=\"" << vec(o.ground_normal) << "\" friction=\"" << num(c.ground_friction)
        << " 0.005 0.0001\" priority=\"1\"/>\n";
  }
  w.body(0, 0);
  out << "  </worldbody>\n";
  w.contacts();
  w.actuators();
  out << "</mujoco>\n";
  return out.str();
}

}  // namespace ubot
