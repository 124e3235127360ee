#include "robot_kinematics.hpp"

namespace engine {

using namespace algebra;

RobotKinematics::RobotKinematics(const Model& m) : m_(&m), t_(m) {}

const RobotKinematics& RobotKinematics::compute(const BatchState& s, int lane) {
  s.read(lane, 1, t_);
  update();
  return *this;
}

const RobotKinematics& RobotKinematics::compute(const RobotState& s) {
  setState(t_, s);
  update();
  return *this;
}

// The step's own kinematics, on one robot.
void RobotKinematics::update() {
  computePositions(*m_, t_);
  computeVelocities(*m_, t_);
}

Pose RobotKinematics::modelBodyPoseW(int body) const {
  return {toEigen(t_.R[body]), toEigen(t_.p[body] + t_.origin)};
}

Pose RobotKinematics::bodyPoseW(int builder_body) const {
  const BodyPart& part = m_->parts[builder_body];
  return modelBodyPoseW(part.body) * part.pose;
}

Pose RobotKinematics::boxPoseW(const Box& box) const { return modelBodyPoseW(box.body) * box.pose; }

Vec3 RobotKinematics::angularVelocityW(int body) const { return toEigen(ang(t_.v[body])); }

Vec3 RobotKinematics::comVelocityW(int body) const {
  return toEigen(pointVelocity(t_.v[body], mul(t_.R[body], m_->inertia[body].com) + t_.p[body]));
}

Vec3 RobotKinematics::centerOfMass() const {
  return toEigen(massMomentL(*m_, t_)) / m_->total_mass + toEigen(t_.origin);
}

double RobotKinematics::kineticEnergy() const {
  double e = 0;
  for (int i = 0; i < m_->numBodies(); ++i) e += 0.5 * dot(t_.v[i], mul(t_.I[i], t_.v[i]));
  return e;
}

double RobotKinematics::potentialEnergy() const { return -m_->total_mass * m_->options.gravity.dot(centerOfMass()); }

Vec6 RobotKinematics::spatialMomentumW() const { return toEigen(engine::spatialMomentumW(*m_, t_)); }

}  // namespace engine
