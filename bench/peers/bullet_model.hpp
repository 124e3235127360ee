#pragma once
// Any engine::Model built in Bullet 3 (btMultiBody, double precision): the
// reference engine of the cross-check and a peer for the benchmarks. Nothing
// here knows the robot: bodies, joints, limits, servos, boxes, collision pairs,
// gravity, ground and friction all come from the Model. Every Bullet setting
// that differs from Bullet's defaults is listed, with why, in docs/validation.md.
// It installs Bullet's global gCompoundCompoundChildShapePairCallback (the
// box-pair filter); shapes not made here pass through it unfiltered.
#include <memory>
#include <vector>

#include "engine/model.hpp"
#include "engine/robot_state.hpp"

class btMultiBody;
class btMultiBodyDynamicsWorld;

namespace peers {

// The settings that differ from Bullet's defaults; why each:
// docs/validation.md, "Bullet settings".
struct BulletSettings {
  int solver_iterations = 50;            // default 10 leaves a resting box creeping by 5e-6 m in 2 s
  double collision_margin = 0.001;       // m; default 0.04 is half a box
  double max_coordinate_velocity = 1e3;  // rad/s; default 100
  double max_applied_impulse = 1e6;      // N s; default 1000 (robot) and 100 (joint limits)
  int plane_iterations = 3;              // box-plane contact points per step; default 1 point
  int plane_threshold = 3;               // ... below this many points in the manifold; default 0
  // At Bullet's defaults here; other values only for the spread of Bullet's
  // own settings (docs/reference-spread.md).
  double contact_erp = 0.2;              // m_erp2, the contacts' error reduction
  // > 0: the ground's contacts compliant, a spring-damper of this stiffness
  // (N/m) and damping (N s/m) per contact point (setContactStiffnessAndDamping).
  double ground_stiffness = 0, ground_damping = 0;
};

class BulletModel {
 public:
  // Builds the robot at the model's zero pose with the root at the origin; call
  // setState before stepping. Throws std::invalid_argument when the model uses
  // something the adapter cannot express (zero self friction with a ground).
  explicit BulletModel(const engine::Model& m, const BulletSettings& s = {});
  ~BulletModel();
  BulletModel(const BulletModel&) = delete;
  BulletModel& operator=(const BulletModel&) = delete;

  // The state in our coordinates: the root body frame's origin and orientation,
  // its angular velocity and its origin's velocity in W, q and qd.
  void setState(const engine::RobotState& s);
  engine::RobotState state() const;

  // One step of dt: servo torques (engine::servoTorque, targets clamped to the
  // limits) from Bullet's current q and qd, then one Bullet step, no substeps.
  void step(const double* targets);
  double time() const { return time_; }

  // Pose in W of a builder body (by its id), and the centre of mass, from
  // Bullet's link transforms.
  engine::Pose bodyPoseW(int builder_body) const;
  engine::Vec3 centerOfMass() const;
  // Angular velocity and centre-of-mass velocity in W of model body i, from
  // Bullet's own velocity propagation.
  void bodyVelocityW(int body, engine::Vec3& w, engine::Vec3& v_com) const;
  // Contact points in Bullet's manifolds after the last step.
  int contactPoints() const;
  // False once a velocity is NaN or above the model's max_speed.
  bool healthy() const;

  const engine::Model& model() const { return model_; }
  // The pose of Bullet's link frame (centre of mass, principal axes) in model body i's frame.
  const engine::Pose& linkFrame(int body) const { return principal_[body]; }
  btMultiBody& multiBody();
  btMultiBodyDynamicsWorld& world();

 private:
  struct Bullet;
  engine::Model model_;
  std::vector<engine::Pose> principal_;
  std::unique_ptr<Bullet> bt_;
  double time_ = 0;
};

}  // namespace peers
