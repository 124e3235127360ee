#include "ubot/reproduction_verdicts.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "search/experiment_reader.hpp"
#include "search/file_io.hpp"
#include "search/random.hpp"
#include "search/stats.hpp"
#include "ubot/reproduction.hpp"
#include "ubot/stats_report.hpp"

namespace ubot {
namespace {

namespace fs = std::filesystem;
namespace stats = search::stats;

std::string num(double x, int digits = 3) {
  if (!std::isfinite(x)) return "n/a";
  std::ostringstream o;
  if (x != 0 && std::fabs(x) < 0.001) {
    o.precision(1);
    o << std::scientific << x;
  } else {
    o.precision(digits);
    o << std::fixed << x;
  }
  return o.str();
}

// A distance as given: 3 m, 0.05 m.
std::string metres(double x) {
  std::ostringstream o;
  o << x << " m";
  return o.str();
}

std::string pValue(double p) { return std::isfinite(p) ? (p < 0.0001 ? "< 0.0001" : num(p, 4)) : "n/a"; }

std::string meanSd(const std::vector<double>& x, int digits = 2) {
  if (x.empty()) return "n/a";
  std::string s = num(stats::mean(x), digits);
  if (x.size() >= 2) s += " ± " + num(stats::sd(x), digits);
  return s + " (n " + std::to_string(x.size()) + ")";
}

std::string testsOf(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 2 || b.size() < 2) return "n/a";
  const stats::Comparison c = stats::compare(a, b);
  return "Student p " + pValue(c.student.p) + ", Welch p " + pValue(c.welch.p) + ", Mann-Whitney p " +
         pValue(c.mann_whitney.p);
}

std::string reachText(const search::ExperimentFigures& f, double threshold) {
  const stats::ReachSummary& r = f.reach_summary;
  if (r.runs == 0) return "n/a";
  std::string s = std::to_string(r.reached) + "/" + std::to_string(r.runs) + " reached " + metres(threshold);
  if (r.reached > 0) s += ", mean " + num(r.mean_of_reached, 1) + " generations of those";
  return s;
}

std::size_t runsWithMoreThan(const ExperimentPatterns& p, int k) {
  std::size_t n = 0;
  for (const RunPatterns& r : p.runs) n += static_cast<int>(r.distinct.size()) > k ? 1 : 0;
  return n;
}

bool rolls(Pattern p) { return p == Pattern::RollingLoop || p == Pattern::LateralRolling; }

const ExperimentResult& resultNamed(const VerdictReport& r, const std::string& name) {
  for (const ExperimentResult& e : r.experiments)
    if (e.name == name) return e;
  throw InputError("no experiment named '" + name + "'");
}

std::vector<double> censored(const search::ExperimentFigures& f) {
  return search::censoredGenerations(f.reach, f.summary.generations);
}

ClaimResult decide(const VerdictReport& r, const GridClaim& c) {
  const ReproductionGrid& g = r.grid;
  ClaimResult out;
  out.claim = c;
  if (c.test == ClaimTest::rolling) {
    std::size_t gaits = 0, rolling = 0, at_edge = 0;
    std::map<std::string, int> classes;
    for (const std::string& name : c.experiments) {
      const ExperimentResult& e = resultNamed(r, name);
      if (!e.patterns) continue;
      const Experiment x = resolveExperiment(storedExperimentOptions(e.figures.summary.record, e.dir));
      const auto& runs = e.figures.summary.runs;
      std::size_t k = 0;
      for (const search::RunSummary& run : runs) {
        if (!run.complete) continue;
        const RunPatterns& p = e.patterns->runs.at(k++);
        if (run.top_objectives.empty() || run.top_objectives[0] < g.threshold || p.results.empty()) continue;
        ++gaits;
        rolling += rolls(p.results[0]) ? 1 : 0;
        const int edge = genesAtEdge(run.top_genes[0], x.oracle->geneRanges());
        at_edge += (edge == 1 || edge == 2) ? 1 : 0;
        ++classes[patternName(p.results[0])];
      }
    }
    out.decision = search::decideRolling(gaits, rolling, at_edge);
    out.ours = std::to_string(gaits) + " runs' best gaits at or past " + metres(g.threshold) + ":";
    for (const auto& [name, n] : classes) out.ours += " " + name + " " + std::to_string(n);
    if (classes.empty()) out.ours += " none";
    out.tests = "-";
    return out;
  }

  const ExperimentResult& a = resultNamed(r, c.a);
  const search::ExperimentFigures& fa = a.figures;
  const ExperimentResult* b = c.b.empty() ? nullptr : &resultNamed(r, c.b);
  switch (c.test) {
    case ClaimTest::better:
    case ClaimTest::no_advantage:
    case ClaimTest::no_difference: {
      const std::vector<double>&xa = fa.best, &xb = b->figures.best;
      out.decision = c.test == ClaimTest::better         ? search::decideBetter(xa, xb, c.alpha, g.paper)
                     : c.test == ClaimTest::no_advantage ? search::decideNoAdvantage(xa, xb)
                                                          : search::decideNoDifference(xa, xb);
      out.ours = "best distance (m): " + c.a + " " + meanSd(xa) + ", " + c.b + " " + meanSd(xb);
      out.tests = testsOf(xa, xb);
      break;
    }
    case ClaimTest::more_diverse: {
      const std::vector<double>&xa = fa.diversity, &xb = b->figures.diversity;
      out.decision = search::decideBetter(xa, xb, 0.05, g.paper);
      out.ours = "top-" + std::to_string(g.top) + " diversity: " + c.a + " " + meanSd(xa, 3) + ", " + c.b + " " +
                 meanSd(xb, 3);
      out.tests = testsOf(xa, xb);
      break;
    }
    case ClaimTest::sooner: {
      out.decision = search::decideSooner(fa.reach, b->figures.reach, fa.summary.generations, g.paper);
      out.ours = c.a + " " + reachText(fa, g.threshold) + "; " + c.b + " " + reachText(b->figures, g.threshold);
      out.tests = "on generations to " + metres(g.threshold) + ": " + testsOf(censored(fa), censored(b->figures));
      break;
    }
    case ClaimTest::reach: {
      out.decision = search::decideReach(fa.reach, fa.summary.generations, c.paper_mean, c.more_than);
      out.ours = c.a + " " + reachText(fa, g.threshold);
      out.tests = "-";
      break;
    }
    case ClaimTest::more_pattern_runs: {
      const std::size_t wa = a.patterns ? runsWithMoreThan(*a.patterns, c.more_than_patterns) : 0;
      const std::size_t wb = b->patterns ? runsWithMoreThan(*b->patterns, c.more_than_patterns) : 0;
      const std::size_t na = a.patterns ? a.patterns->runs.size() : 0, nb = b->patterns ? b->patterns->runs.size() : 0;
      out.decision = search::decideMoreRuns(wa, na, wb, nb, g.paper);
      out.ours = "runs with more than " + std::to_string(c.more_than_patterns) + " patterns: " + c.a + " " +
                 std::to_string(wa) + "/" + std::to_string(na) + ", " + c.b + " " + std::to_string(wb) + "/" +
                 std::to_string(nb);
      out.tests = "Fisher p " + pValue(out.decision.p);
      break;
    }
    case ClaimTest::rolling: break;
  }
  if (!c.baseline.empty()) {
    // Random search on the claim's own measure: diversity, pattern runs or distance.
    const ExperimentResult& base = resultNamed(r, c.baseline);
    if (c.test == ClaimTest::more_pattern_runs) {
      if (base.patterns)
        out.baseline = "random " + std::to_string(runsWithMoreThan(*base.patterns, c.more_than_patterns)) + "/" +
                       std::to_string(base.patterns->runs.size()) + " runs";
    } else {
      const bool diversity = c.test == ClaimTest::more_diverse;
      const auto measure = [&](const search::ExperimentFigures& f) -> const std::vector<double>& {
        return diversity ? f.diversity : f.best;
      };
      const std::vector<double>& xr = measure(base.figures);
      const auto against = [&](const std::string& name, const search::ExperimentFigures& f) {
        const std::vector<double>& x = measure(f);
        if (x.size() < 2 || xr.size() < 2) return name + " n/a";
        return name + " " + num(stats::mean(x), diversity ? 3 : 2) + " (Student p " +
               pValue(stats::compare(x, xr).student.p) + ")";
      };
      out.baseline = std::string(diversity ? "diversity: " : "best distance: ") + "random " +
                     meanSd(xr, diversity ? 3 : 2) + "; " + against(c.a, fa);
      if (b != nullptr) out.baseline += "; " + against(c.b, b->figures);
    }
  }
  return out;
}

FractionResult randomFraction(const ReproductionGrid& g, const std::string& dir, const RandomFraction& f,
                              std::size_t index) {
  EvolveOptions o;
  o.robot = f.robot;
  o.controller = f.controller;
  o.algorithm = "random";
  o.runs = 1;
  o.generations = 1;
  if (!f.module_variant.empty()) o.module_file = moduleVariantPath(dir, f.module_variant);
  const Experiment e = resolveExperiment(o);
  const std::vector<GeneRange>& ranges = e.oracle->geneRanges();
  search::Rng rng(g.seed, index, 0x72616e646f6dULL);  // "random": its own stream
  std::vector<double> genes;
  for (std::size_t i = 0; i < f.samples; ++i)
    for (const GeneRange& r : ranges) genes.push_back(rng.uniform(r.lo, r.hi));
  const auto start = std::chrono::steady_clock::now();
  const std::vector<BehaviourRecord> records = e.oracle->evaluate(genes, static_cast<int>(f.samples));
  FractionResult out;
  out.spec = f;
  out.samples = f.samples;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const BehaviourRecord& b : records) {
    out.failed += b.failed ? 1 : 0;
    out.above += !b.failed && b.distance >= g.threshold ? 1 : 0;
  }
  out.fraction = static_cast<double>(out.above) / static_cast<double>(out.samples);
  return out;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string exactOrEmpty(double x) { return std::isfinite(x) ? search::exactNumber(x) : ""; }

std::string moduleOf(const GridExperiment& e) { return e.module_variant.empty() ? "reference" : e.module_variant; }

}  // namespace

int genesAtEdge(const std::vector<double>& genes, const std::vector<GeneRange>& ranges, double fraction) {
  int n = 0;
  for (std::size_t j = 0; j < genes.size() && j < ranges.size(); ++j) {
    if (ranges[j].periodic) continue;
    const double margin = fraction * (ranges[j].hi - ranges[j].lo);
    n += (genes[j] <= ranges[j].lo + margin || genes[j] >= ranges[j].hi - margin) ? 1 : 0;
  }
  return n;
}

VerdictReport decideClaims(const ReproductionGrid& grid, const std::string& dir) {
  VerdictReport r;
  r.grid = grid;
  r.dir = dir;
  std::set<std::string> need_patterns;      // classify each run's top results
  std::set<std::string> need_best_pattern;  // classify each run's best
  for (const GridClaim& c : grid.claims) {
    if (c.test == ClaimTest::more_pattern_runs) {
      need_patterns.insert({c.a, c.b});
      if (!c.baseline.empty()) need_patterns.insert(c.baseline);
    }
    if (c.test == ClaimTest::rolling) need_best_pattern.insert(c.experiments.begin(), c.experiments.end());
  }
  const search::DiversitySpace space{"beh1_", "behaviour 1"};
  for (const GridExperiment& e : grid.experiments) {
    ExperimentResult x;
    x.name = e.name;
    x.dir = (fs::path(dir) / e.name).string();
    x.spec = e;
    search::ExperimentComparison c = search::compareExperiments({x.dir}, grid.threshold, grid.top, space);
    x.figures = std::move(c.experiments.at(0));
    if (need_patterns.count(e.name))
      x.patterns = experimentPatterns(x.dir, static_cast<std::size_t>(grid.top));
    else if (need_best_pattern.count(e.name))
      x.patterns = experimentPatterns(x.dir, 1);
    r.experiments.push_back(std::move(x));
  }
  for (const GridClaim& c : grid.claims) r.claims.push_back(decide(r, c));
  for (std::size_t i = 0; i < grid.random_fraction.size(); ++i)
    r.fractions.push_back(randomFraction(grid, dir, grid.random_fraction[i], i));
  return r;
}

std::string verdictsMarkdown(const VerdictReport& r) {
  std::ostringstream md;
  const ReproductionGrid& g = r.grid;
  md << "# Verdicts: " << (g.title.empty() ? g.file : g.title) << "\n\n";
  md << "Grid `" << g.file << "`, experiments in `" << r.dir << "`. Rules: docs/reproduction.md; the paper's scale is "
     << g.paper.runs << " runs of " << g.paper.generations << " generations. Threshold " << metres(g.threshold)
     << "; diversity over each run's top " << g.top << " results in behaviour 1.\n\n";
  std::map<search::Verdict, int> tally;
  for (const ClaimResult& c : r.claims) ++tally[c.decision.verdict];
  md << "**" << tally[search::Verdict::reproduced] << " reproduced, " << tally[search::Verdict::not_reproduced]
     << " not reproduced, " << tally[search::Verdict::inconclusive] << " inconclusive** of " << r.claims.size()
     << " claims.";
  if (!g.claims_left_out.empty()) {
    md << " Not decided, since their experiments were not run (--only): ";
    for (std::size_t i = 0; i < g.claims_left_out.size(); ++i) md << (i ? ", " : "") << g.claims_left_out[i];
    md << ".";
  }
  md << "\n\n## Claims\n\n";
  md << "| claim | source | the paper | ours | tests | against random search | verdict |\n|---|---|---|---|---|---|---|\n";
  for (const ClaimResult& c : r.claims)
    md << "| " << c.claim.id << " | " << c.claim.source << " | " << c.claim.paper << " | " << c.ours << " | "
       << c.tests << " | " << (c.baseline.empty() ? "-" : c.baseline) << " | **" << search::to_string(c.decision.verdict)
       << "**: " << c.decision.reason << " |\n";
  md << "\n## Experiments\n\n| experiment | robot | controller | algorithm | behaviour | module | runs complete | "
        "generations | best distance (m) | max (m) | generations to "
     << metres(g.threshold) << " | top-" << g.top << " diversity | patterns per run |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ExperimentResult& e : r.experiments) {
    const search::ExperimentFigures& f = e.figures;
    const GridExperiment& s = e.spec;
    const double max = f.best.empty() ? NAN : *std::max_element(f.best.begin(), f.best.end());
    std::string patterns = "-";
    if (e.patterns && static_cast<int>(e.patterns->runs.empty() ? 0 : e.patterns->runs[0].results.size()) > 1)
      patterns = num(meanPatternCount(*e.patterns), 2);
    md << "| " << e.name << " | " << s.options.robot << " | " << (s.options.controller.empty() ? "default" : s.options.controller)
       << " | " << s.options.algorithm << " | " << s.options.behaviour << " | " << moduleOf(s) << " | " << f.best.size()
       << "/" << s.options.runs << " | " << f.summary.generations << " | " << meanSd(f.best) << " | " << num(max, 2)
       << " | " << reachText(f, g.threshold) << " | " << num(f.diversity_mean, 3) << " | " << patterns << " |\n";
  }
  if (!r.fractions.empty()) {
    md << "\n## Random controllers past " << metres(g.threshold) << "\n\n| robot | controller | module | samples | past "
       << metres(g.threshold) << " | fraction | failed |\n|---|---|---|---|---|---|---|\n";
    for (const FractionResult& f : r.fractions)
      md << "| " << f.spec.robot << " | " << (f.spec.controller.empty() ? "default" : f.spec.controller) << " | "
         << (f.spec.module_variant.empty() ? "reference" : f.spec.module_variant) << " | " << f.samples << " | "
         << f.above << " | " << num(100.0 * f.fraction, 2) << " % | " << f.failed << " |\n";
  }
  return md.str();
}

std::string verdictsCsv(const VerdictReport& r) {
  std::string csv = "claim,source,test,a,b,paper,ours,tests,baseline,p,verdict,reason\n";
  for (const ClaimResult& c : r.claims) {
    const std::string b = c.claim.test == ClaimTest::rolling ? "" : c.claim.b;
    std::string a = c.claim.a;
    if (c.claim.test == ClaimTest::rolling)
      for (const std::string& x : c.claim.experiments) a += (a.empty() ? "" : " ") + x;
    csv += csvField(c.claim.id) + ',' + csvField(c.claim.source) + ',' + claimTestName(c.claim.test) + ',' +
           csvField(a) + ',' + csvField(b) + ',' + csvField(c.claim.paper) + ',' + csvField(c.ours) + ',' +
           csvField(c.tests) + ',' + csvField(c.baseline) + ',' + exactOrEmpty(c.decision.p) + ',' +
           std::string(search::to_string(c.decision.verdict)) + ',' + csvField(c.decision.reason) + '\n';
  }
  return csv;
}

std::string experimentsCsv(const VerdictReport& r) {
  std::string csv =
      "experiment,robot,controller,algorithm,behaviour,module,runs,runs_complete,generations,best_mean,best_sd,"
      "best_median,reached,generations_to_threshold_mean_of_reached,diversity_mean,patterns_mean\n";
  for (const ExperimentResult& e : r.experiments) {
    const search::ExperimentFigures& f = e.figures;
    const EvolveOptions& o = e.spec.options;
    const bool counted = e.patterns && !e.patterns->runs.empty() && e.patterns->runs[0].results.size() > 1;
    csv += csvField(e.name) + ',' + csvField(o.robot) + ',' + csvField(o.controller) + ',' + o.algorithm + ',' +
           std::to_string(o.behaviour) + ',' + csvField(moduleOf(e.spec)) + ',' + std::to_string(o.runs) + ',' +
           std::to_string(f.best.size()) + ',' + std::to_string(f.summary.generations) + ',' +
           exactOrEmpty(f.best_mean) + ',' + exactOrEmpty(f.best_sd) + ',' + exactOrEmpty(f.best_median) + ',' +
           std::to_string(f.reach_summary.reached) + ',' + exactOrEmpty(f.reach_summary.mean_of_reached) + ',' +
           exactOrEmpty(f.diversity_mean) + ',' + (counted ? exactOrEmpty(meanPatternCount(*e.patterns)) : "") +
           '\n';
  }
  return csv;
}

void writeVerdicts(const VerdictReport& r) {
  search::writeFileAtomically(r.dir + "/verdicts.md", verdictsMarkdown(r));
  search::writeFileAtomically(r.dir + "/verdicts.csv", verdictsCsv(r));
  search::writeFileAtomically(r.dir + "/experiments.csv", experimentsCsv(r));
}

}  // namespace ubot
