#pragma once
// A UBot robot in MuJoCo (2.2.2, Debian's libmujoco-dev), a peer for the
// benchmarks: the MJCF that our exporter writes from the engine model
// (ubot/export.hpp), loaded from memory, with the contact and limit settings
// below, and the servos driven by our servo law (engine::servoTorque) through
// qfrc_applied with MuJoCo's own actuators switched off. Why each setting:
// docs/performance.md, "MuJoCo".
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "ubot/robot.hpp"

namespace peers {

struct MujocoSettings {
  // solref (time constant, damping ratio) of every contact and joint limit.
  // With MuJoCo's default 0.02 s, an 80-mm box at rest sinks 0.11 mm, and in
  // gaits contacts sink by centimetres. 4 ms (4.4 um at rest) is twice the
  // floor that MuJoCo itself enforces (2 dt at dt = 1 ms).
  double contact_timeconst = 0.004, contact_dampratio = 1.0;
  double limit_timeconst = 0.004, limit_dampratio = 1.0;
  // The rest at MuJoCo's defaults here; other values only for the spread of
  // the reference's own settings (docs/reference-spread.md).
  bool elliptic_cones = false;  // mjCONE_ELLIPTIC instead of pyramidal
  double impratio = 1;          // friction-to-normal impedance ratio
  int noslip_iterations = 0;    // MuJoCo's post-solve that removes slip
  bool rk4 = false;             // mjINT_RK4 instead of Euler
  // Also MuJoCo's: solimp (0.9, 0.95, 0.001), Newton solver (100 iterations,
  // tolerance 1e-8).
};
// MuJoCo as it loads (solref 0.02 1 everywhere): for the penetration comparison.
MujocoSettings mujocoDefaults();
std::string describe(const MujocoSettings& s);
std::string mujocoVersion();

// MJCF text -> mjModel (through MuJoCo's virtual file system, no file on
// disk). Throws std::runtime_error with MuJoCo's message.
mjModel* loadMjcf(const std::string& xml);
// Contact and limit solref of every geom, explicit pair and joint; actuators off.
void applySettings(mjModel* m, const MujocoSettings& s);

// The robot's model, shared read-only by every robot of a batch.
class MujocoModel {
 public:
  explicit MujocoModel(const ubot::Robot& r, const MujocoSettings& s = {});
  ~MujocoModel();
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;

  const mjModel* get() const { return m_; }
  const engine::Model& model() const { return model_; }
  int qposOf(int joint) const { return qpos_[joint]; }  // our joint j -> MuJoCo's qpos address
  int dofOf(int joint) const { return dof_[joint]; }    // ... and dof address
  int groundGeom() const { return ground_; }            // -1 without a ground

 private:
  engine::Model model_;
  mjModel* m_ = nullptr;
  std::vector<int> qpos_, dof_;
  int ground_ = -1;
};

// One robot: its own mjData, at rest in the zero pose (the export's qpos0).
class MujocoRobot {
 public:
  explicit MujocoRobot(const MujocoModel& m);
  ~MujocoRobot();
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;

  // Our servo torque (targets clamped to the limits) from MuJoCo's qpos and
  // qvel into qfrc_applied, then one mj_step of dt.
  void step(const double* targets);
  // Centre of mass in W of the current state (MuJoCo's kinematics, run on a
  // scratch copy of qpos so that the robot's own data is left untouched).
  engine::Vec3 centerOfMass();
  // False once MuJoCo warned of a bad state or a speed exceeds max_speed.
  bool healthy() const;
  const mjData* data() const { return d_; }

 private:
  const MujocoModel& m_;
  mjData* d_ = nullptr;
  mjData* scratch_ = nullptr;
};

// Penetration (m) of one free box of this mass and full size resting on the
// ground of `world` (its gravity and dt) after `seconds`, in MuJoCo with s.
double mujocoRestingBoxDepth(const engine::Options& world, double mass, const engine::Vec3& size,
                             const MujocoSettings& s, double seconds = 1.0);

}  // namespace peers
