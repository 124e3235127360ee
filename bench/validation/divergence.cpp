#include "divergence.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bench/peers/peer_oracle.hpp"
#include "crosscheck.hpp"
#include "engine/batch_state.hpp"
#include "ubot/episode.hpp"

namespace validation {

namespace {

const double kNever = std::numeric_limits<double>::quiet_NaN();

// The first sample time at which the two paths lie more than `threshold` apart.
double partingTime(const std::vector<ubot::CogSample>& a, const std::vector<ubot::CogSample>& b, double period,
                   double threshold) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t k = 0; k < n; ++k)
    if (std::hypot(a[k].x - b[k].x, a[k].y - b[k].y) > threshold) return static_cast<double>(k + 1) * period;
  return kNever;
}

// Our episodes with the events of every sample period, per robot.
std::vector<ubot::EpisodeResult> oursWithEvents(const ubot::Robot& r, const ubot::Controller& c,
                                                const std::vector<double>& genes, int count,
                                                const ubot::EpisodeSettings& es,
                                                std::vector<std::vector<unsigned>>& events) {
  const engine::Model& m = r.model;
  const long per_sample = std::max(1L, std::lround(es.sample_period / m.options.dt));
  const long samples = std::lround(es.seconds / m.options.dt) / per_sample;
  events.assign(count, std::vector<unsigned>(samples + 1, 0u));
  const double limit_band = 1e-3;  // rad: a joint this close to a bound is at its limit
  return ubot::runEpisodes(r, c, genes, count, es, [&](const engine::BatchState& s) {
    if (s.steps == 0) return;
    const long k = std::min<long>((s.steps - 1) / per_sample, samples);
    for (int l = 0; l < count; ++l) {
      unsigned e = 0;
      if (s.selfContacts(l) > 0) e |= kBoxBox;
      for (int j = 0; j < m.numJoints(); ++j)
        if (s.q(j, l) >= m.q_max[j] - limit_band || s.q(j, l) <= m.q_min[j] + limit_band) e |= kLimit;
      for (int v = 0; v < s.ground_mode.rows(); ++v)
        if (s.ground_mode(v, l) == 1.0) e |= kSlip;
      events[l][k] |= e;
    }
  });
}


}  // namespace

const char* divergenceEventName(int bit_index) {
  static const char* names[kDivergenceEvents] = {"box-box contact", "a joint at its limit", "a sliding ground point"};
  return names[bit_index];
}

std::string divergencePairName(int pair, const std::string& reference) {
  const std::string ref = referenceLabel(reference);
  switch (pair) {
    case kOursVsReference: return "ours vs " + ref;
    case kOursHalf: return "ours vs ours at dt/2";
    case kOursNudged: return "ours vs ours nudged";
    case kReferenceHalf: return ref + " vs " + ref + " at dt/2";
    default: return ref + " vs " + ref + " nudged";
  }
}

DivergenceResult measureDivergence(const ubot::Robot& r, const ubot::Controller& c, int count, std::uint64_t seed,
                                   double seconds, const std::string& reference, const DivergenceSettings& s,
                                   const std::function<void(int)>& progress) {
  const bench::PeerEngine& peer = bench::builtPeer(reference, "--reference");
  const std::vector<ubot::GeneRange> ranges = ubot::geneRanges(c, r);
  const std::size_t G = ranges.size();
  const std::vector<double> genes = randomGenes(c, r, count, seed);
  std::vector<double> nudged = genes;
  for (int k = 0; k < count; ++k) {
    double& p1 = nudged[k * G];
    p1 = p1 + s.nudge <= ranges[0].hi ? p1 + s.nudge : p1 - s.nudge;
  }
  const ubot::Robot half = steppedAt(r, 0.5 * r.model.options.dt);
  const ubot::EpisodeSettings es{seconds, s.sample_period};

  DivergenceResult out;
  out.reference = reference;
  out.seconds = seconds;
  out.settings = s;
  std::vector<std::vector<unsigned>> events;
  const auto ours = oursWithEvents(r, c, genes, count, es, events);
  const auto ours_half = ubot::runEpisodes(half, c, genes, count, es);
  const auto ours_nudged = ubot::runEpisodes(r, c, nudged, count, es);
  // The reference's models, built once (MuJoCo loads its MJCF for each).
  const auto ref_engine = bench::peerEpisodeEngine(peer, r), ref_half_engine = bench::peerEpisodeEngine(peer, half);
  std::vector<ubot::EpisodeResult> ref, ref_half, ref_nudged;
  for (int first = 0; first < count; first += 20) {  // batches, so that progress can be told
    const int n = std::min(20, count - first);
    const auto rows = [&](const std::vector<double>& g) {
      return std::vector<double>(g.begin() + first * G, g.begin() + (first + n) * G);
    };
    for (auto& e : ref_engine->run(r, c, rows(genes), n, es)) ref.push_back(std::move(e));
    for (auto& e : ref_half_engine->run(half, c, rows(genes), n, es)) ref_half.push_back(std::move(e));
    for (auto& e : ref_engine->run(r, c, rows(nudged), n, es)) ref_nudged.push_back(std::move(e));
    if (progress) progress(first + n);
  }

  const int window = std::max(1, static_cast<int>(std::lround(s.window / s.sample_period)));
  std::vector<double> times[kPairs];
  int parting_runs = 0, at[kDivergenceEvents] = {}, sooner = 0, used = 0;
  double windows = 0, any[kDivergenceEvents] = {};
  for (int k = 0; k < count; ++k) {
    DivergenceRun run;
    run.genes.assign(genes.begin() + k * G, genes.begin() + (k + 1) * G);
    run.failed = ours[k].failed || ours_half[k].failed || ours_nudged[k].failed || ref[k].failed ||
                 ref_half[k].failed || ref_nudged[k].failed;
    const auto part = [&](const ubot::EpisodeResult& a, const ubot::EpisodeResult& b) {
      return partingTime(a.cog, b.cog, s.sample_period, s.threshold);
    };
    run.parted[kOursVsReference] = part(ours[k], ref[k]);
    run.parted[kOursHalf] = part(ours[k], ours_half[k]);
    run.parted[kOursNudged] = part(ours[k], ours_nudged[k]);
    run.parted[kReferenceHalf] = part(ref[k], ref_half[k]);
    run.parted[kReferenceNudged] = part(ref[k], ref_nudged[k]);
    const std::vector<unsigned>& ev = events[k];
    // The events of samples [end - window, end).
    const auto inWindow = [&](int end) {
      unsigned e = 0;
      for (int i = std::max(0, end - window); i < end && i < static_cast<int>(ev.size()); ++i) e |= ev[i];
      return e;
    };
    if (!std::isnan(run.parted[kOursVsReference]))
      run.before = inWindow(static_cast<int>(std::lround(run.parted[kOursVsReference] / s.sample_period)));
    if (!run.failed) {
      ++used;
      for (int p = 0; p < kPairs; ++p) times[p].push_back(run.parted[p]);
      if (!std::isnan(run.parted[kOursVsReference])) {
        ++parting_runs;
        for (int b = 0; b < kDivergenceEvents; ++b) at[b] += (run.before >> b) & 1u;
        const double chaos = run.parted[kReferenceNudged];
        sooner += std::isnan(chaos) || run.parted[kOursVsReference] < chaos ? 1 : 0;
      }
      for (int end = window; end <= static_cast<int>(ev.size()) - 1; ++end) {
        const unsigned e = inWindow(end);
        windows += 1;
        for (int b = 0; b < kDivergenceEvents; ++b) any[b] += (e >> b) & 1u;
      }
    }
    out.failed += run.failed ? 1 : 0;
    out.runs.push_back(std::move(run));
  }
  for (int p = 0; p < kPairs; ++p) {
    std::vector<double> t = times[p];
    const double n = static_cast<double>(t.size());
    const auto never = std::count_if(t.begin(), t.end(), [](double x) { return std::isnan(x); });
    for (double& x : t)
      if (std::isnan(x)) x = seconds;
    out.never[p] = n > 0 ? never / n : 0.0;
    out.median_parted[p] = t.empty() ? kNever : median(t);
  }
  for (int b = 0; b < kDivergenceEvents; ++b) {
    out.at_parting[b] = parting_runs > 0 ? static_cast<double>(at[b]) / parting_runs : kNever;
    out.anytime[b] = windows > 0 ? any[b] / windows : kNever;
  }
  out.sooner_than_reference_chaos = used > 0 ? static_cast<double>(sooner) / used : kNever;
  return out;
}

}  // namespace validation
