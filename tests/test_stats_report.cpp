// The pattern count of ubot stats on hand-made censuses: the mean per
// experiment and the CSV rows, in the comparison's long form.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "search/run_files.hpp"
#include "ubot/stats_report.hpp"

namespace {

using ubot::Pattern;

ubot::RunPatterns runWith(std::size_t run, std::vector<Pattern> distinct) {
  ubot::RunPatterns r;
  r.run = run;
  r.distinct = std::move(distinct);
  return r;
}

TEST(StatsReport, MeanPatternCountAndCsvRows) {
  ubot::ExperimentPatterns e;
  e.dir = "exp";
  e.runs = {runWith(0, {}), runWith(2, {Pattern::Caterpillar, Pattern::Other}),
            runWith(3, {Pattern::Caterpillar, Pattern::RollingLoop, Pattern::LateralRolling, Pattern::Sidewinding,
                        Pattern::Circling})};
  e.runs_with = {1, 0, 1, 0, 1};
  EXPECT_DOUBLE_EQ(ubot::meanPatternCount(e), 7.0 / 3);
  EXPECT_TRUE(std::isnan(ubot::meanPatternCount(ubot::ExperimentPatterns{})));

  ubot::StatsReport r;
  const std::string without = ubot::statsCsv(r);
  EXPECT_EQ(without, ubot::search::comparisonCsv(r.comparison));
  r.patterns.push_back(e);
  const std::string csv = ubot::statsCsv(r);
  ASSERT_EQ(csv.substr(0, without.size()), without);
  EXPECT_EQ(csv.substr(without.size()),
            "exp,,,patterns_mean," + ubot::search::exactNumber(7.0 / 3) + "\n"
            "exp,,,runs_with_0_patterns,1\n"
            "exp,,,runs_with_1_patterns,0\n"
            "exp,,,runs_with_2_patterns,1\n"
            "exp,,,runs_with_3_patterns,0\n"
            "exp,,,runs_with_more_than_3_patterns,1\n"
            "exp,,0,patterns,0\n"
            "exp,,2,patterns,2\n"
            "exp,,3,patterns,5\n");
}

}  // namespace
