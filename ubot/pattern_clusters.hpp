#pragma once
// An unsupervised view beside the rule classes: gaits clustered by their
// standardised motion features with k-medoids, k chosen by the silhouette
// (docs/patterns.md, "Clusters").
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "motion_features.hpp"
#include "pattern_census.hpp"
#include "patterns.hpp"

namespace ubot {

inline constexpr std::size_t kDefaultMaxClusters = 8;

struct GaitCluster {
  std::size_t medoid = 0;    // index of the gait that is its medoid
  std::size_t size = 0;      // gaits in it
  std::vector<int> classes;  // per allPatterns() entry: its gaits of that rule class
};

struct GaitClusters {
  std::vector<std::string> features;   // the features used: those with spread, in MotionFeatures order
  std::vector<std::vector<double>> z;  // per gait its z-scores of `features`
  std::size_t k = 0;                   // the chosen number of clusters
  std::vector<double> silhouette;      // mean silhouette for k = 2, 3, ..., min(kmax, gaits - 1)
  std::vector<std::size_t> cluster;    // per gait its cluster
  std::vector<GaitCluster> clusters;   // in the order of their medoids' indices
};

// Standardises every feature over the gaits ((x - mean) / sd, population sd;
// a feature whose values are all equal is left out), clusters the z-vectors
// by Euclidean distance with PAM for k = 2 .. min(kmax, n - 1) and keeps the
// k of the highest mean silhouette. classes[i] is gait i's rule class.
// InputError for fewer than 3 gaits or kmax < 2; std::invalid_argument when
// the spans differ in length.
GaitClusters clusterGaits(std::span<const MotionFeatures> features, std::span<const Pattern> classes,
                          std::size_t kmax = kDefaultMaxClusters);

struct FeatureScore {
  std::string feature;
  double z = 0;
};

// Gait i's `count` features of largest |z|, largest first (ties in feature order).
std::vector<FeatureScore> distinctiveFeatures(const GaitClusters& c, std::size_t gait, std::size_t count);

// Where a clustered gait came from: rank 1 is a run's best result.
struct GaitSource {
  std::string dir;
  std::size_t run = 0;
  std::size_t rank = 0;
};

struct CensusClusters {
  std::vector<GaitSource> sources;  // per gait, in experiment, run, rank order
  GaitClusters clusters;
};

// Every classified result of the experiments, clustered together.
CensusClusters clusterCensus(std::span<const ExperimentPatterns> experiments, std::size_t kmax = kDefaultMaxClusters);

}  // namespace ubot
