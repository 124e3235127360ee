#include "search/kmedoids.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ubot::search {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A swap must lower the cost by more than this fraction of it: a neutral
// swap whose sum rounds a few ulps lower must not make SWAP cycle.
constexpr double kMinRelativeImprovement = 1e-12;

bool isMedoid(std::span<const std::size_t> medoids, std::size_t i) {
  return std::find(medoids.begin(), medoids.end(), i) != medoids.end();
}

// The medoids' clusters: a medoid in its own, every other point with its
// nearest medoid, ties to the lower cluster (medoids ascending).
std::vector<std::size_t> assign(const DistanceMatrix& d, std::span<const std::size_t> medoids) {
  std::vector<std::size_t> a(d.size());
  for (std::size_t j = 0; j < d.size(); ++j) {
    std::size_t best = 0;
    for (std::size_t c = 0; c < medoids.size(); ++c) {
      if (medoids[c] == j) { best = c; break; }
      if (d(j, medoids[c]) < d(j, medoids[best])) best = c;
    }
    a[j] = best;
  }
  return a;
}

// BUILD: start from the point of least total distance, then add the point
// that gives the lowest cost, k times.
std::vector<std::size_t> build(const DistanceMatrix& d, std::size_t k) {
  const std::size_t n = d.size();
  std::vector<double> nearest(n, kInf);
  std::vector<std::size_t> medoids;
  while (medoids.size() < k) {
    std::size_t best = n;
    double best_cost = kInf;
    for (std::size_t i = 0; i < n; ++i) {
      if (isMedoid(medoids, i)) continue;
      double c = 0;
      for (std::size_t j = 0; j < n; ++j) c += std::min(nearest[j], d(i, j));
      if (c < best_cost) best = i, best_cost = c;
    }
    medoids.push_back(best);
    for (std::size_t j = 0; j < n; ++j) nearest[j] = std::min(nearest[j], d(best, j));
  }
  std::sort(medoids.begin(), medoids.end());
  return medoids;
}

// SWAP: with each point's nearest and second-nearest medoid distance, the
// cost of exchanging medoid m for point h is one pass over the points.
void swap(const DistanceMatrix& d, std::vector<std::size_t>& medoids) {
  const std::size_t n = d.size(), k = medoids.size();
  std::vector<std::size_t> slot(n);
  std::vector<double> first(n), second(n);
  for (;;) {
    double cost = 0;
    for (std::size_t j = 0; j < n; ++j) {
      first[j] = second[j] = kInf;
      for (std::size_t c = 0; c < k; ++c) {
        const double x = d(j, medoids[c]);
        if (x < first[j]) second[j] = first[j], first[j] = x, slot[j] = c;
        else if (x < second[j]) second[j] = x;
      }
      cost += first[j];
    }
    double best_cost = cost;
    std::size_t best_m = k, best_h = n;
    for (std::size_t m = 0; m < k; ++m)
      for (std::size_t h = 0; h < n; ++h) {
        if (isMedoid(medoids, h)) continue;
        double c = 0;
        for (std::size_t j = 0; j < n; ++j) c += std::min(slot[j] == m ? second[j] : first[j], d(h, j));
        if (c < best_cost) best_cost = c, best_m = m, best_h = h;
      }
    if (best_m == k || cost - best_cost <= kMinRelativeImprovement * cost) return;
    medoids[best_m] = best_h;
    std::sort(medoids.begin(), medoids.end());
  }
}

}  // namespace

DistanceMatrix euclideanDistances(std::span<const std::vector<double>> points) {
  DistanceMatrix d(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].size() != points[0].size()) throw std::invalid_argument("euclideanDistances: points of unequal size");
    for (std::size_t j = 0; j < i; ++j) {
      double s = 0;
      for (std::size_t c = 0; c < points[i].size(); ++c) s += (points[i][c] - points[j][c]) * (points[i][c] - points[j][c]);
      d.set(i, j, std::sqrt(s));
    }
  }
  return d;
}

double medoidCost(const DistanceMatrix& d, std::span<const std::size_t> medoids) {
  double cost = 0;
  for (std::size_t j = 0; j < d.size(); ++j) {
    double x = kInf;
    for (std::size_t m : medoids) x = std::min(x, d(j, m));
    cost += x;
  }
  return cost;
}

Clustering kMedoids(const DistanceMatrix& d, std::size_t k) {
  if (k < 1 || k > d.size())
    throw std::invalid_argument("kMedoids: k = " + std::to_string(k) + " for " + std::to_string(d.size()) + " points");
  Clustering c;
  c.medoids = build(d, k);
  c.build_cost = medoidCost(d, c.medoids);
  swap(d, c.medoids);
  c.assignment = assign(d, c.medoids);
  c.cost = 0;
  for (std::size_t j = 0; j < d.size(); ++j) c.cost += d(j, c.medoids[c.assignment[j]]);
  return c;
}

std::vector<double> silhouettes(const DistanceMatrix& d, std::span<const std::size_t> assignment, std::size_t k) {
  const std::size_t n = d.size();
  if (assignment.size() != n || k < 2) throw std::invalid_argument("silhouettes: one cluster per point, k >= 2");
  std::vector<std::size_t> count(k, 0);
  for (std::size_t c : assignment) ++count.at(c);
  std::vector<double> s(n, 0.0), sum(k);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t own = assignment[i];
    if (count[own] < 2) continue;  // alone in its cluster: 0 by convention
    std::fill(sum.begin(), sum.end(), 0.0);
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) sum[assignment[j]] += d(i, j);
    const double a = sum[own] / static_cast<double>(count[own] - 1);
    double b = kInf;
    for (std::size_t c = 0; c < k; ++c)
      if (c != own && count[c] > 0) b = std::min(b, sum[c] / static_cast<double>(count[c]));
    const double scale = std::max(a, b);
    if (std::isfinite(b) && scale > 0) s[i] = (b - a) / scale;
  }
  return s;
}

double meanSilhouette(const DistanceMatrix& d, std::span<const std::size_t> assignment, std::size_t k) {
  const std::vector<double> s = silhouettes(d, assignment, k);
  double sum = 0;
  for (double x : s) sum += x;
  return sum / static_cast<double>(s.size());
}

ChosenClustering clusterBySilhouette(const DistanceMatrix& d, std::size_t kmax) {
  const std::size_t n = d.size();
  if (n < 3 || kmax < 2)
    throw std::invalid_argument("clusterBySilhouette: needs 3 or more points and kmax >= 2");
  const std::size_t top = std::min(kmax, n - 1);
  std::vector<Clustering> per_k(top - 1);
  std::vector<double> score(top - 1);
  // Each k is its own task writing its own slot: no result depends on the threads.
  tbb::parallel_for(std::size_t{2}, top + 1, [&](std::size_t k) {
    per_k[k - 2] = kMedoids(d, k);
    score[k - 2] = meanSilhouette(d, per_k[k - 2].assignment, k);
  });
  std::size_t best = 0;
  for (std::size_t i = 1; i < score.size(); ++i)
    if (score[i] > score[best]) best = i;
  return {best + 2, score, std::move(per_k[best])};
}

}  // namespace ubot::search
