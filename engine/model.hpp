#pragma once
// The immutable description of one robot and its world. Built once by
// ModelBuilder, then shared read-only by every thread and every lane.
#include <string>
#include <utility>
#include <vector>

#include "spatial.hpp"

namespace engine {

// A position servo on a joint: PD on the target, clamped by a DC motor's
// torque-speed envelope (docs/engine.md, "Servo").
struct ServoParams {
  bool enabled = false;
  double kp = 0;             // N m / rad
  double kd = 0;             // N m s / rad
  double stall_torque = 0;   // N m
  double no_load_speed = 0;  // rad/s; infinity gives a flat clamp at the stall torque
};

// Penalty contact (docs/engine.md, "Contacts"). Ground contacts are integrated
// implicitly (unconditionally stable, so stiff and heavily damped: no
// restitution); box-box contacts inside the robot are explicit.
struct ContactParams {
  double stiffness = 1.0e5;           // ground, normal, N/m per contact point
  double damping = 2.0e3;             // ground, normal, N s/m per point; damping/stiffness is the
                                      // time constant at which a penetration is pushed out
  double tangent_stiffness = 1.0e5;   // ground stick spring to the anchor, N/m per point
  double tangent_damping = 2.0e3;     // ground stick damper, N s/m per point
  double self_time_constant = 0.002;  // s: box-box penetrations are pushed out at depth / this...
  double self_max_speed = 0.3;        // m/s: ...but never faster than this
  double stick_speed = 1e-3;          // m/s: a sliding vertex slower than this sticks
  double normal_redo = 0.01;          // a sliding vertex's friction is redone, once per step, when its
                                      // normal force came out more than this fraction off the one it used
  double ground_friction = 0.6;       // Coulomb mu, box-ground
  double self_friction = 0.6;         // Coulomb mu, box-box inside the robot
};

// The arithmetic of the batched step: double lanes, or twice as many float
// lanes per register (docs/engine.md, "Precision"). The model's constants,
// the batch state between steps and the one-robot code stay double.
enum class Precision { Double, Float };

struct Options {
  double dt = 1e-3;                          // s
  Vec3 gravity = Vec3(0, 0, -9.81);          // m/s^2
  Vec3 ground_normal = Vec3(0, 0, 1);        // unit; ground is {x : n.x = offset}
  double ground_offset = 0;                  // m
  bool ground = true;                        // false: no ground at all
  bool fixed_base = false;                   // true: the root is welded to the world
  ContactParams contact;
  double limit_stiffness = 1.0e6;            // N m / rad, joint-limit spring (implicit)
  double limit_damping = 1.0e4;              // N m s / rad, joint-limit damper (implicit); damping/stiffness
                                             // is the time constant at which a violation is pushed back
  double max_speed = 200.0;                  // m/s or rad/s; beyond it a lane is marked failed
  // A floating root's position step: after the positions-first step the root
  // is moved so that the COM moves by exactly h P / M (true), which keeps the
  // momentum about the COM under gravity; false: the plain step, as before
  // (docs/engine.md, "Momentum"; experiments recorded before it resume with it).
  bool com_follows_momentum = true;
  // A vertex whose stick breaks slides, in that step, against the force that
  // broke it (true), or against its slip velocity, round-off at rest (false:
  // as before; docs/engine.md, "Box-ground"; experiments recorded before it
  // resume with it).
  bool slip_onset_breaking_force = true;
  // A sliding vertex's Coulomb force is mu times the last step's normal force
  // (false), or this step's (true: redone once through a corrective pass when
  // the step's normal force differs from the one it used). Not the default:
  // docs/agreement.md says what it gains and what it costs.
  bool sliding_friction_this_step = false;
  // Or (true) mu times the normal force at the step's end, in the solve: a
  // sliding vertex's force is (n + mu d)(fn - (h c + h^2 k) n.a), d the
  // friction's direction, a non-symmetric implicit term in the articulated
  // pass; one the solve leaves pulling slides without friction for the step.
  // Not with sliding_friction_this_step; not the default: docs/agreement.md.
  bool sliding_friction_implicit = false;
  // A vertex in the ground that the step's start judged leaving is switched
  // on when the step's new velocity keeps its spring-damper pushing (true,
  // through a corrective pass), or left free for the step (false: as before;
  // on a ground with h^2 k above twice a vertex's mass it then touched every
  // other step; docs/engine.md, "Box-ground"; experiments recorded before
  // it resume with it off).
  bool landing_by_new_velocity = true;
  Precision precision = Precision::Double;
};

// A collision box fixed to a body.
struct Box {
  int body = 0;         // model body
  Pose pose;            // box centre frame in the body frame
  Vec3 half = Vec3::Zero();
  std::string name;
};

// Corner k (0..7) of a box with half extents `half`, in the box frame: the
// sign of bit 0, 1, 2 of k on x, y, z (cornerSigns).
inline Vec3 cornerSigns(int k) { return Vec3((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0); }
inline Vec3 boxCorner(const Vec3& half, int k) { return cornerSigns(k).cwiseProduct(half); }

// Where a body given to the builder ended up after welds were merged.
struct BodyPart {
  int body = 0;  // model body
  Pose pose;     // the original body's frame in the model body's frame
};

struct Model {
  // Bodies in topological order: parent[i] < i, body 0 is the floating root.
  // Model joint j is the revolute joint between parent[j+1] and body j+1; the
  // body's frame is the joint frame: X_parent_body(q) = joint_frame * Rot(axis, q).
  std::vector<int> parent;
  std::vector<RigidInertia> inertia;      // in each body's frame
  std::vector<Mat3> inertia_com_inverse;  // of inertia[i].inertia_com
  std::vector<std::string> body_names;    // merged names, "a+b" for welded bodies
  std::vector<Pose> joint_frame;          // per joint, in the parent body's frame
  std::vector<Vec3> joint_axis;           // per joint, unit, in the body frame
  std::vector<double> q_min, q_max;       // per joint, rad
  std::vector<ServoParams> servo;         // per joint
  std::vector<std::string> joint_names;   // per joint
  std::vector<int> joint_of_input;        // builder joint id -> model joint
  std::vector<BodyPart> parts;            // builder body id -> where it is now
  std::vector<Box> boxes;
  std::vector<std::pair<int, int>> box_pairs;  // box pairs that may collide
  Options options;
  double total_mass = 0;

  int numBodies() const { return static_cast<int>(parent.size()); }
  int numJoints() const { return numBodies() - 1; }
  int numBoxes() const { return static_cast<int>(boxes.size()); }
  int numGroundPoints() const { return 8 * numBoxes(); }  // the box vertices
};

}  // namespace engine
