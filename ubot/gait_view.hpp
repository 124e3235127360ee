#pragma once
// `ubot view`: a page with the 3-D replay of one gait (docs/report.md).
#include <nlohmann/json.hpp>
#include <string>

#include "trajectory.hpp"

namespace ubot {

struct GaitViewInput {
  std::string title;       // e.g. the robot, controller and genes
  std::string robot, controller;
  Trajectory trajectory;   // at any rate: it is resampled to kReplayRate
};

// The page's bytes; InputError for a missing JavaScript library.
std::string gaitViewHtml(const GaitViewInput& g);

// The JSON of one replay as the page's scripts read it.
nlohmann::json replayJson(const std::string& title, const Trajectory& t, double distance);

}  // namespace ubot
