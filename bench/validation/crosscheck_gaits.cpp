// Scenario 4: the distance gaits reach (behaviour 4) in ours and in a reference engine.
#include <algorithm>
#include <cmath>

#include "bench/peers/peer_oracle.hpp"
#include "crosscheck.hpp"
#include "ubot/episode.hpp"

namespace validation {

ubot::Robot steppedAt(const ubot::Robot& r, double dt) {
  ubot::Robot out = r;
  out.model.options.dt = dt;
  return out;
}

std::string referenceLabel(const std::string& reference) { return reference == "mujoco" ? "MuJoCo" : "Bullet"; }

GaitResult compareGaits(const ubot::Robot& r, const ubot::Controller& c, int count, std::uint64_t seed, double dt,
                        double seconds, double sample_period, const std::string& reference,
                        const std::function<void(int)>& progress) {
  const bench::PeerEngine& peer = bench::builtPeer(reference, "--reference");
  const std::size_t G = ubot::geneRanges(c, r).size();
  const std::vector<double> genes = randomGenes(c, r, count, seed);
  const ubot::Robot full = steppedAt(r, dt), half = steppedAt(r, 0.5 * dt);
  const ubot::EpisodeSettings es{seconds, sample_period};
  const std::vector<ubot::EpisodeResult> ours = ubot::runEpisodes(full, c, genes, count, es);
  const std::vector<ubot::EpisodeResult> ours_half = ubot::runEpisodes(half, c, genes, count, es);
  const auto ref_engine = bench::peerEpisodeEngine(peer, full), ref_half_engine = bench::peerEpisodeEngine(peer, half);
  // The reference's episodes in batches of 50, so that progress can be told.
  std::vector<ubot::EpisodeResult> ref, ref_half;
  for (int first = 0; first < count; first += 50) {
    const int n = std::min(50, count - first);
    const std::vector<double> rows(genes.begin() + first * G, genes.begin() + (first + n) * G);
    for (auto& e : ref_engine->run(full, c, rows, n, es)) ref.push_back(std::move(e));
    for (auto& e : ref_half_engine->run(half, c, rows, n, es)) ref_half.push_back(std::move(e));
    if (progress) progress(first + n);
  }

  GaitResult out;
  out.reference = reference;
  out.dt = dt;
  out.seconds = seconds;
  std::vector<double> a, ah, b, bh;
  for (int k = 0; k < count; ++k) {
    GaitRun run;
    run.genes.assign(genes.begin() + k * G, genes.begin() + (k + 1) * G);
    run.reference = ubot::distance(ref[k].cog);
    run.reference_half = ubot::distance(ref_half[k].cog);
    run.ours = ubot::distance(ours[k].cog);
    run.ours_half = ubot::distance(ours_half[k].cog);
    run.failed = ref[k].failed || ref_half[k].failed || ours[k].failed || ours_half[k].failed;
    out.failed += run.failed ? 1 : 0;
    a.push_back(run.ours);
    ah.push_back(run.ours_half);
    b.push_back(run.reference);
    bh.push_back(run.reference_half);
    out.runs.push_back(std::move(run));
  }
  if (count >= 2) {
    out.ours_vs_reference = agreement(a, b);
    out.reference_half_vs_reference = agreement(bh, b);
    out.ours_half_vs_ours = agreement(ah, a);
    out.ours_half_vs_reference_half = agreement(ah, bh);
  }
  return out;
}

}  // namespace validation
