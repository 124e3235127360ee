#pragma once
// The cross-check of our engine against Bullet (docs/validation.md): four
// scenarios, each run on the same engine::Model in both engines.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bench/peers/bullet_model.hpp"
#include "crosscheck_stats.hpp"
#include "ubot/behaviour.hpp"
#include "ubot/controller.hpp"

namespace validation {

// The reference engine: our Model built in Bullet (bench/peers).
using peers::BulletModel;
using peers::BulletSettings;

// Count rows of random genes, uniform in the spec's gene ranges, from a
// std::mt19937_64 seeded with `seed`; row-major.
std::vector<double> randomGenes(const ubot::Controller& c, const ubot::Robot& r, int count, std::uint64_t seed);

// The robot stepped at dt (each engine is also run against itself at dt / 2).
ubot::Robot steppedAt(const ubot::Robot& r, double dt);
// "Bullet", "MuJoCo": a reference's name as people write it.
std::string referenceLabel(const std::string& reference);

// 1. Model identity: random root poses, velocities and joint states set in
// both engines; every builder body's pose, every body's velocity and the COG.
struct IdentityResult {
  int samples = 0;
  double position = 0;  // m, largest body-origin distance
  double rotation = 0;  // rad, largest angle between the two body rotations
  double cog = 0;       // m
  double velocity = 0;  // largest difference of a body's angular (rad/s) or COM (m/s) velocity
};
IdentityResult checkIdentity(const engine::Model& m, int samples, std::uint64_t seed, const BulletSettings& bs = {});

// 2. Contact-free: no ground and no self-contacts, gravity on, the robot
// released at rest 1 m up and driven by a controller; the largest differences
// over time. `same_time` compares the states after the same number of steps;
// `shifted` compares ours after step k+1 with Bullet's after step k (from rest,
// the positions-first and velocities-first Euler schemes are the same
// recursion one step apart; see docs/validation.md).
struct FreeFlightDiff {
  double joint = 0;          // rad
  double base_position = 0;  // m, root body origin
  double base_rotation = 0;  // rad
};
struct FreeFlightResult {
  double dt = 0, seconds = 0;
  FreeFlightDiff same_time, shifted;
  // Largest angular momentum about the COM over time (kg m^2/s); exactly 0 in
  // the continuous problem (released at rest, uniform gravity).
  double ours_momentum = 0, bullet_momentum = 0;
  // Against the continuous answer (free_flight_exact.hpp) at its samples, when given one.
  FreeFlightDiff ours_exact, bullet_exact;
};
struct ExactFlight;
FreeFlightResult checkFreeFlight(const ubot::Robot& r, const ubot::Controller& c, const std::vector<double>& genes,
                                 double dt, double seconds, const BulletSettings& bs = {}, bool gravity = true,
                                 bool fixed_base = false, const ExactFlight* exact = nullptr);
// The robot and start of scenario 2: no ground or self-contacts, released at rest 1 m up.
ubot::Robot freeFlightRobot(const ubot::Robot& r, double dt, bool gravity, bool fixed_base);
engine::RobotState freeFlightStart(const ubot::Robot& r);
// Genes for scenario 2: from the spec's ranges but |offset| + amplitude <= 1 rad,
// so that the targets stay clear of the limits (a saturated servo can still be
// dragged to one: the two-joint wave of seed 1 reaches -90 deg at 0.47 s).
std::vector<double> freeFlightGenes(const ubot::Controller& c, const ubot::Robot& r, std::uint64_t seed);

// 3. One box on the ground against the analytic answers.
struct ContactCase {
  std::string name, unit, analytic_note;
  double analytic = 0, ours = 0, bullet = 0;
};
// world: gravity, ground friction, dt and our contact settings; the box: mass and full size.
std::vector<ContactCase> checkSimpleContacts(const engine::Options& world, double mass, const engine::Vec3& size,
                                             const BulletSettings& bs = {});

// 4. Gaits: behaviour 4 (distance after `seconds`) of `count` random
// controllers in ours and in a reference engine (bench/peers: "bullet" or
// "mujoco", as `ubot sim --engine` runs it), and each against itself at dt / 2.
struct GaitRun {
  std::vector<double> genes;
  double ours = 0, ours_half = 0, reference = 0, reference_half = 0;  // m
  bool failed = false;  // a run diverged in either engine (kept, with its last distance)
};
struct GaitResult {
  std::string reference;  // the peer's name
  double dt = 0, seconds = 0;
  std::vector<GaitRun> runs;
  Agreement ours_vs_reference, reference_half_vs_reference, ours_half_vs_ours, ours_half_vs_reference_half;
  int failed = 0;
};
// `progress`, if set, is called with the number of controllers done (in
// steps of the batches it runs). InputError when the reference is not built.
GaitResult compareGaits(const ubot::Robot& r, const ubot::Controller& c, int count, std::uint64_t seed, double dt,
                        double seconds, double sample_period, const std::string& reference = "bullet",
                        const std::function<void(int)>& progress = {});

}  // namespace validation
