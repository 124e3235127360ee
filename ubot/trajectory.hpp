#pragma once
// A gait's trajectory: the pose of every collision box of a robot, and its
// COG, sampled at a fixed rate through an episode. Re-simulated from genes,
// or built by hand (tests feed synthetic ones to the motion features).
#include <vector>

#include "controller.hpp"
#include "episode.hpp"
#include "robot.hpp"

namespace ubot {

struct BoxPose {
  engine::Vec3 p = engine::Vec3::Zero();          // box centre in W, m
  engine::Quat q = engine::Quat::Identity();      // box frame in W, unit
};

struct TrajectorySample {
  double t = 0;                                   // s
  engine::Vec3 cog = engine::Vec3::Zero();        // robot COG in W, m
  std::vector<BoxPose> boxes;                     // one per box, the model's box order
};

struct Trajectory {
  std::vector<engine::Vec3> half;                 // per box, half extents in its frame, m
  double ground_height = 0;                       // m, the ground plane z = ground_height
  std::vector<TrajectorySample> samples;          // equally spaced in t
};

inline constexpr double kTrajectoryRate = 50.0;   // Hz, the sampling rate of sampleTrajectory

// The COG as the mean of the box centres (for synthetic trajectories of
// equal boxes).
engine::Vec3 meanBoxCentre(const TrajectorySample& s);

// One episode of robot r under controller c with genes (geneRanges(c, r).size()
// values) from rest, sampled at t = 0 and every 1/kTrajectoryRate s after
// (rounded to whole steps). InputError for bad genes.
Trajectory sampleTrajectory(const Robot& r, const Controller& c, const double* genes, const EpisodeSettings& s);

}  // namespace ubot
