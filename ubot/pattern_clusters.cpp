#include "pattern_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "search/input_error.hpp"
#include "search/kmedoids.hpp"

namespace ubot {

GaitClusters clusterGaits(std::span<const MotionFeatures> features, std::span<const Pattern> classes,
                          std::size_t kmax) {
  const std::size_t n = features.size();
  if (classes.size() != n) throw std::invalid_argument("clusterGaits: one class per gait");
  if (n < 3) throw InputError("clusters: " + std::to_string(n) + " gaits; clustering needs 3 or more");
  if (kmax < 2) throw InputError("--kmax " + std::to_string(kmax) + ": allowed 2 or more");
  std::vector<std::vector<NamedFeature>> named;
  for (const MotionFeatures& f : features) named.push_back(namedFeatures(f));

  GaitClusters out;
  out.z.assign(n, {});
  for (std::size_t c = 0; c < named[0].size(); ++c) {
    double lo = named[0][c].value, hi = lo, sum = 0;
    for (const auto& g : named) lo = std::min(lo, g[c].value), hi = std::max(hi, g[c].value), sum += g[c].value;
    // Equal values, tested exactly: their computed sd may be a rounding error, not zero.
    if (!(hi > lo)) continue;
    const double mean = sum / static_cast<double>(n);
    double ss = 0;
    for (const auto& g : named) ss += (g[c].value - mean) * (g[c].value - mean);
    const double sd = std::sqrt(ss / static_cast<double>(n));
    out.features.push_back(named[0][c].name);
    for (std::size_t i = 0; i < n; ++i) out.z[i].push_back((named[i][c].value - mean) / sd);
  }

  // No feature with spread: every gait at distance 0, all silhouettes 0, k = 2.
  const search::DistanceMatrix d = search::euclideanDistances(out.z);
  const search::ChosenClustering chosen = search::clusterBySilhouette(d, kmax);
  out.k = chosen.k;
  out.silhouette = chosen.silhouette;
  out.cluster = chosen.clustering.assignment;
  for (std::size_t m : chosen.clustering.medoids)
    out.clusters.push_back({m, 0, std::vector<int>(allPatterns().size(), 0)});
  for (std::size_t i = 0; i < n; ++i) {
    GaitCluster& c = out.clusters[out.cluster[i]];
    ++c.size;
    ++c.classes[static_cast<std::size_t>(classes[i])];
  }
  return out;
}

std::vector<FeatureScore> distinctiveFeatures(const GaitClusters& c, std::size_t gait, std::size_t count) {
  const std::vector<double>& z = c.z.at(gait);
  std::vector<std::size_t> order(z.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return std::abs(z[a]) > std::abs(z[b]); });
  std::vector<FeatureScore> out;
  for (std::size_t i = 0; i < std::min(count, order.size()); ++i) out.push_back({c.features[order[i]], z[order[i]]});
  return out;
}

CensusClusters clusterCensus(std::span<const ExperimentPatterns> experiments, std::size_t kmax) {
  CensusClusters out;
  std::vector<MotionFeatures> features;
  std::vector<Pattern> classes;
  for (const ExperimentPatterns& e : experiments)
    for (const RunPatterns& r : e.runs)
      for (std::size_t i = 0; i < r.results.size(); ++i) {
        out.sources.push_back({e.dir, r.run, i + 1});
        features.push_back(r.features.at(i));
        classes.push_back(r.results[i]);
      }
  out.clusters = clusterGaits(features, classes, kmax);
  return out;
}

}  // namespace ubot
