// The rule classifier against gaits a person labelled from their snapshot
// strips (tests/data/labelled-gaits.json; docs/patterns.md, "Labelled
// gaits"). Odd-numbered gaits were used to revise the rules, even-numbered
// ones only to score them. The floors are the agreements measured when the
// rules were fixed (41 of 56, 20 of the 28 held out): the goal of 90 % is not
// met, and a change that lowers either fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ubot/catalogue.hpp"
#include "ubot/patterns.hpp"

namespace ubot {
namespace {

struct Labelled {
  std::string name, label;
  bool held_out;
  Pattern second, first;  // the rules now, and as they stood before labelling
};

// Every gait re-simulated; those of one robot and controller as one batch,
// in parallel.
std::vector<Labelled> classifyLabelledSet() {
  std::ifstream in(std::string(UBOT_TEST_DATA_DIR) + "/labelled-gaits.json");
  const nlohmann::json set = nlohmann::json::parse(in);
  // The person labelled the gaits of the plain root step, the old slip
  // onset, no landing switch (engine/model.hpp) and the ground damper of
  // 2,000 N s/m: re-simulated with them, they are the gaits that were
  // labelled (a chaotic gait is another gait after any change of bits).
  ModuleDescription d = loadModuleDescription(defaultModuleFile());
  d.options.com_follows_momentum = false;
  d.options.slip_onset_breaking_force = false;
  d.options.landing_by_new_velocity = false;
  d.options.contact.damping = 2000.0;
  std::map<std::pair<std::string, std::string>, std::vector<const nlohmann::json*>> groups;
  for (const nlohmann::json& g : set.at("gaits")) groups[{g.at("robot"), g.at("controller")}].push_back(&g);
  std::vector<Labelled> out;
  for (const auto& [key, gaits] : groups) {
    const FitnessOracle oracle(buildNamedRobot(d, key.first), parseController(key.second),
                               {d.episode_seconds, d.sample_period});
    std::vector<double> genes;
    for (const nlohmann::json* g : gaits)
      for (double x : g->at("genes")) genes.push_back(x);
    const std::vector<GaitPattern> p = classifyGaits(oracle, genes, static_cast<int>(gaits.size()));
    for (std::size_t i = 0; i < gaits.size(); ++i) {
      const std::string name = gaits[i]->at("name");
      out.push_back({name, gaits[i]->at("label"), std::stoi(name.substr(1)) % 2 == 0, p[i].pattern,
                     classifyPatternFirstRules(p[i].features)});
    }
  }
  std::sort(out.begin(), out.end(), [](const Labelled& a, const Labelled& b) { return a.name < b.name; });
  return out;
}

TEST(LabelledGaits, RulesAgreeWithThePersonAtLeastAsMeasured) {
  const std::vector<Labelled> set = classifyLabelledSet();
  ASSERT_EQ(set.size(), 56u);
  std::map<std::string, int> per_label;
  std::map<std::pair<std::string, std::string>, int> confusion;
  int agree = 0, agree_held_out = 0, held_out = 0, agree_first = 0;
  for (const Labelled& g : set) {
    ++per_label[g.label];
    ++confusion[{g.label, patternName(g.second)}];
    agree += g.label == patternName(g.second);
    agree_first += g.label == patternName(g.first);
    held_out += g.held_out;
    agree_held_out += g.held_out && g.label == patternName(g.second);
    if (g.label != patternName(g.second))
      std::printf("%s: labelled %s, rules say %s\n", g.name.c_str(), g.label.c_str(), patternName(g.second).c_str());
  }
  for (Pattern p : allPatterns()) EXPECT_GE(per_label[patternName(p)], 3) << "too few " << patternName(p) << " gaits";
  std::printf("label \\ rules");
  for (Pattern p : allPatterns()) std::printf(" | %s", patternName(p).c_str());
  std::printf("\n");
  for (Pattern l : allPatterns()) {
    std::printf("%s", patternName(l).c_str());
    for (Pattern p : allPatterns()) std::printf(" | %d", confusion[{patternName(l), patternName(p)}]);
    std::printf("\n");
  }
  std::printf("agreement: %d of %zu (held out %d of %d); rules before labelling %d of %zu\n", agree, set.size(),
              agree_held_out, held_out, agree_first, set.size());
  EXPECT_EQ(held_out, 28);
  EXPECT_GE(agree, 41);
  EXPECT_GE(agree_held_out, 20);
  EXPECT_GT(agree, agree_first) << "the revision must beat the rules it replaced";
}

}  // namespace
}  // namespace ubot
