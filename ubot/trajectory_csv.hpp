#pragma once
// Reads back the poses `ubot sim --trajectory` writes (t,body,x,y,z,qw,qx,qy,qz,
// one row per builder body per sample) as a Trajectory of the robot's boxes.
#include <string>

#include "robot.hpp"
#include "trajectory.hpp"

namespace ubot {

// InputError naming the file and line for a missing file, a bad header or
// row, a body the robot does not have, or a sample missing one of its bodies.
Trajectory readPoseCsv(const Robot& r, const std::string& path);

}  // namespace ubot
