#include "html_report.hpp"

#include <oneapi/tbb/parallel_for.h>

#include "evolve_experiment.hpp"
#include "gait_view.hpp"
#include "pattern_census.hpp"
#include "patterns.hpp"
#include "report_figures.hpp"
#include "web_page.hpp"

namespace ubot {

using nlohmann::json;

namespace {

// Each complete run's best gait, re-simulated (in parallel: the episodes are independent).
json bestGaitReplays(const search::ExperimentSummary& s, std::size_t experiment, const std::string& name) {
  const std::string file = s.dir + "/experiment.json";
  const Experiment e = resolveExperiment(storedExperimentOptions(s.record, file));
  const FitnessOracle& oracle = *e.oracle;
  std::vector<const search::RunSummary*> runs;
  for (const search::RunSummary& r : s.runs)
    if (r.complete && !r.top_genes.empty()) runs.push_back(&r);
  std::vector<json> out(runs.size());
  tbb::parallel_for(std::size_t{0}, runs.size(), [&](std::size_t i) {
    const search::RunSummary& r = *runs[i];
    const Trajectory t = sampleTrajectory(oracle.robot(), oracle.controller(), r.top_genes[0].data(), oracle.settings());
    json replay = replayJson(name + ", run " + std::to_string(r.run), t, r.top_objectives[0]);
    replay["experiment"] = experiment;
    replay["run"] = r.run;
    replay["pattern"] = patternName(classifyPattern(motionFeatures(t)));
    out[i] = std::move(replay);
  });
  return out;
}

// Per behaviour-space point its rule pattern's name, null where not classified.
json pointPatterns(const json& figure, const ExperimentPatterns& p) {
  json names = json::array();
  for (std::size_t i = 0; i < figure["run"].size(); ++i) {
    const std::size_t run = figure["run"][i], rank = figure["rank"][i];
    json name = nullptr;
    for (const RunPatterns& r : p.runs)
      if (r.run == run && rank < r.results.size()) name = patternName(r.results[rank]);
    names.push_back(name);
  }
  return names;
}

}  // namespace

std::string reportHtml(const ReportOptions& o) {
  const search::DiversitySpace space{"beh1_", "behaviour 1"};
  const search::ExperimentComparison c = search::compareExperiments(o.dirs, o.threshold, o.top, space);
  const std::vector<std::string> names = experimentNames(o.dirs);
  json behaviour = json::array(), replays = json::array();
  for (std::size_t e = 0; e < o.dirs.size(); ++e) {
    const search::ExperimentSummary s = search::readExperiment(o.dirs[e], std::max<std::size_t>(1, o.behaviour_points));
    json figure = behaviourFigure(s, o.behaviour_points, names[e]);
    if (o.patterns) figure["pattern"] = pointPatterns(figure, experimentPatterns(o.dirs[e], o.pattern_top));
    behaviour.push_back(std::move(figure));
    for (json& r : bestGaitReplays(s, e, names[e])) replays.push_back(std::move(r));
  }
  json vocabulary = json::array();
  for (Pattern p : allPatterns()) vocabulary.push_back(patternName(p));

  WebPage p;
  p.title = "ubot report";
  p.libraries = {"chart.js/chart.min.js", "three/three.min.js", "three/examples/js/controls/OrbitControls.js"};
  p.scripts = {"replay.js", "report.js"};
  p.styles = {"page.css"};
  p.body = webAsset("report.html") + webAsset("replay.html");
  p.data = {{"kind", "report"},
            {"threshold", o.threshold},
            {"figures", convergenceFigures(c, names)},
            {"behaviour", behaviour},
            {"patterns", vocabulary},
            {"replays", replays}};
  return renderPage(p);
}

}  // namespace ubot
