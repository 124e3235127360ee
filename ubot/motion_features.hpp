#pragma once
// Motion features of one gait from its trajectory (docs/patterns.md gives
// every equation): how the boxes turn, how the COG moves relative to the
// body, how the body touches itself and the ground.
#include <string>
#include <vector>

#include "trajectory.hpp"

namespace ubot {

struct MotionFeatures {
  double distance = 0;            // m, |COG_xy(end) - COG_xy(0)|
  double path_length = 0;         // m, sum of the COG's horizontal steps
  double roll_turns = 0;          // turns about the horizontal axis across travel (d x z), end over end
  double twist_turns = 0;         // turns about the travel axis d
  double heading_turns = 0;       // turns about the vertical z
  double body_axis_turns = 0;     // turns about the (moving, horizontal) body axis
  double axial_displacement = 0;  // m, net COG motion along the body axis
  double lateral_displacement = 0;  // m, net COG motion across the body axis
  double lateral_ratio = 0;       // 1, lateral / max(axial, kRatioFloor)
  double lateral_wave = 0;        // m, mean over boxes of the time std of the horizontal offset from the body axis
  double vertical_wave = 0;       // m, mean over boxes of the time std of the height above the body's mean height
  double head_tail_min = 0;       // m, min over time of |centre(first box) - centre(last box)|
  double head_tail_mean = 0;      // m, its mean
  double loop_fraction = 0;       // 1, fraction of samples with the head-tail distance below contact
  double height_amplitude = 0;    // m, amplitude of the COG height's dominant DFT component
  double height_frequency = 0;    // Hz, its frequency
  double contact_duty = 0;        // 1, mean over boxes of the fraction of samples touching the ground
  double contact_duty_min = 0;    // 1, the least touching box's fraction
  double contact_duty_max = 0;    // 1, the most touching box's fraction
  double final_tilt = 0;          // rad, the mean "up" axis' angle from vertical at the end
  double fall_fraction = 0;       // 1, fraction of the last kFallWindow s with that angle above kFallAngle
  double turning_radius = 0;      // m, radius of the circle fitted to the COG path (capped at kMaxRadius)
  double straightness = 0;        // 1, distance / length of the COG path sampled every kPathPeriod
  double path_turns = 0;          // turns, signed turning of that path's direction (one lap of a circle is 1)
  double path_steadiness = 0;     // 1, |path_turns| / its unsigned total: 1 when the path always turns one way
};

struct NamedFeature {
  const char* name;
  const char* unit;
  double value;
};

// Every feature with its name (snake_case, as in the struct) and unit, in the struct's order.
std::vector<NamedFeature> namedFeatures(const MotionFeatures& f);

// Features of a trajectory of at least two samples with the same box count
// in every sample (std::invalid_argument otherwise). Box 0 is the head and
// the last box the tail.
MotionFeatures motionFeatures(const Trajectory& tr);

}  // namespace ubot
