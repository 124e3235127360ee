#pragma once
// A trajectory made small enough to inline in a web page (docs/report.md,
// "Encoding"): resampled to kReplayRate, every position and quaternion
// quantised to a little-endian int16, the whole as base64.
#include <nlohmann/json.hpp>
#include <string>

#include "trajectory.hpp"

namespace ubot {

inline constexpr double kReplayRate = 25.0;  // Hz: smooth to the eye, half of kTrajectoryRate

// {"rate", "samples", "boxes", "half": [hx, hy, hz per box], "unit", "ground",
//  "data": base64 of int16 per sample: COG x y z, then per box centre x y z
//  (in units of "unit" m) and the quaternion's smallest three components
//  (trajectory_encoding.cpp)}.
// Samples are taken from t every round(source rate / rate); at least one.
nlohmann::json encodeTrajectory(const Trajectory& t, double rate = kReplayRate);

// The inverse, for tests: positions to within unit / 2, rotations to 1e-4 rad.
Trajectory decodeTrajectory(const nlohmann::json& encoded);

std::string base64Encode(const std::string& bytes);
std::string base64Decode(const std::string& text);

}  // namespace ubot
