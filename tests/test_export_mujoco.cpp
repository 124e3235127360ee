// The MJCF export loaded by MuJoCo is the same robot: total mass, bodies,
// COG and box poses in the zero pose and in a bent pose, joint limits,
// collision filtering, ground, servos and time step. Built only when CMake
// finds MuJoCo (tests/CMakeLists.txt).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <set>

#include "test_models.hpp"
#include "ubot/catalogue.hpp"
#include "ubot/export.hpp"

namespace {

using engine::Vec3;

const ubot::ModuleDescription& desc() {
  static const ubot::ModuleDescription d = testing_models::moduleDescription();
  return d;
}

struct Loaded {
  std::unique_ptr<mjModel, void (*)(mjModel*)> m{nullptr, mj_deleteModel};
  std::unique_ptr<mjData, void (*)(mjData*)> d{nullptr, mj_deleteData};
};

Loaded load(const std::string& text, const std::string& tag) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("ubot_export_" + tag);
  std::ofstream(file) << text;
  char error[1000] = "";
  Loaded l;
  l.m.reset(mj_loadXML(file.c_str(), nullptr, error, sizeof error));
  std::filesystem::remove(file);
  if (!l.m) ADD_FAILURE() << "MuJoCo cannot load the export: " << error;
  else l.d.reset(mj_makeData(l.m.get()));
  return l;
}

int id(const mjModel* m, mjtObj type, const std::string& name) {
  const int i = mj_name2id(m, type, name.c_str());
  EXPECT_GE(i, 0) << "no " << name << " in the MuJoCo model";
  return i;
}

// Our state and MuJoCo's qpos for the same joint angles; then compare the
// COG and every box's world pose.
void compareKinematics(const ubot::Robot& r, const Loaded& l, const std::vector<double>& q, double* worst) {
  const engine::Model& m = r.model;
  engine::RobotState s = r.rest;
  s.q = q;
  testing_models::Sim sim(m, s);
  const engine::RobotKinematics& ws = sim.kin();
  mj_resetData(l.m.get(), l.d.get());
  for (int j = 0; j < m.numJoints(); ++j) l.d->qpos[l.m->jnt_qposadr[id(l.m.get(), mjOBJ_JOINT, m.joint_names[j])]] = q[j];
  mj_forward(l.m.get(), l.d.get());
  const Vec3 cog = ws.centerOfMass(), cog_mj(l.d->subtree_com[0], l.d->subtree_com[1], l.d->subtree_com[2]);
  EXPECT_LT((cog - cog_mj).norm(), 1e-9);
  *worst = std::max(*worst, (cog - cog_mj).norm());
  for (const engine::Box& box : m.boxes) {
    const int g = id(l.m.get(), mjOBJ_GEOM, box.name);
    const engine::Pose X = ws.boxPoseW(box);
    const Vec3 p_mj(l.d->geom_xpos + 3 * g);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_mj(l.d->geom_xmat + 9 * g);
    EXPECT_LT((X.p - p_mj).norm(), 1e-9) << box.name;
    EXPECT_LT((X.R - R_mj).norm(), 1e-9) << box.name;
    EXPECT_LT((box.half - Vec3(l.m->geom_size + 3 * g)).norm(), 1e-15) << box.name;
    *worst = std::max(*worst, (X.p - p_mj).norm());
  }
}

class MujocoLoads : public ::testing::TestWithParam<std::string> {};

TEST_P(MujocoLoads, TheSameRobot) {
  const ubot::Robot r = ubot::buildNamedRobot(desc(), GetParam());
  const engine::Model& m = r.model;
  const Loaded l = load(ubot::exportMjcf(r), GetParam() + ".xml");
  ASSERT_TRUE(l.m);
  const mjModel* mm = l.m.get();
  EXPECT_EQ(mm->nbody, m.numBodies() + 1);  // + MuJoCo's world body
  EXPECT_EQ(mm->njnt, m.numJoints() + 1);   // + the free joint
  EXPECT_EQ(mm->nu, m.numJoints());
  EXPECT_EQ(mm->opt.timestep, m.options.dt);
  EXPECT_LT((Vec3(mm->opt.gravity) - m.options.gravity).norm(), 1e-15);
  double mass = 0;
  for (int b = 1; b < mm->nbody; ++b) mass += mm->body_mass[b];
  EXPECT_NEAR(mass, m.total_mass, 1e-9);
  // MuJoCo keeps each body's inertia as principal moments: compare eigenvalues.
  for (int k = 0; k < m.numBodies(); ++k) {
    const int b = id(mm, mjOBJ_BODY, m.body_names[k]);
    EXPECT_EQ(mm->body_mass[b], m.inertia[k].mass);
    EXPECT_LT((Vec3(mm->body_ipos + 3 * b) - m.inertia[k].com).norm(), 1e-15);
    Vec3 ours = Eigen::SelfAdjointEigenSolver<engine::Mat3>(m.inertia[k].inertia_com).eigenvalues();
    Vec3 theirs(mm->body_inertia + 3 * b);
    std::sort(ours.data(), ours.data() + 3);
    std::sort(theirs.data(), theirs.data() + 3);
    EXPECT_LT((ours - theirs).norm(), 1e-12 * ours.norm()) << m.body_names[k];
  }
  for (int j = 0; j < m.numJoints(); ++j) {
    const int jj = id(mm, mjOBJ_JOINT, m.joint_names[j]);
    EXPECT_TRUE(mm->jnt_limited[jj]);
    EXPECT_EQ(mm->jnt_range[2 * jj], m.q_min[j]);
    EXPECT_EQ(mm->jnt_range[2 * jj + 1], m.q_max[j]);
  }

  // Zero pose, then bent poses within the limits.
  double worst = 0;
  compareKinematics(r, l, std::vector<double>(m.numJoints(), 0.0), &worst);
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<double> q(m.numJoints());
    for (int j = 0; j < m.numJoints(); ++j) q[j] = std::uniform_real_distribution<double>(m.q_min[j], m.q_max[j])(rng);
    compareKinematics(r, l, q, &worst);
  }
  std::printf("%-12s MuJoCo: %d bodies, mass %.6f kg (ours %.6f), worst COG/box position difference %.2g m\n",
              GetParam().c_str(), mm->nbody - 1, mass, m.total_mass, worst);

  // Collision filtering: MuJoCo's rules (same body, weld parent, excluded
  // body pairs, explicit pairs) allow exactly our box pairs.
  const std::set<std::pair<int, int>> ours(m.box_pairs.begin(), m.box_pairs.end());
  std::set<std::pair<int, int>> explicit_pairs;
  for (int p = 0; p < mm->npair; ++p) explicit_pairs.insert(std::minmax(mm->pair_geom1[p], mm->pair_geom2[p]));
  auto excluded = [&](int b1, int b2) {  // MuJoCo 2.2's signature: (body1+1)<<16 + body2+1, body1 < body2
    const int sig = ((std::min(b1, b2) + 1) << 16) + std::max(b1, b2) + 1;
    for (int e = 0; e < mm->nexclude; ++e)
      if (mm->exclude_signature[e] == sig) return true;
    return false;
  };
  const bool filter_parent = !(mm->opt.disableflags & mjDSBL_FILTERPARENT);
  for (int a = 0; a < m.numBoxes(); ++a)
    for (int b = a + 1; b < m.numBoxes(); ++b) {
      const int ga = id(mm, mjOBJ_GEOM, m.boxes[a].name), gb = id(mm, mjOBJ_GEOM, m.boxes[b].name);
      const int ba = mm->geom_bodyid[ga], bb = mm->geom_bodyid[gb];
      const int wa = mm->body_weldid[ba], wb = mm->body_weldid[bb];
      const bool parent = filter_parent && (wa == mm->body_weldid[mm->body_parentid[wb]] ||
                                            wb == mm->body_weldid[mm->body_parentid[wa]]);
      const bool types = (mm->geom_contype[ga] & mm->geom_conaffinity[gb]) || (mm->geom_contype[gb] & mm->geom_conaffinity[ga]);
      const bool automatic = ba != bb && wa != wb && !parent && !excluded(ba, bb) && types;
      const bool listed = explicit_pairs.count(std::minmax(ga, gb)) > 0;
      EXPECT_FALSE(automatic && listed) << m.boxes[a].name << " / " << m.boxes[b].name << " would collide twice";
      EXPECT_EQ(automatic || listed, ours.count({a, b}) > 0) << m.boxes[a].name << " / " << m.boxes[b].name;
    }
  for (int p = 0; p < mm->npair; ++p) EXPECT_EQ(mm->pair_friction[5 * p], m.options.contact.self_friction);

  // The ground plane, whose friction wins in box-ground contacts.
  const int ground = id(mm, mjOBJ_GEOM, "ground");
  EXPECT_EQ(mm->geom_type[ground], mjGEOM_PLANE);
  EXPECT_EQ(mm->geom_friction[3 * ground], m.options.contact.ground_friction);
  EXPECT_GT(mm->geom_priority[ground], mm->geom_priority[id(mm, mjOBJ_GEOM, m.boxes[0].name)]);
  // Servos: PD gains and the stall torque.
  for (int u = 0; u < mm->nu; ++u) {
    const std::string joint = mj_id2name(mm, mjOBJ_JOINT, mm->actuator_trnid[2 * u]);
    const auto it = std::find(m.joint_names.begin(), m.joint_names.end(), joint);
    ASSERT_NE(it, m.joint_names.end()) << joint;
    const engine::ServoParams& s = m.servo[it - m.joint_names.begin()];
    EXPECT_EQ(mm->actuator_gainprm[mjNGAIN * u], s.kp);
    EXPECT_EQ(mm->actuator_biasprm[mjNBIAS * u + 1], -s.kp);
    EXPECT_EQ(mm->actuator_biasprm[mjNBIAS * u + 2], -s.kd);
    EXPECT_EQ(mm->actuator_forcerange[2 * u + 1], s.stall_torque);
  }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, MujocoLoads,
                         ::testing::Values("worm-1", "worm-8", "snake-like", "four-legged", "short-cross",
                                           "long-cross"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n;
                           for (char c : info.param) n += c == '-' ? '_' : c;
                           return n;
                         });

// Long worms and every catalogue robot step for 2 s under a travelling wave on
// their servos without MuJoCo running out of contact or constraint buffers.
TEST(MujocoExport, BigRobotsStepWithoutFullBuffers) {
  std::vector<std::string> names = ubot::catalogueNames();
  names.push_back("worm-32");
  for (const std::string& name : names) {
    const ubot::Robot r = ubot::buildNamedRobot(desc(), name);
    const Loaded l = load(ubot::exportMjcf(r), name + ".xml");
    ASSERT_TRUE(l.m) << name;
    const int steps = static_cast<int>(std::lround(2.0 / l.m->opt.timestep));
    for (int k = 0; k < steps; ++k) {
      const double t = k * l.m->opt.timestep;
      for (int a = 0; a < l.m->nu; ++a) l.d->ctrl[a] = 0.8 * std::sin(2 * M_PI * t + 0.9 * a);
      mj_step(l.m.get(), l.d.get());
    }
    EXPECT_EQ(l.d->warning[mjWARN_CONTACTFULL].number, 0) << name << ": contact buffer full";
    EXPECT_EQ(l.d->warning[mjWARN_CNSTRFULL].number, 0) << name << ": constraint buffer full";
    for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(l.d->warning[w].number, 0) << name << ": MuJoCo warning " << w;
    EXPECT_GT(l.d->ncon, 0) << name << " lies on the ground";
  }
}

}  // namespace
