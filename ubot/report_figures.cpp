#include "report_figures.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "search/stats.hpp"

namespace ubot {

namespace stats = search::stats;
using nlohmann::json;

namespace {

// The t quantile for a two-sided 95 % interval, by bisection on the CDF.
double tQuantile975(double df) {
  double lo = 0, hi = 1000;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stats::studentTCdf(mid, df) < 0.975 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

json roundedArray(std::span<const double> x) {
  json a = json::array();
  for (double v : x) a.push_back(roundedNumber(v));
  return a;
}

// Index of the behaviour the experiment searched (1-4), 0 when not recorded.
int searchedBehaviour(const search::ExperimentSummary& e) {
  const json& r = e.record;
  if (r.contains("behaviour") && r["behaviour"].is_object() && r["behaviour"].contains("index") &&
      r["behaviour"]["index"].is_number_integer())
    return r["behaviour"]["index"].get<int>();
  return 0;
}

json experimentCurves(const search::ExperimentFigures& f, const std::string& name) {
  const search::ExperimentSummary& s = f.summary;
  json runs = json::array();
  std::vector<const search::RunSummary*> complete;
  for (std::size_t r : f.run_index)
    for (const search::RunSummary& run : s.runs)
      if (run.run == r) complete.push_back(&run);
  for (const search::RunSummary* run : complete) runs.push_back(roundedArray(run->best_so_far));
  std::vector<double> mean(s.generations), band(s.generations);
  for (std::size_t g = 0; g < s.generations; ++g) {
    std::vector<double> at;
    for (const search::RunSummary* run : complete)
      if (g < run->best_so_far.size() && std::isfinite(run->best_so_far[g])) at.push_back(run->best_so_far[g]);
    mean[g] = at.empty() ? NAN : stats::mean(at);
    band[g] = meanConfidence95(at);
  }
  json reach = json::array();
  for (const std::optional<std::size_t>& g : f.reach) reach.push_back(g ? json(*g) : json(nullptr));
  return {{"name", name},
          {"algorithm", s.algorithm},
          {"behaviour", searchedBehaviour(s)},
          {"generations", s.generations},
          {"runs", json(f.run_index)},
          {"best_so_far", runs},
          {"mean", roundedArray(mean)},
          {"band", roundedArray(band)},
          {"reach", reach},
          {"best", roundedArray(f.best)}};
}

json statsTable(const search::ExperimentComparison& c, const std::vector<std::string>& names) {
  json rows = json::array();
  for (std::size_t e = 0; e < c.experiments.size(); ++e) {
    const search::ExperimentFigures& f = c.experiments[e];
    json row{{"name", names.at(e)},
             {"algorithm", f.summary.algorithm},
             {"runs", f.best.size()},
             {"best_mean", roundedNumber(f.best_mean)},
             {"best_sd", roundedNumber(f.best_sd)},
             {"best_median", roundedNumber(f.best_median)},
             {"reached", f.reach_summary.reached},
             {"generations_mean", roundedNumber(f.reach_summary.mean_counting_budget, 1)},
             {"generations_mean_of_reached", roundedNumber(f.reach_summary.mean_of_reached, 1)},
             {"diversity_mean", roundedNumber(f.diversity_mean)}};
    if (!f.coverage.empty()) {  // MAP-Elites: the last generation's grid
      row["coverage_mean"] = roundedNumber(f.coverage_mean);
      row["coverage_sd"] = roundedNumber(f.coverage_sd);
      row["qd_score_mean"] = roundedNumber(f.qd_score_mean);
      row["qd_score_sd"] = roundedNumber(f.qd_score_sd);
    }
    rows.push_back(row);
  }
  json pairs = json::array();
  for (const search::PairComparison& p : c.pairs)
    pairs.push_back({{"a", p.a},
                     {"b", p.b},
                     {"student_p", roundedNumber(p.tests.student.p, 8)},
                     {"welch_p", roundedNumber(p.tests.welch.p, 8)},
                     {"mann_whitney_p", roundedNumber(p.tests.mann_whitney.p, 8)},
                     {"same_streams", p.same_streams}});
  return {{"threshold", c.threshold}, {"space", c.space.label}, {"top", c.top}, {"rows", rows}, {"pairs", pairs}};
}

// Principal axes of the rows of X (centred), largest variance first, each
// with its largest component positive so the picture does not flip.
Eigen::MatrixXd principalAxes(const Eigen::MatrixXd& X, Eigen::VectorXd& variances) {
  const Eigen::MatrixXd C = X.transpose() * X / std::max<Eigen::Index>(1, X.rows() - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
  const Eigen::Index d = C.rows();
  Eigen::MatrixXd axes(d, d);
  variances.resize(d);
  for (Eigen::Index k = 0; k < d; ++k) {
    Eigen::VectorXd v = eig.eigenvectors().col(d - 1 - k);
    Eigen::Index big = 0;
    v.cwiseAbs().maxCoeff(&big);
    if (v[big] < 0) v = -v;
    axes.col(k) = v;
    variances[k] = std::max(0.0, eig.eigenvalues()[d - 1 - k]);
  }
  return axes;
}

}  // namespace

json roundedNumber(double x, int digits) {
  if (!std::isfinite(x)) return nullptr;
  const double scale = std::pow(10.0, digits);
  const double r = std::round(x * scale) / scale;
  return r == 0 ? 0.0 : r;  // no "-0.0"
}

double meanConfidence95(std::span<const double> x) {
  if (x.size() < 2) return NAN;
  return tQuantile975(static_cast<double>(x.size() - 1)) * stats::sd(x) / std::sqrt(static_cast<double>(x.size()));
}

json convergenceFigures(const search::ExperimentComparison& c, const std::vector<std::string>& names) {
  json experiments = json::array();
  for (std::size_t e = 0; e < c.experiments.size(); ++e)
    experiments.push_back(experimentCurves(c.experiments[e], names.at(e)));
  return {{"experiments", experiments}, {"table", statsTable(c, names)}};
}

std::vector<std::string> experimentNames(const std::vector<std::string>& dirs) {
  std::vector<std::string> names;
  for (const std::string& d : dirs) {
    std::filesystem::path p(d);
    if (p.filename().empty()) p = p.parent_path();  // "dir/"
    names.push_back(p.filename().string().empty() ? d : p.filename().string());
  }
  for (std::size_t i = 0; i < names.size(); ++i)
    if (std::count(names.begin(), names.end(), names[i]) > 1) {
      for (std::size_t j = 0; j < names.size(); ++j) names[j] = dirs[j];
      break;
    }
  return names;
}

json behaviourFigure(const search::ExperimentSummary& e, std::size_t per_run, const std::string& name) {
  const int b = searchedBehaviour(e);
  // Behaviour 3 is the end position; 4 (one number) is shown there too.
  const auto end_x = std::find(e.descriptor_names.begin(), e.descriptor_names.end(), "beh3_1");
  const bool use_end = (b == 3 || b == 4 || e.behaviour_dim <= 2) && end_x != e.descriptor_names.end();
  const std::size_t column = end_x - e.descriptor_names.begin();
  std::vector<std::vector<double>> points;
  json run_of = json::array(), rank_of = json::array();
  for (const search::RunSummary& run : e.runs) {
    const std::size_t n = std::min(per_run, run.top_objectives.size());
    for (std::size_t k = 0; k < n; ++k) {
      points.push_back(use_end ? std::vector<double>{run.top_descriptors[k][column], run.top_descriptors[k][column + 1]}
                               : run.top_behaviours[k]);
      run_of.push_back(run.run);
      rank_of.push_back(k);
    }
  }
  json out = {{"name", name}, {"behaviour", b}, {"run", run_of}, {"rank", rank_of}};
  json x = json::array(), y = json::array();
  if (use_end || points.empty() || points.front().size() < 2) {
    for (const std::vector<double>& p : points) {
      x.push_back(roundedNumber(p.at(0)));
      y.push_back(roundedNumber(p.size() > 1 ? p[1] : 0.0));
    }
    out["projection"] = use_end ? "end position" : "behaviour";
    out["axes"] = use_end ? json::array({"x (m)", "y (m)"}) : json::array({"b1", "b2"});
  } else {
    const Eigen::Index n = static_cast<Eigen::Index>(points.size()), d = static_cast<Eigen::Index>(points[0].size());
    Eigen::MatrixXd X(n, d);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < d; ++j) X(i, j) = points[i][j];
    X.rowwise() -= X.colwise().mean();
    Eigen::VectorXd var;
    const Eigen::MatrixXd axes = principalAxes(X, var);
    const Eigen::MatrixXd P = X * axes.leftCols(2);
    for (Eigen::Index i = 0; i < n; ++i) {
      x.push_back(roundedNumber(P(i, 0)));
      y.push_back(roundedNumber(P(i, 1)));
    }
    const double total = var.sum() > 0 ? var.sum() : 1;
    out["projection"] = "PCA";
    out["axes"] = json::array({"PC1 (" + std::to_string(std::lround(100 * var[0] / total)) + " %)",
                               "PC2 (" + std::to_string(std::lround(100 * var[1] / total)) + " %)"});
  }
  out["x"] = x;
  out["y"] = y;
  return out;
}

}  // namespace ubot
