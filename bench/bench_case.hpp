#pragma once
// One `ubot bench` case: a robot, a controller and one gene row per robot,
// run as whole episodes from rest in the zero pose, the same in every engine;
// and what each engine reports about its run (docs/performance.md).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ubot/controller.hpp"
#include "ubot/module_description.hpp"
#include "ubot/robot.hpp"

namespace bench {

struct BenchCase {
  ubot::Robot robot;
  ubot::Controller controller = ubot::ControllerType::TwoJointWave;
  int batch = 20;        // robots, each with its own genes
  int threads = 1;       // for every engine (runBench sets tbb::global_control)
  double seconds = 10;   // episode length
  int repetitions = 7;   // timed runs of the whole batch
  std::uint64_t seed = 1;
  std::vector<double> genes;  // batch rows of geneCount() values, row-major
  // MuJoCo's solref time constant for contacts and joint limits (s): the
  // bench's 4 ms unless asked otherwise (--mujoco-timeconst; 0.02 is MuJoCo's own).
  double mujoco_timeconst = 0.004;
  // The module's box (its first colliding body), for the resting-penetration figure.
  double box_mass = 0.3;                                   // kg
  engine::Vec3 box_size = engine::Vec3::Constant(0.08);    // m, full size

  long steps() const;  // dt steps per episode
  int geneCount() const;
  const double* genesOf(int robot) const { return genes.data() + static_cast<std::size_t>(robot) * geneCount(); }
};

// count rows of genes, uniform in the controller's gene ranges, drawn row by
// row and gene by gene from std::mt19937_64(seed) (as the cross-check draws).
std::vector<double> uniformGenes(const ubot::Controller& c, const ubot::Robot& r, int count, std::uint64_t seed);

// The module's box: the first body of the module file with a collision box;
// nullptr when none has one.
const ubot::BodySpec* moduleBox(const ubot::ModuleDescription& d);

// Penetration depths of contact points, over every point of every step.
struct DepthStats {
  long points = 0;
  double sum = 0, max = 0;  // m
  void add(double depth);
  void merge(const DepthStats& o);
  double mean() const { return points > 0 ? sum / points : 0.0; }
};

struct EngineResult {
  std::string engine;    // "ours", "mujoco", "bullet"
  std::string version;   // of the peer library, "" for ours
  std::string settings;  // one line: how it was configured
  long robot_steps = 0;       // per repetition: batch x steps
  std::vector<double> wall;   // s, per repetition
  double mean_contacts = 0;   // contact points per robot per step (each engine's own count)
  std::vector<double> distance;  // m, per robot: how far its COG moved in the plane; NaN if unknown (failed)
  int failed = 0;             // robots that diverged (frozen from then on)
  // Penetration of ground and of box-box contact points (when measured).
  std::optional<DepthStats> ground_depth, self_depth;
  std::optional<double> resting_box_depth;  // m: one 80-mm box at rest after 1 s
};

struct Spread {
  double median = 0, min = 0, max = 0;
};
// Median of the finite values (0 when there are none).
double median(std::vector<double> x);
// Robot-steps per second over the repetitions.
Spread robotStepsPerSecond(const EngineResult& r);

// Runs `repetitions` times: prepare(k) untimed, then run(k) timed. Returns
// the wall time of each run, in s.
std::vector<double> timeRepetitions(int repetitions, const std::function<void(int)>& prepare,
                                    const std::function<void(int)>& run);

// f(robot) for every robot of the batch; on oneTBB's threads when threads > 1.
void forEachRobot(int batch, int threads, const std::function<void(int)>& f);

// Our engine: ubot::runEpisodes on the whole batch, timed as a whole.
EngineResult runOurs(const BenchCase& c);

// An extra, untimed run of our episodes that records the depth of every box
// vertex below the ground after every step.
DepthStats oursGroundDepth(const BenchCase& c);

}  // namespace bench
