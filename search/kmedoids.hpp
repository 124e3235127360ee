#pragma once
// k-medoids (PAM: BUILD then SWAP) over a distance matrix, the silhouette of
// a clustering, and the choice of k by the mean silhouette (docs/patterns.md,
// "Clusters"). Nothing here knows what the points are.
#include <cstddef>
#include <span>
#include <vector>

namespace ubot::search {

// A symmetric n x n matrix of distances, zero on the diagonal, row-major.
class DistanceMatrix {
 public:
  explicit DistanceMatrix(std::size_t n) : n_(n), d_(n * n, 0.0) {}
  std::size_t size() const { return n_; }
  double operator()(std::size_t i, std::size_t j) const { return d_[i * n_ + j]; }
  void set(std::size_t i, std::size_t j, double d) { d_[i * n_ + j] = d_[j * n_ + i] = d; }

 private:
  std::size_t n_;
  std::vector<double> d_;
};

// Euclidean distances between points of one dimension (std::invalid_argument otherwise).
DistanceMatrix euclideanDistances(std::span<const std::vector<double>> points);

struct Clustering {
  std::vector<std::size_t> medoids;     // point indices, ascending: cluster c's medoid is medoids[c]
  std::vector<std::size_t> assignment;  // per point its cluster: the nearest medoid, ties to the lower c
  double cost = 0;                      // sum over points of the distance to their medoid
  double build_cost = 0;                // the same for BUILD's medoids, before SWAP
};

// Sum over points of the distance to the nearest of `medoids`.
double medoidCost(const DistanceMatrix& d, std::span<const std::size_t> medoids);

// PAM (Kaufman & Rousseeuw): BUILD adds greedily the point that lowers the
// cost most, SWAP then makes the best medoid/non-medoid exchange while it
// lowers the cost. Ties go to the lower index, so the answer is a function of
// the matrix alone. 1 <= k <= n (std::invalid_argument otherwise).
Clustering kMedoids(const DistanceMatrix& d, std::size_t k);

// Per point (b - a) / max(a, b), a its mean distance to the rest of its
// cluster and b the least mean distance to another cluster; 0 for a point
// alone in its cluster and where a = b = 0. k clusters, 2 <= k.
std::vector<double> silhouettes(const DistanceMatrix& d, std::span<const std::size_t> assignment, std::size_t k);
double meanSilhouette(const DistanceMatrix& d, std::span<const std::size_t> assignment, std::size_t k);

struct ChosenClustering {
  std::size_t k = 0;
  std::vector<double> silhouette;  // mean silhouette for k = 2, 3, ..., in that order
  Clustering clustering;           // for the chosen k
};

// kMedoids for k = 2 .. min(kmax, n - 1), each k on its own task; the k of
// the highest mean silhouette, ties to the smaller k. Needs n >= 3 and
// kmax >= 2 (std::invalid_argument otherwise). The same for any thread count.
ChosenClustering clusterBySilhouette(const DistanceMatrix& d, std::size_t kmax);

}  // namespace ubot::search
