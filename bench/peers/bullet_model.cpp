#include "bullet_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionDispatch/btCompoundCompoundCollisionAlgorithm.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "engine/actuation.hpp"

#ifndef BT_USE_DOUBLE_PRECISION
#error "the cross-check needs Bullet in double precision (pkg-config bullet-float64)"
#endif

namespace peers {

using engine::Mat3;
using engine::Pose;
using engine::Quat;
using engine::Vec3;

namespace {

btVector3 toBtVec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btMatrix3x3 toBtMat(const Mat3& R) {
  return {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)};
}
Mat3 toEigen(const btMatrix3x3& B) {
  Mat3 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = B[r][c];
  return R;
}
btQuaternion toBtQuat(const Mat3& R) {
  const Quat q(R);
  return {q.x(), q.y(), q.z(), q.w()};
}
btTransform toBtPose(const Pose& X) { return btTransform(toBtMat(X.R), toBtVec(X.p)); }
Pose toEigen(const btTransform& T) { return {toEigen(T.getBasis()), toEigen(T.getOrigin())}; }

// Bullet's link frame: at the centre of mass along the principal axes, since
// Bullet takes a diagonal inertia. A body whose inertia is already diagonal in
// its own axes keeps them (no rounding from an eigen-solver).
Pose principalFrame(const engine::RigidInertia& I, Vec3& diagonal) {
  Pose P{Mat3::Identity(), I.com};
  const Mat3& J = I.inertia_com;
  if (J(0, 1) == 0 && J(0, 2) == 0 && J(1, 2) == 0 && J(1, 0) == 0 && J(2, 0) == 0 && J(2, 1) == 0) {
    diagonal = J.diagonal();
    return P;
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (J + J.transpose()));
  P.R = eig.eigenvectors();
  if (P.R.determinant() < 0) P.R.col(2) = -P.R.col(2);  // a rotation, not a reflection
  diagonal = eig.eigenvalues();
  return P;
}

// The model's collision pairs, for Bullet's two filters: link pairs (the
// broadphase) and box pairs (the child shapes of two compound shapes).
struct PairTable {
  int bodies = 0, boxes = 0;
  std::vector<char> body_pair, box_pair;
  bool bodyAllowed(int a, int b) const { return body_pair[a * bodies + b] != 0; }
  bool boxAllowed(int a, int b) const { return box_pair[a * boxes + b] != 0; }
};

// Bullet asks this before it collides two child shapes of two compound
// shapes; our box shapes carry their table and box index.
bool childPairAllowed(const btCollisionShape* a, const btCollisionShape* b) {
  const void* table = a->getUserPointer();
  if (table == nullptr || table != b->getUserPointer()) return true;
  return static_cast<const PairTable*>(table)->boxAllowed(a->getUserIndex(), b->getUserIndex());
}

// Links of one robot collide only where the model has a box pair between
// them. Bullet's own rule (skip a link and its parent) is off: no link has the
// DISABLE_PARENT_COLLISION flag, so this filter alone decides.
struct LinkPairFilter : btOverlapFilterCallback {
  const PairTable* table = nullptr;
  bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override {
    const bool groups = (p0->m_collisionFilterGroup & p1->m_collisionFilterMask) != 0 &&
                        (p1->m_collisionFilterGroup & p0->m_collisionFilterMask) != 0;
    if (!groups) return false;
    const auto* a = btMultiBodyLinkCollider::upcast(static_cast<const btCollisionObject*>(p0->m_clientObject));
    const auto* b = btMultiBodyLinkCollider::upcast(static_cast<const btCollisionObject*>(p1->m_clientObject));
    if (a == nullptr || b == nullptr || a->m_multiBody != b->m_multiBody) return true;
    return table->bodyAllowed(a->m_link + 1, b->m_link + 1);
  }
};

}  // namespace

struct BulletModel::Bullet {
  PairTable pairs;
  LinkPairFilter filter;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btBoxShape>> boxes;
  std::vector<std::unique_ptr<btCompoundShape>> compounds;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::unique_ptr<btStaticPlaneShape> plane;
  std::unique_ptr<btCollisionObject> ground;
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;

  // The world keeps raw pointers: take everything out before it is destroyed.
  ~Bullet() {
    for (auto& c : limits) world.removeMultiBodyConstraint(c.get());
    if (ground) world.removeCollisionObject(ground.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    if (body) world.removeMultiBody(body.get());
  }
};

BulletModel::BulletModel(const engine::Model& m, const BulletSettings& s)
    : model_(m), bt_(std::make_unique<Bullet>()) {
  const int nb = m.numBodies(), nj = m.numJoints();
  const engine::ContactParams& c = m.options.contact;
  // Bullet multiplies the two frictions of a contact: with sqrt(mu_self) on
  // every link and mu_ground / sqrt(mu_self) on the ground, both products are ours.
  if (m.options.ground && !(c.self_friction > 0))
    throw std::invalid_argument("Bullet adapter: a model with a ground needs self friction > 0");
  const double link_mu = std::sqrt(c.self_friction);
  const double ground_mu = m.options.ground ? c.ground_friction / link_mu : 0.0;

  Bullet& b = *bt_;
  b.pairs.bodies = nb;
  b.pairs.boxes = m.numBoxes();
  b.pairs.body_pair.assign(nb * nb, 0);
  b.pairs.box_pair.assign(m.numBoxes() * m.numBoxes(), 0);
  for (const auto& [x, y] : m.box_pairs) {
    b.pairs.box_pair[x * m.numBoxes() + y] = b.pairs.box_pair[y * m.numBoxes() + x] = 1;
    const int bx = m.boxes[x].body, by = m.boxes[y].body;
    b.pairs.body_pair[bx * nb + by] = b.pairs.body_pair[by * nb + bx] = 1;
  }
  b.filter.table = &b.pairs;
  b.broadphase.getOverlappingPairCache()->setOverlapFilterCallback(&b.filter);
  // Bullet's hook for child-shape pairs is a global: installed once, thread-safely.
  static const bool installed = (gCompoundCompoundChildShapePairCallback = childPairAllowed, true);
  (void)installed;
  b.config.setPlaneConvexMultipointIterations(s.plane_iterations, s.plane_threshold);
  b.world.setGravity(toBtVec(m.options.gravity));
  b.world.getSolverInfo().m_numIterations = s.solver_iterations;
  b.world.getSolverInfo().m_erp2 = s.contact_erp;

  std::vector<Vec3> diagonal(nb);
  principal_.resize(nb);
  for (int i = 0; i < nb; ++i) principal_[i] = principalFrame(m.inertia[i], diagonal[i]);

  b.body = std::make_unique<btMultiBody>(nj, m.inertia[0].mass, toBtVec(diagonal[0]), m.options.fixed_base, false);
  btMultiBody& mb = *b.body;
  for (int i = 1; i < nb; ++i) {
    const int j = i - 1, p = m.parent[i];
    const Pose& Pp = principal_[p];
    const Pose& Pi = principal_[i];
    const Pose& J = m.joint_frame[j];
    const Mat3 R0 = Pp.R.transpose() * J.R * Pi.R;  // link i in link p at q = 0
    mb.setupRevolute(j, m.inertia[i].mass, toBtVec(diagonal[i]), p - 1, toBtQuat(R0.transpose()),
                     toBtVec(Pi.R.transpose() * m.joint_axis[j]), toBtVec(Pp.R.transpose() * (J.p - Pp.p)),
                     toBtVec(Pi.R.transpose() * Pi.p), false);
  }
  mb.finalizeMultiDof();
  mb.setLinearDamping(0);
  mb.setAngularDamping(0);
  mb.setMaxCoordinateVelocity(s.max_coordinate_velocity);
  mb.setMaxAppliedImpulse(s.max_applied_impulse);
  mb.setHasSelfCollision(true);
  b.world.addMultiBody(&mb);

  // One compound shape per body: its boxes, placed in Bullet's link frame.
  for (int i = 0; i < nb; ++i) {
    auto compound = std::make_unique<btCompoundShape>();
    for (int k = 0; k < m.numBoxes(); ++k) {
      const engine::Box& box = m.boxes[k];
      if (box.body != i) continue;
      auto shape = std::make_unique<btBoxShape>(toBtVec(box.half));
      shape->setMargin(s.collision_margin);
      shape->setUserPointer(&b.pairs);
      shape->setUserIndex(k);
      compound->addChildShape(toBtPose(principal_[i].inverse() * box.pose), shape.get());
      b.boxes.push_back(std::move(shape));
    }
    if (compound->getNumChildShapes() == 0) continue;
    auto col = std::make_unique<btMultiBodyLinkCollider>(&mb, i - 1);
    col->setCollisionShape(compound.get());
    col->setFriction(link_mu);
    col->setRestitution(0);
    col->setActivationState(DISABLE_DEACTIVATION);
    b.world.addCollisionObject(col.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    if (i == 0)
      mb.setBaseCollider(col.get());
    else
      mb.getLink(i - 1).m_collider = col.get();
    b.compounds.push_back(std::move(compound));
    b.colliders.push_back(std::move(col));
  }
  if (m.options.ground) {
    b.plane = std::make_unique<btStaticPlaneShape>(toBtVec(m.options.ground_normal), m.options.ground_offset);
    b.ground = std::make_unique<btCollisionObject>();
    b.ground->setCollisionShape(b.plane.get());
    b.ground->setFriction(ground_mu);
    b.ground->setRestitution(0);
    if (s.ground_stiffness > 0) b.ground->setContactStiffnessAndDamping(s.ground_stiffness, s.ground_damping);
    b.world.addCollisionObject(b.ground.get(), btBroadphaseProxy::StaticFilter,
                               btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  }
  for (int j = 0; j < nj; ++j) {
    auto lim = std::make_unique<btMultiBodyJointLimitConstraint>(&mb, j, m.q_min[j], m.q_max[j]);
    lim->setMaxAppliedImpulse(s.max_applied_impulse);
    b.world.addMultiBodyConstraint(lim.get());
    b.limits.push_back(std::move(lim));
  }
  engine::RobotState zero;
  zero.q.assign(nj, 0.0);
  zero.qd.assign(nj, 0.0);
  setState(zero);
}

BulletModel::~BulletModel() = default;

btMultiBody& BulletModel::multiBody() { return *bt_->body; }
btMultiBodyDynamicsWorld& BulletModel::world() { return bt_->world; }

void BulletModel::setState(const engine::RobotState& s) {
  btMultiBody& mb = *bt_->body;
  const Mat3 R = s.quat.normalized().toRotationMatrix();
  const Pose base = Pose{R, s.p} * principal_[0];
  mb.setBaseWorldTransform(toBtPose(base));
  mb.setBaseOmega(toBtVec(s.w));
  mb.setBaseVel(toBtVec(s.v + s.w.cross(base.p - s.p)));  // Bullet's base velocity is its COM's
  for (int j = 0; j < model_.numJoints(); ++j) {
    mb.setJointPos(j, s.q[j]);
    mb.setJointVel(j, s.qd[j]);
  }
  mb.forwardKinematics(bt_->scratch_q, bt_->scratch_v);
  mb.updateCollisionObjectWorldTransforms(bt_->scratch_q, bt_->scratch_v);
}

engine::RobotState BulletModel::state() const {
  const btMultiBody& mb = *bt_->body;
  const Pose base = toEigen(mb.getBaseWorldTransform());
  const Pose root = base * principal_[0].inverse();
  engine::RobotState s;
  s.p = root.p;
  s.quat = Quat(root.R);
  s.w = toEigen(mb.getBaseOmega());
  s.v = toEigen(mb.getBaseVel()) - s.w.cross(base.p - root.p);
  for (int j = 0; j < model_.numJoints(); ++j) {
    s.q.push_back(mb.getJointPos(j));
    s.qd.push_back(mb.getJointVel(j));
  }
  return s;
}

void BulletModel::step(const double* targets) {
  btMultiBody& mb = *bt_->body;
  for (int j = 0; j < model_.numJoints(); ++j) {
    if (!model_.servo[j].enabled) continue;
    mb.addJointTorque(j, engine::jointServoTorque(model_, j, targets[j], mb.getJointPos(j), mb.getJointVel(j)));
  }
  // maxSubSteps = 0: exactly one internal step of dt (no accumulator, no interpolation).
  bt_->world.stepSimulation(model_.options.dt, 0, model_.options.dt);
  mb.forwardKinematics(bt_->scratch_q, bt_->scratch_v);
  time_ += model_.options.dt;
}

engine::Pose BulletModel::bodyPoseW(int builder_body) const {
  const engine::BodyPart& part = model_.parts[builder_body];
  const btMultiBody& mb = *bt_->body;
  const btTransform T = part.body == 0 ? mb.getBaseWorldTransform() : mb.getLink(part.body - 1).m_cachedWorldTransform;
  return toEigen(T) * principal_[part.body].inverse() * part.pose;
}

engine::Vec3 BulletModel::centerOfMass() const {
  const btMultiBody& mb = *bt_->body;
  Vec3 sum = model_.inertia[0].mass * toEigen(mb.getBasePos());
  for (int i = 1; i < model_.numBodies(); ++i)
    sum += model_.inertia[i].mass * toEigen(mb.getLink(i - 1).m_cachedWorldTransform.getOrigin());
  return sum / model_.total_mass;
}

void BulletModel::bodyVelocityW(int body, Vec3& w, Vec3& v_com) const {
  const btMultiBody& mb = *bt_->body;
  std::vector<btVector3> omega(model_.numBodies()), vel(model_.numBodies());
  mb.compTreeLinkVelocities(omega.data(), vel.data());  // in each link's frame
  const btMatrix3x3 R = body == 0 ? mb.getBaseWorldTransform().getBasis()
                                  : mb.getLink(body - 1).m_cachedWorldTransform.getBasis();
  w = toEigen(R * omega[body]);
  v_com = toEigen(R * vel[body]);
}

int BulletModel::contactPoints() const {
  int n = 0;
  btCollisionDispatcher& d = bt_->dispatcher;
  for (int k = 0; k < d.getNumManifolds(); ++k) n += d.getManifoldByIndexInternal(k)->getNumContacts();
  return n;
}

bool BulletModel::healthy() const {
  const btMultiBody& mb = *bt_->body;
  const double limit = model_.options.max_speed;
  auto ok = [limit](double x) { return std::isfinite(x) && std::abs(x) < limit; };
  const btVector3 w = mb.getBaseOmega(), v = mb.getBaseVel();
  bool good = ok(w.length()) && ok(v.length()) && std::isfinite(mb.getBasePos().length());
  for (int j = 0; j < model_.numJoints(); ++j) good = good && ok(mb.getJointVel(j)) && std::isfinite(mb.getJointPos(j));
  return good;
}

}  // namespace peers
