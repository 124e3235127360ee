#pragma once
// A picture of a gait for a person to name (docs/patterns.md, "Labelled
// gaits"): the robot at equally spaced instants in three orthographic views
// (from above, from the right of its travel, from ahead), the first two again
// over the last second, each centred on the COG over a grid fixed to the
// ground, and the whole COG path from above. It shows nothing the classifier
// computed, so a label given from it is independent of the rules.
#include <string>

#include "trajectory.hpp"

namespace ubot {

struct StripOptions {
  int frames = 10;        // instants, equally spaced from t = 0 to the end
  double panel_px = 150;  // width and height of one view of one instant
  double close_seconds = 1.0;  // two more rows: from above and the side over the episode's last seconds
  std::string title;      // printed above (e.g. where the gait comes from)
};

// SVG text. Boxes are coloured head (red) to tail (blue); a black dot marks
// the centre of each box's face that pointed up at t = 0, so turning over
// shows. InputError for a trajectory of fewer than two samples.
std::string drawGaitStripSvg(const Trajectory& t, const StripOptions& o);

}  // namespace ubot
