#include "spread_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "crosscheck.hpp"
#include "search/file_io.hpp"
#include "spread_format.hpp"
#include "ubot/json_reader.hpp"

namespace validation {

namespace {

using ubot::InputError;
using ubot::JsonReader;

std::vector<double> numbers(const JsonReader& r) {
  if (!r.raw().is_array()) r.fail("expected an array of numbers");
  std::vector<double> x;
  for (std::size_t k = 0; k < r.raw().size(); ++k) x.push_back(r[k].number());
  return x;
}

// A column's distances, checked to have one per controller.
std::vector<double> distances(const JsonReader& r, std::size_t count) {
  std::vector<double> x = numbers(r);
  if (x.size() != count)
    r.fail("expected " + std::to_string(count) + " distances (one per controller), got " + std::to_string(x.size()));
  return x;
}

std::vector<double> firstRows(const std::vector<double>& x, int n) { return {x.begin(), x.begin() + n}; }

const SpreadRow* findRow(const SpreadResult& s, const std::string& name) {
  for (const SpreadRow& r : s.rows)
    if (r.name == name) return &r;
  return nullptr;
}

SpreadComparison::Subset subset(const std::vector<std::size_t>& rows, const std::vector<double>& ra,
                                const std::vector<double>& ha, const std::vector<double>& oa,
                                const std::vector<double>& rb, const std::vector<double>& hb,
                                const std::vector<double>& ob) {
  SpreadComparison::Subset s;
  s.rows = static_cast<int>(rows.size());
  if (s.rows < 2) {
    s.half_a = s.ours_a = s.half_b = s.ours_b = std::nan("");
    return s;
  }
  const std::vector<double> r1 = atRows(ra, rows), r2 = atRows(rb, rows);
  s.half_a = spearman(atRows(ha, rows), r1);
  s.ours_a = spearman(atRows(oa, rows), r1);
  s.half_b = spearman(atRows(hb, rows), r2);
  s.ours_b = spearman(atRows(ob, rows), r2);
  return s;
}

std::string intervalText(const Interval& i) {
  char t[64];
  std::snprintf(t, sizeof t, "[%+.3f, %+.3f]", i.low, i.high);
  return t;
}

ReportOrigin reportOrigin(const JsonReader& root) {
  ReportOrigin o;
  o.robot = root.at("robot").text();
  o.controller = root.at("controller").text();
  const double seed = root.at("seed").number();
  if (!(seed >= 0 && seed == std::floor(seed) && seed < 1.8e19)) root.at("seed").fail("expected a whole number >= 0");
  o.seed = static_cast<std::uint64_t>(seed);
  return o;
}

// Scenario 4's runs as the three columns scenario 6 starts with: R dt/2, ours,
// ours dt/2 (the same episodes, the same bits).
SpreadResult gaitsAsSpread(const JsonReader& root) {
  const JsonReader g = root.at("gaits");
  SpreadResult r;
  r.reference = g.at("reference").text();
  if (r.reference != "bullet" && r.reference != "mujoco") g.at("reference").fail("expected bullet or mujoco");
  r.dt = root.at("dt").positive();
  r.seconds = g.at("seconds").positive();
  const JsonReader runs = g.at("runs");
  if (!runs.raw().is_array() || runs.raw().size() < 2) runs.fail("expected the runs of 2 or more controllers");
  r.rows.resize(3);
  r.rows[0].name = referenceLabel(r.reference) + " dt/2";
  r.rows[1].name = "ours";
  r.rows[2].name = "ours dt/2";
  for (std::size_t k = 0; k < runs.raw().size(); ++k) {
    const JsonReader run = runs[k];
    r.genes.push_back(numbers(run.at("genes")));
    r.reference_distance.push_back(run.at(r.reference).number());
    r.rows[0].distance.push_back(run.at(r.reference + "_half").number());
    r.rows[1].distance.push_back(run.at("ours").number());
    r.rows[2].distance.push_back(run.at("ours_half").number());
  }
  return r;
}

}  // namespace

SpreadResult readSpreadReport(const std::string& path, ReportOrigin* origin) {
  const nlohmann::json doc = ubot::parseCommentedJson(ubot::search::readWholeFile(path, "cross-check report"), path);
  const JsonReader root(path, doc);
  if (!root.has("spread") && !root.has("gaits"))
    root.fail("no 'spread' or 'gaits': not the --json output of ubot crosscheck --scenarios 6 or 4");
  if (origin) *origin = reportOrigin(root);
  if (!root.has("spread")) return gaitsAsSpread(root);
  const JsonReader s = root.at("spread");
  SpreadResult r;
  r.reference = s.at("reference").text();
  r.dt = s.at("dt").positive();
  r.seconds = s.at("seconds").positive();
  const JsonReader genes = s.at("genes");
  if (!genes.raw().is_array() || genes.raw().size() < 2) genes.fail("expected the genes of 2 or more controllers");
  for (std::size_t k = 0; k < genes.raw().size(); ++k) r.genes.push_back(numbers(genes[k]));
  r.reference_distance = distances(s.at("reference_distance"), r.genes.size());
  // Optional: what a rescored report (rescoreSpread) keeps of the reference's columns.
  if (s.has("reference_failed")) r.reference_failed = s.at("reference_failed").integer(0, 1 << 30);
  if (s.has("resamples")) r.resamples = s.at("resamples").integer(1, 1 << 30);
  const JsonReader rows = s.at("rows");
  if (!rows.raw().is_array() || rows.raw().size() < 2) rows.fail("expected R dt/2 and ours, then the variants");
  for (std::size_t k = 0; k < rows.raw().size(); ++k) {
    SpreadRow row;
    row.name = rows[k].at("name").text();
    row.distance = distances(rows[k].at("distance"), r.genes.size());
    if (rows[k].has("failed")) row.failed = rows[k].at("failed").integer(0, 1 << 30);
    r.rows.push_back(row);
  }
  if (r.rows[1].name != "ours") rows[1].at("name").fail("expected \"ours\" (scenario 6 writes R dt/2, then ours)");
  return r;
}

SpreadComparison compareSpreads(const SpreadResult& a, const SpreadResult& b, int resamples, std::uint64_t seed) {
  const int n = static_cast<int>(std::min(a.genes.size(), b.genes.size()));
  if (n < 2) throw InputError("--compare: the two reports share fewer than 2 controllers");
  for (int k = 0; k < n; ++k)
    if (a.genes[k] != b.genes[k])
      throw InputError("--compare: controller " + std::to_string(k) +
                       " has other genes in the two reports (not the same --seed, robot and controller)");
  SpreadComparison c;
  c.a_reference = a.reference;
  c.b_reference = b.reference;
  c.rows = n;
  c.resamples = resamples;
  const std::vector<double> ra = firstRows(a.reference_distance, n), rb = firstRows(b.reference_distance, n);
  for (const SpreadRow& row : a.rows) {
    const SpreadRow* other = findRow(b, row.name);
    if (!other) continue;
    const std::vector<double> va = firstRows(row.distance, n), vb = firstRows(other->distance, n);
    c.columns.push_back({row.name, spearman(va, ra), spearman(vb, rb), spearmanDifference(va, ra, vb, rb, resamples, seed)});
  }
  const std::vector<double> ha = firstRows(a.rows[0].distance, n), oa = firstRows(a.rows[1].distance, n);
  const std::vector<double> hb = firstRows(b.rows[0].distance, n), ob = firstRows(b.rows[1].distance, n);
  const double half_a = spearman(ha, ra), ours_a = spearman(oa, ra);
  c.gap_a = half_a - ours_a;
  c.gap_b = spearman(hb, rb) - spearman(ob, rb);
  c.gap_a_minus_b = pairedBootstrap(
      n,
      [&](const std::vector<std::size_t>& rows) {
        const std::vector<double> r1 = atRows(ra, rows), r2 = atRows(rb, rows);
        return (spearman(atRows(ha, rows), r1) - spearman(atRows(oa, rows), r1)) -
               (spearman(atRows(hb, rows), r2) - spearman(atRows(ob, rows), r2));
      },
      resamples, seed);
  std::vector<std::size_t> same, other;
  for (int k = 0; k < n; ++k) (oa[k] == ob[k] ? same : other).push_back(static_cast<std::size_t>(k));
  c.ours_unchanged = subset(same, ra, ha, oa, rb, hb, ob);
  c.ours_changed = subset(other, ra, ha, oa, rb, hb, ob);
  c.b_reference_goal = spearman(rb, ra) - half_a;
  c.ours_goal = -c.gap_a;
  c.b_reference_goal_interval = spearmanDifference(rb, ra, ha, ra, resamples, seed);
  c.ours_goal_interval = spearmanDifference(oa, ra, ha, ra, resamples, seed);
  c.ours_minus_b_reference = spearmanDifference(oa, ra, rb, ra, resamples, seed);
  c.b_against_a.emplace_back(referenceLabel(b.reference) + " as benched", spearman(rb, ra));
  for (const SpreadRow& row : b.rows) c.b_against_a.emplace_back(row.name, spearman(firstRows(row.distance, n), ra));
  return c;
}

std::string comparisonText(const SpreadComparison& c, const std::string& a_file, const std::string& b_file) {
  const std::string ra = referenceLabel(c.a_reference), rb = referenceLabel(c.b_reference);
  std::ostringstream t;
  t << "Two cross-check runs on the same " << c.rows << " controllers (95 % intervals: paired bootstrap, "
    << c.resamples << " resamples)\n  A: " << a_file << " (" << ra << ")\n  B: " << b_file << " (" << rb << ")\n\n";
  char buf[400];
  std::snprintf(buf, sizeof buf, "  %-42s %8s %8s  %s\n", "spearman against its own R", "A", "B", "A minus B");
  t << buf;
  for (const ColumnComparison& x : c.columns) {
    std::snprintf(buf, sizeof buf, "  %-42s %8.3f %8.3f  %+.3f %s\n", x.name.c_str(), x.a, x.b, x.a - x.b,
                  intervalText(x.a_minus_b).c_str());
    t << buf;
  }
  std::snprintf(buf, sizeof buf, "  %-42s %8.3f %8.3f  %+.3f %s\n", "G = rho(R dt/2, R) - rho(ours, R)", c.gap_a,
                c.gap_b, c.gap_a - c.gap_b, intervalText(c.gap_a_minus_b).c_str());
  t << buf << "\n";
  if (c.ours_changed.rows == 0) t << "  ours the same to the bit in A and B in every row\n";
  if (c.ours_unchanged.rows == 0) t << "  ours not the same in A and B in any row\n";
  if (c.ours_changed.rows > 0 && c.ours_unchanged.rows > 0) {
    for (const auto& [label, x] : {std::pair{"ours the same in A and B", c.ours_unchanged},
                                   std::pair{"ours not the same", c.ours_changed}}) {
      const std::string head = std::string(label) + ", " + std::to_string(x.rows) + " rows";
      std::snprintf(buf, sizeof buf, "  %-42s %8s %8s\n    %-40s %8.3f %8.3f\n    %-40s %8.3f %8.3f\n", head.c_str(),
                    "A", "B", "rho(R dt/2, R)", x.half_a, x.half_b, "rho(ours, R)", x.ours_a, x.ours_b);
      t << buf;
    }
  }
  t << "\n  B's columns against A's " << ra << " as benched:\n";
  for (const auto& [name, rho] : c.b_against_a) {
    std::snprintf(buf, sizeof buf, "  %-42s %8.3f\n", name.c_str(), rho);
    t << buf;
  }
  t << "\n  The goal in A's world, rho(X, R) - rho(R dt/2, R), R = A's " << ra << " as benched:\n";
  std::snprintf(buf, sizeof buf, "  %-42s %+8.3f %s\n  %-42s %+8.3f %s\n  %-42s %+8.3f %s\n",
                ("X = B's " + rb + " as benched").c_str(), c.b_reference_goal,
                intervalText(c.b_reference_goal_interval).c_str(), "X = A's ours", c.ours_goal,
                intervalText(c.ours_goal_interval).c_str(), "ours minus B's reference", c.ours_goal - c.b_reference_goal,
                intervalText(c.ours_minus_b_reference).c_str());
  t << buf;
  return t.str();
}

namespace {

nlohmann::json subsetJson(const SpreadComparison::Subset& s) {
  return {{"rows", s.rows},
          {"half_vs_reference", {{"a", finiteJson(s.half_a)}, {"b", finiteJson(s.half_b)}}},
          {"ours_vs_reference", {{"a", finiteJson(s.ours_a)}, {"b", finiteJson(s.ours_b)}}}};
}

}  // namespace

nlohmann::json comparisonJson(const SpreadComparison& c) {
  nlohmann::json columns = nlohmann::json::array(), against = nlohmann::json::array();
  for (const ColumnComparison& x : c.columns)
    columns.push_back({{"name", x.name},
                       {"a", finiteJson(x.a)},
                       {"b", finiteJson(x.b)},
                       {"a_minus_b_interval", intervalJson(x.a_minus_b)}});
  for (const auto& [name, rho] : c.b_against_a) against.push_back({{"name", name}, {"spearman", finiteJson(rho)}});
  return {{"a_reference", c.a_reference},
          {"b_reference", c.b_reference},
          {"rows", c.rows},
          {"resamples", c.resamples},
          {"columns", columns},
          {"gap", {{"a", finiteJson(c.gap_a)}, {"b", finiteJson(c.gap_b)}, {"a_minus_b_interval", intervalJson(c.gap_a_minus_b)}}},
          {"ours_unchanged", subsetJson(c.ours_unchanged)},
          {"ours_changed", subsetJson(c.ours_changed)},
          {"b_against_a_reference", against},
          {"goal_in_a",
           {{"b_reference", {{"value", finiteJson(c.b_reference_goal)}, {"interval", intervalJson(c.b_reference_goal_interval)}}},
            {"ours", {{"value", finiteJson(c.ours_goal)}, {"interval", intervalJson(c.ours_goal_interval)}}},
            {"ours_minus_b_reference",
             {{"value", finiteJson(c.ours_goal - c.b_reference_goal)}, {"interval", intervalJson(c.ours_minus_b_reference)}}}}}};
}

}  // namespace validation
