// The small version of the cross-check against Bullet; the tolerances and why
// they are what they are: docs/validation.md, "In ctest".
#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <string>

#include "../cli_runner.hpp"
#include "bench/validation/crosscheck.hpp"
#include "bench/validation/crosscheck_format.hpp"
#include "bench/validation/crosscheck_run.hpp"
#include "bench/validation/free_flight_exact.hpp"
#include "engine/model_builder.hpp"
#include "ubot/module_description.hpp"
#include "ubot/robot.hpp"

namespace {

using engine::Vec3;

const ubot::ModuleDescription& module() {
  static const ubot::ModuleDescription d = ubot::loadModuleDescription(ubot::defaultModuleFile());
  return d;
}

// --- statistics -------------------------------------------------------------

TEST(CrosscheckStats, RanksAverageTies) {
  EXPECT_EQ(validation::ranks({3.0, 1.0, 2.0, 2.0}), (std::vector<double>{4.0, 1.0, 2.5, 2.5}));
}

TEST(CrosscheckStats, SpearmanIsOneForAnyIncreasingMapAndPearsonIsNot) {
  const std::vector<double> a{0.1, 0.5, 0.2, 0.9, 0.4};
  std::vector<double> b;
  for (double x : a) b.push_back(std::exp(10 * x));
  EXPECT_DOUBLE_EQ(validation::spearman(a, b), 1.0);
  EXPECT_LT(validation::pearson(a, b), 0.95);
  std::vector<double> c(a.rbegin(), a.rend());  // ranks 1 4 2 5 3 against 3 5 2 4 1: sum d^2 = 10
  EXPECT_NEAR(validation::spearman(a, c), 1.0 - 6.0 * 10 / (5.0 * 24.0), 1e-15);
}

TEST(CrosscheckStats, AgreementDifferences) {
  const validation::Agreement g = validation::agreement({1, 2, 3, 4}, {1.5, 2, 2, 4});
  EXPECT_EQ(g.n, 4);
  EXPECT_DOUBLE_EQ(g.median_abs_diff, 0.25);
  EXPECT_DOUBLE_EQ(g.max_abs_diff, 1.0);
}

// --- the adapter's collision filter -----------------------------------------

std::set<std::pair<int, int>> g_touching;

bool recordBoxPair(btManifoldPoint&, const btCollisionObjectWrapper* a, int, int, const btCollisionObjectWrapper* b,
                   int, int) {
  const int x = a->getCollisionShape()->getUserIndex(), y = b->getCollisionShape()->getUserIndex();
  g_touching.insert({std::min(x, y), std::max(x, y)});
  return false;
}

// Every box of a small tree sits at the origin, so every pair overlaps; Bullet
// must report contacts for exactly the model's box pairs: parent-child pairs
// included (Bullet skips them by default), same-body and excluded pairs not,
// and a pair excluded between two bodies whose other boxes do collide.
TEST(BulletModel, CollidesExactlyTheModelsBoxPairs) {
  engine::ModelBuilder mb;
  mb.options().ground = false;
  mb.options().gravity = Vec3::Zero();
  const engine::RigidInertia I{1.0, Vec3::Zero(), engine::solidBoxInertia(1.0, Vec3(0.1, 0.1, 0.1))};
  const int root = mb.addBody("root", I), b1 = mb.addBody("b1", I), b2 = mb.addBody("b2", I),
            b3 = mb.addBody("b3", I), b4 = mb.addBody("b4", I);
  const int box[5] = {mb.addBox(root, Vec3::Constant(0.050), {}), mb.addBox(b1, Vec3::Constant(0.055), {}),
                      mb.addBox(b2, Vec3::Constant(0.060), {}), mb.addBox(b3, Vec3::Constant(0.065), {}),
                      mb.addBox(b4, Vec3::Constant(0.070), {})};
  mb.addRevolute("j1", root, b1, {}, {}, Vec3::UnitZ(), -1, 1);
  mb.addRevolute("j2", b1, b2, {}, {}, Vec3::UnitY(), -1, 1);
  mb.addRevolute("j3", b2, b3, {}, {}, Vec3::UnitX(), -1, 1);
  mb.addWeld(b1, b4, {});                 // b1 + b4: one body with two boxes
  mb.excludeBoxPair(box[0], box[1]);      // a parent-child pair
  mb.excludeBoxPair(box[4], box[2]);      // b1+b4 vs b2: box 1-2 still collides
  mb.excludeBoxPair(box[0], box[3]);      // a pair two joints apart
  const engine::Model m = mb.build();
  std::set<std::pair<int, int>> expected(m.box_pairs.begin(), m.box_pairs.end());
  ASSERT_EQ(expected, (std::set<std::pair<int, int>>{{0, 2}, {0, 4}, {1, 2}, {1, 3}, {2, 3}, {3, 4}}));

  peers::BulletModel bullet(m);
  btMultiBody& body = bullet.multiBody();
  body.getBaseCollider()->setCollisionFlags(btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  for (int i = 0; i < body.getNumLinks(); ++i)
    if (body.getLink(i).m_collider) body.getLink(i).m_collider->setCollisionFlags(btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  g_touching.clear();
  gContactAddedCallback = recordBoxPair;
  bullet.world().performDiscreteCollisionDetection();
  gContactAddedCallback = nullptr;
  EXPECT_EQ(g_touching, expected);
}

// --- scenario 1 ---------------------------------------------------------------

TEST(Crosscheck, Worm4IsTheSameRobotInBothEngines) {
  const ubot::Robot r = ubot::buildWorm(module(), 4);
  const validation::IdentityResult id = validation::checkIdentity(r.model, 100, 7);
  EXPECT_LE(id.position, 1e-12);
  EXPECT_LE(id.rotation, 1e-12);
  EXPECT_LE(id.cog, 1e-12);
  EXPECT_LE(id.velocity, 1e-12);
}

// --- scenario 2 ---------------------------------------------------------------

TEST(Crosscheck, Worm2ContactFreeAgreesAndConvergesAtFirstOrder) {
  const ubot::Robot r = ubot::buildWorm(module(), 2);
  const std::vector<double> genes = validation::freeFlightGenes(ubot::ControllerType::Wave, r, 1);
  const validation::FreeFlightResult a = validation::checkFreeFlight(r, ubot::ControllerType::Wave, genes, 1e-3, 1.0);
  const validation::FreeFlightResult b = validation::checkFreeFlight(r, ubot::ControllerType::Wave, genes, 1e-4, 1.0);
  // From rest the two Euler variants are one recursion, a step apart: the joints agree.
  EXPECT_LE(a.shifted.joint, 1e-6);
  // At equal steps both are first-order approximations of one solution: 10x smaller dt, 10x smaller difference.
  for (auto [big, small] : {std::pair{a.same_time.joint, b.same_time.joint},
                            std::pair{a.same_time.base_position, b.same_time.base_position},
                            std::pair{a.same_time.base_rotation, b.same_time.base_rotation}}) {
    EXPECT_GT(big / small, 9.0);
    EXPECT_LT(big / small, 11.0);
  }
}

// The continuous answer (RK4 at 1e-4 s on the same ABA, continuous targets):
// each engine approaches it at first order, until a joint reaches a limit,
// which the continuous answer does not have (measured on worm-8, two-joint
// wave of seed 1, dt = 1e-5: ours 2.3e-5 rad, Bullet 1.8e-4).
TEST(Crosscheck, Worm8FreeFlightConvergesToTheContinuousAnswerAtFirstOrder) {
  const ubot::Robot r = ubot::buildWorm(module(), 8);
  const ubot::Controller c = ubot::ControllerType::TwoJointWave;
  const std::vector<double> genes = validation::freeFlightGenes(c, r, 1);
  const validation::ExactFlight exact = validation::exactFreeFlight(validation::freeFlightRobot(r, 1e-3, true, false),
                                                                    c, genes, validation::freeFlightStart(r), 1e-4,
                                                                    1e-3, 1.0);
  // A joint is dragged out of its range before 1 s: 0.46 s (the explanation of the stall below).
  EXPECT_GT(exact.within_limits, 300);
  EXPECT_LT(exact.within_limits, 1000);
  const auto a = validation::checkFreeFlight(r, c, genes, 1e-3, 1.0, {}, true, false, &exact);
  const auto b = validation::checkFreeFlight(r, c, genes, 1e-4, 1.0, {}, true, false, &exact);
  EXPECT_LT(exact.joint_error, 1e-2 * b.ours_exact.joint);  // RK4's own error is far below what it measures
  for (auto [big, small] : {std::pair{a.ours_exact.joint, b.ours_exact.joint},
                            std::pair{a.bullet_exact.joint, b.bullet_exact.joint},
                            std::pair{a.ours_exact.base_rotation, b.ours_exact.base_rotation},
                            std::pair{a.bullet_exact.base_rotation, b.bullet_exact.base_rotation}}) {
    EXPECT_GT(big / small, 8.0);
    EXPECT_LT(big / small, 12.0);
  }
  EXPECT_LT(b.ours_exact.joint, b.bullet_exact.joint);
}

// The two-joint wave's contact-free difference stalls at 1.4e-3 rad as dt
// falls from 1e-4 to 1e-5 because a joint reaches its limit (a stiff
// spring-damper in ours, a rigid constraint in Bullet: two models, one
// answer each as dt -> 0). With the limits out of reach it falls 10x.
TEST(Crosscheck, Worm8TwoJointStallIsTheJointLimit) {
  const ubot::Controller c = ubot::ControllerType::TwoJointWave;
  ubot::Robot spec = ubot::buildWorm(module(), 8);
  const std::vector<double> genes = validation::freeFlightGenes(c, spec, 1);
  ubot::Robot wide = spec;
  for (int j = 0; j < wide.model.numJoints(); ++j) {
    wide.model.q_min[j] = -170 * std::numbers::pi / 180;
    wide.model.q_max[j] = 170 * std::numbers::pi / 180;
  }
  const double stalled = validation::checkFreeFlight(spec, c, genes, 1e-4, 1.0).same_time.joint /
                         validation::checkFreeFlight(spec, c, genes, 1e-5, 1.0).same_time.joint;
  const double free = validation::checkFreeFlight(wide, c, genes, 1e-4, 1.0).same_time.joint /
                      validation::checkFreeFlight(wide, c, genes, 1e-5, 1.0).same_time.joint;
  EXPECT_LT(stalled, 3.0);  // measured 1.65
  EXPECT_GT(free, 8.0);     // measured 9.7
  EXPECT_LT(free, 12.0);
}

// With the root held and no gravity, only the joint dynamics are left: the
// two recursions coincide a step apart, so they agree to round-off (measured
// 2.7e-15 rad on worm-8), while at equal steps they differ by h |qd|.
TEST(Crosscheck, Worm4JointDynamicsWithTheRootHeldAgreeToRoundOff) {
  const ubot::Robot r = ubot::buildWorm(module(), 4);
  const std::vector<double> genes = validation::freeFlightGenes(ubot::ControllerType::TwoJointWave, r, 3);
  const validation::FreeFlightResult a =
      validation::checkFreeFlight(r, ubot::ControllerType::TwoJointWave, genes, 1e-3, 1.0, {}, false, true);
  EXPECT_LE(a.shifted.joint, 1e-12);
  EXPECT_GT(a.same_time.joint, 1e-4);  // the comparison is not vacuous: the joints move
}

// --- scenario 3, Bullet's side ------------------------------------------------

// Bullet's rigid contacts with semi-implicit Euler have exact discrete answers:
// no penetration, no creep, a slide that stops v h / 2 short, and an incline
// slide a t h / 2 long (x_n = a h^2 n (n + 1) / 2).
TEST(Crosscheck, BulletBoxContactsMatchTheAnalyticAnswers) {
  engine::Options world = module().options;
  world.dt = 1e-3;
  const double h = world.dt, mu = world.contact.ground_friction, g = world.gravity.norm();
  const std::vector<validation::ContactCase> c = validation::checkSimpleContacts(world, 0.3, Vec3(0.08, 0.08, 0.08));
  ASSERT_EQ(c.size(), 4u);
  EXPECT_NEAR(c[0].bullet, 0.0, 1e-9) << c[0].name;
  EXPECT_NEAR(c[1].bullet, c[1].analytic - 1.0 * h / 2, mu * g * h * h) << c[1].name;  // the last, partial step
  EXPECT_NEAR(c[2].bullet, 0.0, 1e-9) << c[2].name;
  const double th = 40 * std::numbers::pi / 180, a = g * (std::sin(th) - mu * std::cos(th));
  EXPECT_NEAR(c[3].bullet, c[3].analytic + a * 1.0 * h / 2, 1e-9) << c[3].name;
}

// --- scenario 4 and the command ----------------------------------------------

TEST(Crosscheck, GaitReportFinishesForFiveControllers) {
  const cli::Result r = cli::run("crosscheck --robot worm-2 --controller wave --count 5 --seconds 2 --scenarios 4 --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const auto& gaits = j.at("gaits");
  ASSERT_EQ(gaits.at("runs").size(), 5u);
  for (const auto& run : gaits.at("runs"))
    for (const char* k : {"ours", "ours_half", "bullet", "bullet_half"})
      EXPECT_TRUE(std::isfinite(run.at(k).get<double>())) << k;
  EXPECT_EQ(gaits.at("ours_vs_bullet").at("n").get<int>(), 5);
  const cli::Result text = cli::run("crosscheck --robot worm-2 --controller wave --count 5 --seconds 2 --scenarios 4 --worst 2");
  ASSERT_EQ(text.code, 0) << text.out;
  EXPECT_NE(text.out.find("ours vs Bullet"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("worst agreement"), std::string::npos) << text.out;
}

// The library without the command: only the scenarios asked for run, the
// observer hears of each as it ends, and the text and JSON hold just those.
TEST(Crosscheck, RunReportsOnlyTheScenariosAskedFor) {
  validation::CrosscheckOptions o;
  o.robot = "worm-2";
  o.controller = "wave";
  o.scenarios = {1, 3};
  std::vector<int> finished;
  validation::CrosscheckObserver observe;
  observe.finished = [&](const validation::CrosscheckReport&, int scenario) { finished.push_back(scenario); };
  const validation::CrosscheckReport r = validation::runCrosscheck(o, observe);
  EXPECT_EQ(finished, (std::vector<int>{1, 3}));
  ASSERT_TRUE(r.identity && r.simple_contacts);
  EXPECT_FALSE(r.contact_free || r.gaits);
  EXPECT_TRUE(r.identity->pass);
  EXPECT_EQ(r.exitStatus(), 0);
  EXPECT_EQ(r.simple_contacts->cases.size(), 4u);
  const std::string text = validation::crosscheckText(r);
  EXPECT_NE(text.find("1. Model identity"), std::string::npos) << text;
  EXPECT_NE(text.find("3. Simple contacts"), std::string::npos) << text;
  EXPECT_EQ(text.find("4. Gaits"), std::string::npos) << text;
  const nlohmann::json j = validation::crosscheckJson(r);
  EXPECT_EQ(j.at("robot"), "worm-2");
  EXPECT_TRUE(j.contains("identity") && j.contains("simple_contacts"));
  EXPECT_FALSE(j.contains("contact_free") || j.contains("gaits"));
}

TEST(Crosscheck, BadOptionsGiveOneLineAndExitCode2) {
  for (const char* args : {"crosscheck --reference ode", "crosscheck --reference mujoco --scenarios 1,4",
                           "crosscheck --count 1", "crosscheck --scenarios 7", "crosscheck --dt 0"}) {
    const cli::Result r = cli::run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << "\n" << r.out;
  }
}

}  // namespace

// --- scenario 5 --------------------------------------------------------------

namespace {

validation::DivergenceResult divergenceOfWorm2(const validation::DivergenceSettings& s) {
  const ubot::Robot r = ubot::buildWorm(ubot::loadModuleDescription(ubot::defaultModuleFile()), 2);
  return validation::measureDivergence(r, ubot::ControllerType::Wave, 3, 7, 2.0, "bullet", s);
}

}  // namespace

// Known answers: a nudge of 0 never parts an engine from itself (the same
// genes give the same bits), a threshold of 0 parts ours from Bullet at the
// first sample (two engines never agree to every bit), and one of 1 km
// never parts anything.
TEST(Divergence, PartsWhatDiffersAndNothingElse) {
  validation::DivergenceSettings s;
  s.nudge = 0;
  s.threshold = 0;
  const validation::DivergenceResult zero = divergenceOfWorm2(s);
  ASSERT_EQ(zero.runs.size(), 3u);
  EXPECT_EQ(zero.failed, 0);
  for (const auto& run : zero.runs) {
    EXPECT_TRUE(std::isnan(run.parted[validation::kOursNudged]));
    EXPECT_TRUE(std::isnan(run.parted[validation::kReferenceNudged]));
    EXPECT_DOUBLE_EQ(run.parted[validation::kOursVsReference], s.sample_period);
    EXPECT_DOUBLE_EQ(run.parted[validation::kOursHalf], s.sample_period);
  }
  EXPECT_EQ(zero.never[validation::kOursNudged], 1.0);
  EXPECT_EQ(zero.never[validation::kOursVsReference], 0.0);
  EXPECT_EQ(zero.sooner_than_reference_chaos, 1.0);  // the reference never parts from itself here
  s.nudge = 1e-9;
  s.threshold = 1e3;
  const validation::DivergenceResult far = divergenceOfWorm2(s);
  for (int p = 0; p < validation::kPairs; ++p) EXPECT_EQ(far.never[p], 1.0) << p;
  EXPECT_DOUBLE_EQ(far.median_parted[validation::kOursVsReference], 2.0);  // never: counted at the end
  // The events are those of our own run: the same whatever the threshold.
  for (int b = 0; b < validation::kDivergenceEvents; ++b) EXPECT_EQ(far.anytime[b], zero.anytime[b]) << b;
  EXPECT_GT(zero.anytime[2], 0.0);  // a wave-driven worm-2 slides somewhere
}
