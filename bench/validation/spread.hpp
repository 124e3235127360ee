#pragma once
// Scenario 6 of the cross-check: the reference engine against itself under
// other settings a careful user might have chosen (bench/peers' variants:
// MuJoCo's cones, solref, noslip, integrator; Bullet's own defaults), beside
// its own dt/2 and beside ours, on the same random controllers. The goal of
// scenario 4 asks ours to rank gaits as R ranks them at dt/2; this says how
// R ranks them when set otherwise (docs/reference-spread.md).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "crosscheck_stats.hpp"
#include "ubot/controller.hpp"

namespace validation {

// One column of distances, compared with the reference as benched.
struct SpreadRow {
  std::string name;              // "MuJoCo dt/2", "ours", "ours dt/2", or a variant's name
  std::vector<double> distance;  // m, behaviour 4 of each controller
  Agreement vs_reference;        // this column against R as benched
  Interval minus_half;           // rho(this, R) - rho(R dt/2, R), paired bootstrap 95 %
  Interval ours_minus;           // rho(ours, R) - rho(this, R), likewise
  int failed = 0;                // runs that diverged in this column (kept at their last sample)
};

struct SpreadResult {
  std::string reference;          // the peer's name
  double dt = 0, seconds = 0;
  std::vector<std::vector<double>> genes;  // per controller
  std::vector<double> reference_distance;  // m, R as benched
  int reference_failed = 0;
  std::vector<SpreadRow> rows;             // R dt/2, ours, ours dt/2, then each variant of R
  int resamples = 0;
  // A rescored report (rescoreSpread): ours' step and module file; 0 and ""
  // for a report as measured (ours at dt, the run's module file).
  double ours_dt = 0;
  std::string ours_module;
};

constexpr int kSpreadResamples = 10000;  // the bootstrap's, unless told otherwise

// `progress`, if set, hears how many of the columns are done (of 4 + variants).
// Without `variants` only R, R dt/2, ours and ours dt/2 run: the goal's gap
// at scenario 4's cost, with scenario 6's intervals.
SpreadResult measureSpread(const ubot::Robot& r, const ubot::Controller& c, int count, std::uint64_t seed, double dt,
                           double seconds, double sample_period, const std::string& reference,
                           const std::function<void(int done, int of)>& progress = {}, int resamples = kSpreadResamples,
                           bool variants = true);

// Each row's agreement and intervals from the distances: against R as
// benched, against R dt/2 (rows[0]) and against ours (rows[1]).
void scoreSpread(SpreadResult& s, std::uint64_t seed);

// A stored report (readSpreadReport) with ours and ours dt/2 run again on its
// controllers in `r` (its module file and step; dt/2 of that step), every
// column of the reference kept as stored, every row scored again. With the
// robot the report was made with, the report comes back as it was.
SpreadResult rescoreSpread(SpreadResult report, const ubot::Robot& r, const ubot::Controller& c, double sample_period,
                           std::uint64_t seed);

}  // namespace validation
