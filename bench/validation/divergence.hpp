#pragma once
// Scenario 5 of the cross-check: when two engines' gaits part ways, and why.
// For each random controller the COG path in ours and in the reference, each
// also at dt/2 and with one gene moved by 1e-9; the time at which two paths
// first lie more than a threshold apart; and what our engine was doing just
// before ours and the reference parted (box-box contact, a joint at its
// limit, a sliding ground point), against how often it does so at any time.
// A pair of engines that part no sooner than one engine parts from itself
// under a 1e-9 nudge differ by chaos, not by model (docs/validation.md).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ubot/controller.hpp"

namespace validation {

struct DivergenceSettings {
  double sample_period = 0.01;  // s between COG samples
  double threshold = 0.01;      // m: two paths have parted once their COGs are this far apart in the plane
  double window = 0.25;         // s before the parting in which events are looked for
  double nudge = 1e-9;          // rad, added to gene p1 (or taken off, at its upper bound)
};

// The events of our engine, one bit each, per sample period.
enum DivergenceEvent : unsigned { kBoxBox = 1, kLimit = 2, kSlip = 4 };
inline constexpr int kDivergenceEvents = 3;
const char* divergenceEventName(int bit_index);  // "box-box contact", ...

// The pairs of paths compared, in this order.
enum DivergencePair { kOursVsReference, kOursHalf, kOursNudged, kReferenceHalf, kReferenceNudged, kPairs };
std::string divergencePairName(int pair, const std::string& reference);  // "ours vs Bullet", ...

struct DivergenceRun {
  std::vector<double> genes;
  double parted[kPairs];  // s; NaN: never within the episode
  unsigned before = 0;    // events in the window before ours and the reference parted (0 if they never did)
  bool failed = false;    // a path diverged numerically (the run is left out of the figures)
};

struct DivergenceResult {
  std::string reference;
  double seconds = 0;
  DivergenceSettings settings;
  std::vector<DivergenceRun> runs;
  // Over the runs that did not fail:
  double median_parted[kPairs];  // s, a run that never parted counted as parting at the end
  double never[kPairs];          // fraction that never parted
  // Fraction of parting runs with the event in the window before the parting,
  // and the fraction of all windows of every run (sliding by one sample) with it.
  double at_parting[kDivergenceEvents], anytime[kDivergenceEvents];
  // Fraction of runs in which ours and the reference part sooner than the
  // reference parts from its own nudged path: a difference of model, not chaos.
  double sooner_than_reference_chaos = 0;
  int failed = 0;
};

// `progress`, if set, hears the number of controllers done.
DivergenceResult measureDivergence(const ubot::Robot& r, const ubot::Controller& c, int count, std::uint64_t seed,
                                   double seconds, const std::string& reference, const DivergenceSettings& s = {},
                                   const std::function<void(int)>& progress = {});

}  // namespace validation
