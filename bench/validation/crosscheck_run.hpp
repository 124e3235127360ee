#pragma once
// `ubot crosscheck` as a library: the scenarios of crosscheck.hpp for one
// robot and controller of the module file, their results in one plain struct
// (crosscheck_format.hpp turns it into the text or the JSON report).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "crosscheck.hpp"
#include "free_flight_exact.hpp"
#include "crosscheck_options.hpp"
#include "divergence.hpp"
#include "spread.hpp"

namespace validation {

inline constexpr double kIdentityTolerance = 1e-12;  // scenario 1 passes at or below this
inline constexpr int kIdentitySamples = 100;         // random states of scenario 1
inline constexpr double kFreeFlightSeconds = 1.0;    // length of scenario 2's runs

// Every result carries the wall time its scenario took (s).
struct IdentityReport {
  IdentityResult result;
  double largest = 0;  // the largest of its four differences
  bool pass = false;   // largest <= kIdentityTolerance
  double wall_seconds = 0;
};

struct ContactFreeReport {
  std::vector<double> genes;             // freeFlightGenes of the seed
  double seconds = kFreeFlightSeconds;
  std::vector<FreeFlightResult> runs;    // at dt, dt / 10, dt / 100
  FreeFlightResult gravity_off;          // at dt: separates the drift of angular momentum
  FreeFlightResult root_held;            // at dt, gravity off: the joint dynamics alone
  ExactFlight exact;                     // the continuous answer, RK4 at dt / 10, sampled every dt
  double wall_seconds = 0;
};

struct SimpleContactsReport {
  double box_mass = 0;                                // kg, the module's box
  engine::Vec3 box_size = engine::Vec3::Zero();       // m, full size
  double friction = 0;                                // ground friction coefficient
  std::vector<ContactCase> cases;
  double wall_seconds = 0;
};

struct GaitReport {
  int count = 0;
  GaitResult result;
  std::vector<int> worst;  // indices into result.runs: the largest |ours - reference| first, at most `worst`
  double wall_seconds = 0;
};

struct CrosscheckReport {
  std::string robot, controller;
  std::uint64_t seed = 1;
  double dt = 0;  // s
  std::string reference = "bullet";  // the peer's name
  BulletSettings bullet;             // when the reference is Bullet
  // The scenarios that ran.
  std::optional<IdentityReport> identity;
  std::optional<ContactFreeReport> contact_free;
  std::optional<SimpleContactsReport> simple_contacts;
  std::optional<GaitReport> gaits;
  std::optional<DivergenceResult> divergence;  // scenario 5
  double divergence_wall_seconds = 0;
  std::optional<SpreadResult> spread;          // scenario 6
  double spread_wall_seconds = 0;

  // 1 when scenario 1 ran and missed its tolerance, else 0.
  int exitStatus() const { return identity && !identity->pass ? 1 : 0; }
};

// Calls made while the scenarios run (each may be empty).
struct CrosscheckObserver {
  std::function<void(const CrosscheckReport&)> started;                // robot, controller, dt set
  std::function<void(const CrosscheckReport&, int scenario)> finished; // that scenario's result set
  std::function<void(int done)> gait_progress;                         // scenario 4's controllers done
  std::function<void(int done, int of)> spread_progress;               // scenario 6's columns done
};

CrosscheckReport runCrosscheck(const CrosscheckOptions& o, const CrosscheckObserver& observe = {});

}  // namespace validation
