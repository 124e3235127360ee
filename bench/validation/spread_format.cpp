#include "spread_format.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "crosscheck.hpp"

namespace validation {

nlohmann::json finiteJson(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

nlohmann::json intervalJson(const Interval& i) { return {finiteJson(i.low), finiteJson(i.high)}; }

std::string spreadText(const SpreadResult& s, double wall_seconds) {
  const std::string ref = referenceLabel(s.reference);
  std::ostringstream txt;
  txt << "\n6. The reference's own spread: behaviour 4 (COG distance after " << s.seconds << " s) of "
      << s.reference_distance.size() << " random controllers, each column against " << ref
      << " as benched\n   (95 % intervals: paired bootstrap, " << s.resamples << " resamples)\n";
  if (!s.ours_module.empty())
    txt << "   ours and ours dt/2 re-run at dt = " << s.ours_dt << " s with " << s.ours_module
        << "; " << ref << "'s columns as stored\n";
  char buf[240];
  std::snprintf(buf, sizeof buf, "   %-30s %8s  %-26s %-26s %s\n", "column", "spearman",
                ("minus " + ref + " dt/2's").c_str(), "ours' minus this", "failed");
  txt << buf;
  for (const SpreadRow& r : s.rows) {
    std::snprintf(buf, sizeof buf, "   %-30s %8.3f  %+.3f [%+.3f, %+.3f]     %+.3f [%+.3f, %+.3f]     %d\n",
                  r.name.c_str(), r.vs_reference.spearman, r.vs_reference.spearman - s.rows[0].vs_reference.spearman,
                  r.minus_half.low, r.minus_half.high, s.rows[1].vs_reference.spearman - r.vs_reference.spearman,
                  r.ours_minus.low, r.ours_minus.high, r.failed);
    txt << buf;
  }
  if (s.reference_failed) txt << "   " << s.reference_failed << " run(s) diverged in " << ref << " as benched\n";
  char tail[64];
  std::snprintf(tail, sizeof tail, "   (%.1f s)\n", wall_seconds);
  txt << tail;
  return txt.str();
}

nlohmann::json spreadJson(const SpreadResult& s) {
  nlohmann::json rows = nlohmann::json::array();
  for (const SpreadRow& r : s.rows)
    rows.push_back({{"name", r.name},
                    {"spearman", finiteJson(r.vs_reference.spearman)},
                    {"pearson", finiteJson(r.vs_reference.pearson)},
                    {"minus_half_interval", intervalJson(r.minus_half)},
                    {"ours_minus_interval", intervalJson(r.ours_minus)},
                    {"failed", r.failed},
                    {"distance", r.distance}});
  nlohmann::json j = {{"reference", s.reference}, {"dt", s.dt},       {"seconds", s.seconds},
                      {"resamples", s.resamples}, {"genes", s.genes}, {"reference_distance", s.reference_distance},
                      {"reference_failed", s.reference_failed},       {"rows", rows}};
  if (!s.ours_module.empty()) j["ours_rescored"] = {{"module", s.ours_module}, {"dt", s.ours_dt}};
  return j;
}

}  // namespace validation
