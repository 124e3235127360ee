// Scenario 6: the reference's rankings under its own other settings.
#include "spread.hpp"

#include <memory>

#include "bench/peers/peer_engines.hpp"
#include "bench/peers/peer_oracle.hpp"
#include "crosscheck.hpp"
#include "ubot/episode.hpp"

namespace validation {

namespace {

struct Column {
  std::vector<double> distance;
  int failed = 0;
};

Column columnOf(const std::vector<ubot::EpisodeResult>& episodes) {
  Column out;
  for (const ubot::EpisodeResult& e : episodes) {
    out.distance.push_back(ubot::distance(e.cog));
    out.failed += e.failed ? 1 : 0;
  }
  return out;
}

}  // namespace

SpreadResult measureSpread(const ubot::Robot& r, const ubot::Controller& c, int count, std::uint64_t seed, double dt,
                           double seconds, double sample_period, const std::string& reference,
                           const std::function<void(int, int)>& progress, int resamples, bool variants) {
  const bench::PeerEngine& peer = bench::builtPeer(reference, "--reference");
  const std::size_t G = ubot::geneRanges(c, r).size();
  const std::vector<double> genes = randomGenes(c, r, count, seed);
  const ubot::Robot full = steppedAt(r, dt), half = steppedAt(r, 0.5 * dt);
  const ubot::EpisodeSettings es{seconds, sample_period};
  const std::vector<bench::PeerVariant> none;
  const std::vector<bench::PeerVariant>& chosen = variants ? peer.variants : none;
  const int columns = 4 + static_cast<int>(chosen.size());
  int done = 0;
  auto tell = [&] {
    if (progress) progress(++done, columns);
  };
  auto peerColumn = [&](const ubot::Robot& robot, bench::PeerSetup setup) {
    return columnOf(bench::peerEpisodeEngine(std::move(setup))->run(robot, c, genes, count, es));
  };

  SpreadResult out;
  out.reference = reference;
  out.dt = dt;
  out.seconds = seconds;
  out.resamples = resamples;
  for (int k = 0; k < count; ++k) out.genes.emplace_back(genes.begin() + k * G, genes.begin() + (k + 1) * G);
  const Column ref = peerColumn(full, peer.setup(full));
  tell();
  out.reference_distance = ref.distance;
  out.reference_failed = ref.failed;
  std::vector<std::pair<std::string, Column>> cols;
  cols.emplace_back(referenceLabel(reference) + " dt/2", peerColumn(half, peer.setup(half)));
  tell();
  cols.emplace_back("ours", columnOf(ubot::runEpisodes(full, c, genes, count, es)));
  tell();
  cols.emplace_back("ours dt/2", columnOf(ubot::runEpisodes(half, c, genes, count, es)));
  tell();
  for (const bench::PeerVariant& v : chosen) {
    cols.emplace_back(v.name, peerColumn(full, v.setup(full)));
    tell();
  }

  for (auto& [name, col] : cols) {
    SpreadRow row;
    row.name = name;
    row.failed = col.failed;
    row.distance = std::move(col.distance);
    out.rows.push_back(std::move(row));
  }
  scoreSpread(out, seed);
  return out;
}

void scoreSpread(SpreadResult& s, std::uint64_t seed) {
  const std::vector<double>& R = s.reference_distance;
  const std::vector<double>& R_half = s.rows.at(0).distance;
  const std::vector<double>& ours = s.rows.at(1).distance;
  for (SpreadRow& row : s.rows) {
    row.vs_reference = agreement(row.distance, R);
    row.minus_half = spearmanDifference(row.distance, R, R_half, R, s.resamples, seed);
    row.ours_minus = spearmanDifference(ours, R, row.distance, R, s.resamples, seed);
  }
}

SpreadResult rescoreSpread(SpreadResult report, const ubot::Robot& r, const ubot::Controller& c, double sample_period,
                           std::uint64_t seed) {
  const int count = static_cast<int>(report.genes.size());
  const std::size_t G = ubot::geneRanges(c, r).size();
  std::vector<double> genes;
  for (const std::vector<double>& g : report.genes) {
    if (g.size() != G)
      throw ubot::InputError("--rescore: the report's controllers have " + std::to_string(g.size()) + " genes; " +
                             ubot::controllerName(c) + " on " + r.name + " has " + std::to_string(G));
    genes.insert(genes.end(), g.begin(), g.end());
  }
  const double dt = r.model.options.dt;
  const ubot::EpisodeSettings es{report.seconds, sample_period};
  auto oursRow = [&](const std::string& name, const ubot::Robot& robot) {
    for (SpreadRow& row : report.rows)
      if (row.name == name) {
        const Column col = columnOf(ubot::runEpisodes(robot, c, genes, count, es));
        row.distance = col.distance;
        row.failed = col.failed;
        return;
      }
    throw ubot::InputError("--rescore: the report has no \"" + name + "\" column");
  };
  oursRow("ours", steppedAt(r, dt));
  oursRow("ours dt/2", steppedAt(r, 0.5 * dt));
  report.ours_dt = dt;
  if (report.resamples <= 0) report.resamples = kSpreadResamples;
  scoreSpread(report, seed);
  return report;
}

}  // namespace validation
