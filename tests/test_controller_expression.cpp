// Controller expressions: the paper's controllers typed as expressions give
// their targets and episodes bit for bit on every catalogue robot; bad
// expressions are refused with the character of the fault; targets that are
// not numbers fail the robot instead of reaching the outputs.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <random>
#include <string>

#include "test_models.hpp"
#include "ubot/catalogue.hpp"
#include "ubot/configuration_json.hpp"
#include "ubot/controller.hpp"
#include "ubot/controller_expression.hpp"
#include "ubot/episode.hpp"
#include "ubot/fitness_oracle.hpp"

namespace {

const ubot::ModuleDescription& desc() {
  static const ubot::ModuleDescription d = testing_models::moduleDescription();
  return d;
}

const std::string kRanges12 = "; p1 in [-pi/2, pi/2]; p2 in [0, pi/2]";
const std::string kPhase = " in [-pi, pi] periodic";

std::string gene(std::size_t k) {
  std::string s = "p";
  return s += std::to_string(k);
}

// The expression form of a built-in controller on robot r, written from the
// equations in controller.hpp (not from their code).
std::string expressionForm(ubot::ControllerType c, const ubot::Robot& r) {
  using ubot::ControllerType;
  if (c == ControllerType::Wave) return "expr:J00 = p1 + p2*sin(w*t + i*p3)" + kRanges12 + "; p3" + kPhase;
  if (c == ControllerType::TwoJointWave)
    return "expr:J00 = p1 + p2*sin(w*t + i*p3); J10 = p1 + p2*sin(w*t + i*p3 + p4)" + kRanges12 + "; p3" + kPhase +
           "; p4" + kPhase;
  std::string s = "expr:", ranges;
  for (std::size_t k = 0; k < r.config.gene_modules.size(); ++k) {
    const std::string a = gene(3 * k + 1), b = gene(3 * k + 2), ph = gene(3 * k + 3);
    s += "J00[" + std::to_string(r.config.gene_modules[k]) + "] = " + a + " + " + b + "*sin(w*t + " + ph + "); ";
    ranges += "; " + a + " in [-pi/2, pi/2]; " + b + " in [0, pi/2]; " + ph + kPhase;
  }
  return s + ranges.substr(2);
}

std::vector<double> randomGenes(const std::vector<ubot::GeneRange>& g, int rows, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> out;
  for (int r = 0; r < rows; ++r)
    for (const ubot::GeneRange& x : g) out.push_back(std::uniform_real_distribution<double>(x.lo, x.hi)(rng));
  return out;
}

std::string faultOf(const std::string& spec, const ubot::Robot* r = nullptr) {
  try {
    const ubot::Controller c = ubot::parseController(spec);
    if (r) ubot::checkControllerFits(c, *r);
  } catch (const ubot::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ControllerExpression, BuiltInsEqualTheirExpressionFormsOnEveryCatalogueRobot) {
  std::vector<std::string> names = ubot::catalogueNames();
  int checked = 0;
  for (const std::string& name : names) {
    const ubot::Robot r = ubot::buildNamedRobot(desc(), name);
    for (ubot::ControllerType c :
         {ubot::ControllerType::Independent, ubot::ControllerType::Wave, ubot::ControllerType::TwoJointWave}) {
      if (!ubot::controllerMismatch(r.config, c).empty()) continue;
      SCOPED_TRACE(name + ", " + ubot::controllerName(c));
      const ubot::Controller e = ubot::parseController(expressionForm(c, r));
      ASSERT_TRUE(e.isExpression());
      const std::vector<ubot::GeneRange> want = ubot::geneRanges(c, r), got = ubot::geneRanges(e, r);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t k = 0; k < got.size(); ++k) {
        EXPECT_EQ(got[k].lo, want[k].lo) << k;
        EXPECT_EQ(got[k].hi, want[k].hi) << k;
        EXPECT_EQ(got[k].periodic, want[k].periodic) << k;
      }
      const std::vector<double> genes = randomGenes(want, 3, 7);
      ubot::ControllerTargets typed(e, r);
      std::vector<double> a(r.model.numJoints()), b(r.model.numJoints());
      for (int row = 0; row < 3; ++row)
        for (double t : {0.0, 0.001, 0.25, 3.333, 9.999}) {
          ubot::controllerTargets(c, r, genes.data() + row * want.size(), t, a.data());
          typed(genes.data() + row * want.size(), t, b.data());
          EXPECT_EQ(a, b) << "row " << row << ", t = " << t;
        }
      // Whole episodes, in a batch of three: every sample bit for bit.
      const ubot::EpisodeSettings s{2.0, 0.5};
      const auto x = ubot::runEpisodes(r, c, genes, 3, s), y = ubot::runEpisodes(r, e, genes, 3, s);
      for (int row = 0; row < 3; ++row) {
        ASSERT_EQ(x[row].cog.size(), y[row].cog.size());
        for (std::size_t k = 0; k < x[row].cog.size(); ++k) {
          EXPECT_EQ(x[row].cog[k].x, y[row].cog[k].x) << row << ", sample " << k;
          EXPECT_EQ(x[row].cog[k].y, y[row].cog[k].y) << row << ", sample " << k;
        }
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 15);  // 7 robots, most with all three controllers
}

// One formula for every joint, j telling J00 from J10, is eq. 10 too.
TEST(ControllerExpression, OneSharedFormulaIsTheTwoJointWave) {
  const ubot::Robot r = ubot::buildWorm(desc(), 8);
  const ubot::Controller e =
      ubot::parseController("expr:p1 + p2*sin(w*t + i*p3 + j*p4)" + kRanges12 + "; p3" + kPhase + "; p4" + kPhase);
  const std::vector<double> genes = randomGenes(ubot::geneRanges(e, r), 5, 11);
  const ubot::EpisodeSettings s{1.0, 0.25};
  const auto x = ubot::runEpisodes(r, ubot::ControllerType::TwoJointWave, genes, 5, s);
  const auto y = ubot::runEpisodes(r, e, genes, 5, s);
  for (int row = 0; row < 5; ++row) EXPECT_EQ(x[row].cog.back().x, y[row].cog.back().x) << row;
}

// Each block of lanes has parsers of its own: a robot's record is the same
// alone, in a batch of three blocks, on one thread or two.
TEST(ControllerExpression, RecordsDoNotDependOnThreadsOrNeighbours) {
  const ubot::Robot r = ubot::buildWorm(desc(), 6);
  const ubot::FitnessOracle oracle(
      r, ubot::parseController("expr:p1*sin(w*t + i*p2) + p3*cos(2*w*t + m*p2)*j; p1 in [0, 1]; p2 in [-pi, pi] "
                               "periodic; p3 in [-0.5, 0.5]"),
      {2.0, 1.0});
  const int rows = 2 * engine::BatchState::blockWidth(engine::Precision::Double) + 1;
  const std::vector<double> genes = randomGenes(oracle.geneRanges(), rows, 3);
  std::vector<ubot::BehaviourRecord> one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = oracle.evaluate(genes, rows);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = oracle.evaluate(genes, rows);
  }
  for (int row = 0; row < rows; ++row) {
    const auto alone = oracle.evaluate(std::span<const double>(genes).subspan(row * 3, 3), 1);
    EXPECT_EQ(one[row].distance, two[row].distance) << row;
    EXPECT_EQ(one[row].distance, alone[0].distance) << row;
  }
  EXPECT_NE(one[0].distance, one[1].distance);
}

// The module's own formula wins over its joint's, which wins over the shared one.
TEST(ControllerExpression, TheMostSpecificFormulaDrivesAJoint) {
  const ubot::Robot r = ubot::buildWorm(desc(), 4);
  const ubot::Controller e = ubot::parseController("expr:J10[2] = 3*p1; 2*p1; J00 = p1; p1 in [0, 1]");
  const double g = 0.25;
  std::vector<double> got(r.model.numJoints());
  ubot::controllerTargets(e, r, &g, 0.0, got.data());
  for (int m = 0; m < 4; ++m) {
    EXPECT_EQ(got[r.j00[m]], 0.25) << m;
    EXPECT_EQ(got[r.j10[m]], m == 2 ? 0.75 : 0.5) << m;
  }
}

TEST(ControllerExpression, TextRoundTrips) {
  const ubot::Controller e = ubot::parseController("expr:  p2 *sin(w*t+i*p1) ;p1 in [ -pi , pi ] periodic;p2 in[0,1/3]");
  const std::string text = ubot::controllerName(e);
  EXPECT_EQ(text,
            "expr:p2 *sin(w*t+i*p1); p1 in [-3.1415926535897931, 3.1415926535897931] periodic; p2 in [0, "
            "0.33333333333333331]");
  const ubot::Controller again = ubot::parseController(text);
  EXPECT_EQ(ubot::controllerName(again), text);
  const auto& a = e.expression()->genes();
  const auto& b = again.expression()->genes();
  ASSERT_EQ(a.size(), 2u);
  for (int k = 0; k < 2; ++k) EXPECT_EQ(a[k].hi, b[k].hi);
  EXPECT_EQ(a[1].hi, 1.0 / 3.0);
}

// What ubot coevolve and ubot.coevolve write reads back with its expression.
TEST(ControllerExpression, AConfigurationFileKeepsItsExpression) {
  ubot::Configuration c = ubot::wormConfiguration(desc(), 3);
  c.controller = ubot::parseController("expr:J00 = p1*sin(w*t + i*p2); p1 in [0, 1/3]; p2 in [-pi, pi] periodic");
  const ubot::Configuration back = ubot::parseConfiguration(desc(), ubot::configurationJson(desc(), c), "x.json");
  EXPECT_TRUE(ubot::sameConfiguration(c, back));
  EXPECT_TRUE(back.controller == c.controller);
  EXPECT_EQ(back.controller.expression()->genes()[0].hi, 1.0 / 3.0);
}

TEST(ControllerExpression, BadExpressionsNameTheFaultAndItsCharacter) {
  const ubot::Robot worm = ubot::buildWorm(desc(), 8);
  struct Bad {
    std::string spec, says;
  };
  const Bad bad[] = {
      {"expr:p1 + q; p1 in [0, 1]", "character 11: Unexpected token \"q\""},
      {"expr:p1 + sin(t; p1 in [0, 1]", "issing parenthes"},
      {"expr:p1*t", "character 6: p1 has no range"},
      {"expr:p2*t; p2 in [0, 1]", "p1 has no range"},
      {"expr:p1; p1 in [1, 0]", "needs lo < hi"},
      {"expr:p1; p1 in [0, 1]; p1 in [0, 2]", "p1 has two ranges"},
      {"expr:p1; p1 in [0, x]", "bound 'x'"},
      {"expr:p1; p1 in [0 1]", "a range is [lo, hi]"},
      {"expr:p65 in [0, 1]; p65", "genes are p1 to p64"},
      {"expr:p65", "character 6: Unexpected token \"p65\""},
      {"expr:p1; p99999999999 in [0, 1]", "genes are p1 to p64"},
      {"expr:J00[99999999999] = p1; p1 in [0, 1]", "module number 99999999999 is too large"},
      {"expr:J20 = p1; p1 in [0, 1]", "a target is J00, J10"},
      {"expr:p1 = 3; p1 in [0, 1]", "character 9: '=' may only follow a target"},
      {"expr:J00 = p1; J00 = 2*p1; p1 in [0, 1]", "two formulas for the same target"},
      {"expr:J00 = ; p1 in [0, 1]", "empty formula"},
      {"expr:", "no formula"},
      {"expr:t", "at least one gene"},
      {"expr:p1, t; p1 in [0, 1]", "one formula per part"},
      {"wave2", "allowed: independent, wave, two-joint-wave, or an expression"},
  };
  for (const Bad& b : bad) EXPECT_NE(faultOf(b.spec).find(b.says), std::string::npos) << b.spec << ": " << faultOf(b.spec);
  EXPECT_NE(faultOf("expr:J00[8] = p1; p1 in [0, 1]", &worm).find("the robot has modules 0 to 7"), std::string::npos);
  EXPECT_EQ(faultOf("expr:J00[7] = p1; p1 in [0, 1]", &worm), "");
  ubot::Configuration no10 = ubot::wormConfiguration(desc(), 4);
  for (ubot::ConfigModule& m : no10.modules) m.loco10 = false;
  const auto j10 = ubot::parseController("expr:J00 = p1; J10 = p1; p1 in [0, 1]");
  EXPECT_NE(ubot::controllerMismatch(no10, j10).find("J10 drives no locomotive joint"), std::string::npos);
  EXPECT_EQ(ubot::controllerMismatch(no10, ubot::parseController("expr:p1; p1 in [0, 1]")), "");
}

// sqrt(t - 1) is not a number before t = 1: the robot fails at once, and its
// record holds numbers only.
TEST(ControllerExpression, TargetsThatAreNotNumbersFailTheRobot) {
  const ubot::Robot r = ubot::buildWorm(desc(), 4);
  const ubot::FitnessOracle oracle(r, ubot::parseController("expr:p1 + sqrt(t - 1); p1 in [0, 1]"), {2.0, 1.0});
  const std::vector<double> genes = {0.5, 0.25};
  const auto rec = oracle.evaluate(genes, 2);
  for (const ubot::BehaviourRecord& b : rec) {
    EXPECT_TRUE(b.failed);
    EXPECT_LT(b.failed_time, 0.01);
    EXPECT_TRUE(std::isfinite(b.distance));
    for (const ubot::CogSample& s : b.cog) EXPECT_TRUE(std::isfinite(s.x) && std::isfinite(s.y));
  }
}

}  // namespace
