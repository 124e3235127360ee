#include "crosscheck_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "spread_format.hpp"

namespace validation {

namespace {

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

std::string wallText(double seconds) { return fmt("(%.1f s)", seconds); }

// Shortest text that reads back to the same doubles: gaits are chaotic, so a
// person re-running a listed controller with `ubot sim --genes` needs every bit.
std::string geneText(const std::vector<double>& g) {
  std::string s;
  for (std::size_t k = 0; k < g.size(); ++k) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, g[k]);
    if (k) s += ',';
    s.append(buf, res.ptr);
  }
  return s;
}

std::string identityText(const IdentityReport& id) {
  const IdentityResult& r = id.result;
  std::ostringstream txt;
  txt << "\n1. Model identity: " << r.samples << " random root poses, velocities and joint states\n"
      << "   body positions  " << fmt("%.2e", r.position) << " m      body rotations  " << fmt("%.2e", r.rotation)
      << " rad\n   COG             " << fmt("%.2e", r.cog) << " m      body velocities " << fmt("%.2e", r.velocity)
      << " (rad/s, m/s)\n   largest difference " << fmt("%.2e", id.largest) << (id.pass ? " <= " : " > ")
      << fmt("%.0e", kIdentityTolerance) << (id.pass ? ": PASS" : ": FAIL") << "  " << wallText(id.wall_seconds)
      << "\n";
  return txt.str();
}

std::string contactFreeText(const ContactFreeReport& cf, double dt) {
  const std::vector<FreeFlightResult>& rs = cf.runs;
  std::ostringstream txt;
  txt << "\n2. Contact-free: no ground or self-contacts, gravity on, released at rest 1 m up, genes "
      << geneText(cf.genes) << ", " << cf.seconds << " s\n   largest difference over time" << std::string(19, ' ');
  for (const auto& r : rs) txt << fmt("   dt = %.0e", r.dt);
  txt << "\n";
  using Getter = double (*)(const FreeFlightResult&);
  const std::vector<std::pair<const char*, Getter>> rows = {
      {"joints, same step (rad)", [](const FreeFlightResult& r) { return r.same_time.joint; }},
      {"base position, same step (m)", [](const FreeFlightResult& r) { return r.same_time.base_position; }},
      {"base rotation, same step (rad)", [](const FreeFlightResult& r) { return r.same_time.base_rotation; }},
      {"joints, Bullet one step behind (rad)", [](const FreeFlightResult& r) { return r.shifted.joint; }},
      {"base position, Bullet one step behind (m)", [](const FreeFlightResult& r) { return r.shifted.base_position; }},
      {"base rotation, Bullet one step behind (rad)", [](const FreeFlightResult& r) { return r.shifted.base_rotation; }},
      {"|angular momentum about COM|, ours (kg m2/s)", [](const FreeFlightResult& r) { return r.ours_momentum; }},
      {"|angular momentum about COM|, Bullet", [](const FreeFlightResult& r) { return r.bullet_momentum; }},
      {"joints, ours vs the continuous answer (rad)", [](const FreeFlightResult& r) { return r.ours_exact.joint; }},
      {"joints, Bullet vs the continuous answer (rad)", [](const FreeFlightResult& r) { return r.bullet_exact.joint; }},
      {"base rotation, ours vs the continuous answer", [](const FreeFlightResult& r) { return r.ours_exact.base_rotation; }},
      {"base rotation, Bullet vs the continuous answer", [](const FreeFlightResult& r) { return r.bullet_exact.base_rotation; }}};
  for (const auto& [name, get] : rows) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "   %-46s", name);
    txt << buf;
    for (const auto& r : rs) txt << fmt("%12.2e", get(r));
    txt << "\n";
  }
  txt << "   the continuous answer: the same ABA with continuous targets, RK4 at h = " << fmt("%.0e", cf.exact.h)
      << " s, its own joint error (h against 2 h) " << fmt("%.1e", cf.exact.joint_error) << " rad; it has no joint limits,\n"
      << "   so it is compared "
      << (cf.exact.within_limits == static_cast<long>(cf.exact.states.size())
              ? std::string("over the whole flight (no joint leaves its range)")
              : "until a joint leaves its range, t = " + fmt("%.3f", cf.exact.within_limits * cf.exact.sample) + " s")
      << "\n";
  txt << "   order of convergence of the same-step joint difference:";
  for (std::size_t k = 1; k < rs.size(); ++k)
    txt << fmt(" %.2f", std::log10(rs[k - 1].same_time.joint / rs[k].same_time.joint));
  const FreeFlightResult& zero_g = cf.gravity_off;
  txt << "\n   gravity off, dt = " << fmt("%.0e", dt) << ": joints, Bullet one step behind "
      << fmt("%.2e", zero_g.shifted.joint) << " rad; base rotation " << fmt("%.2e", zero_g.shifted.base_rotation)
      << " rad; |L about COM| ours " << fmt("%.1e", zero_g.ours_momentum) << ", Bullet "
      << fmt("%.1e", zero_g.bullet_momentum) << "\n";
  txt << "   root held, gravity off, dt = " << fmt("%.0e", dt) << ": joints, same step "
      << fmt("%.2e", cf.root_held.same_time.joint) << " rad, Bullet one step behind "
      << fmt("%.2e", cf.root_held.shifted.joint) << " rad  " << wallText(cf.wall_seconds) << "\n";
  return txt.str();
}

std::string simpleContactsText(const SimpleContactsReport& sc) {
  std::ostringstream txt;
  txt << "\n3. Simple contacts: one box " << sc.box_size.x() << " x " << sc.box_size.y() << " x " << sc.box_size.z()
      << " m, " << sc.box_mass << " kg, mu = " << sc.friction << "\n   " << std::string(44, ' ')
      << "   analytic      ours (error)          Bullet (error)\n";
  for (const ContactCase& k : sc.cases) {
    char buf[240];
    std::snprintf(buf, sizeof buf, "   %-44s %10.5f  %10.6f (%+.1e)  %10.6f (%+.1e)  %s\n", k.name.c_str(), k.analytic,
                  k.ours, k.ours - k.analytic, k.bullet, k.bullet - k.analytic, k.unit.c_str());
    txt << buf;
  }
  txt << "   " << wallText(sc.wall_seconds) << "\n";
  return txt.str();
}

std::string agreementLine(const char* name, const Agreement& a) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "   %-28s %8.3f %9.3f %12.4f %10.4f\n", name, a.pearson, a.spearman,
                a.median_abs_diff, a.max_abs_diff);
  return buf;
}

std::string gaitText(const GaitReport& gr) {
  const GaitResult& g = gr.result;
  const std::string ref = referenceLabel(g.reference);
  std::ostringstream txt;
  txt << "\n4. Gaits: behaviour 4 (COG distance after " << g.seconds << " s) of " << gr.count
      << " random controllers\n   " << std::string(28, ' ') << "  pearson  spearman  median |d| (m)  max |d| (m)\n"
      << agreementLine(("ours vs " + ref).c_str(), g.ours_vs_reference)
      << agreementLine((ref + " dt/2 vs " + ref + " dt").c_str(), g.reference_half_vs_reference)
      << agreementLine("ours dt/2 vs ours dt", g.ours_half_vs_ours)
      << agreementLine(("ours dt/2 vs " + ref + " dt/2").c_str(), g.ours_half_vs_reference_half);
  if (g.failed) txt << "   " << g.failed << " run(s) diverged in an engine (kept at their last sample)\n";
  if (!gr.worst.empty()) {
    char head[160];
    std::snprintf(head, sizeof head, "      ours  ours dt/2 %9s %12s  genes\n", ref.c_str(), (ref + " dt/2").c_str());
    txt << "   worst agreement (|ours - " << ref << "|), distances in m:\n" << head;
  }
  for (int k : gr.worst) {
    const GaitRun& r = g.runs[k];
    char buf[160];
    std::snprintf(buf, sizeof buf, "   %7.3f %10.3f %9.3f %12.3f  ", r.ours, r.ours_half, r.reference, r.reference_half);
    txt << buf << geneText(r.genes) << (r.failed ? "  (diverged)" : "") << "\n";
  }
  txt << "   " << wallText(gr.wall_seconds) << "\n";
  return txt.str();
}

nlohmann::json agreementJson(const Agreement& a) {
  return {{"n", a.n}, {"pearson", a.pearson}, {"spearman", a.spearman}, {"median_abs_diff", a.median_abs_diff},
          {"max_abs_diff", a.max_abs_diff}};
}

nlohmann::json identityJson(const IdentityReport& id) {
  const IdentityResult& r = id.result;
  return {{"samples", r.samples}, {"position", r.position}, {"rotation", r.rotation}, {"cog", r.cog},
          {"velocity", r.velocity}, {"tolerance", kIdentityTolerance}, {"pass", id.pass}};
}

nlohmann::json contactFreeJson(const ContactFreeReport& cf, double dt) {
  nlohmann::json rows = nlohmann::json::array();
  for (const FreeFlightResult& r : cf.runs)
    rows.push_back({{"dt", r.dt},
                    {"same_time", {{"joint", r.same_time.joint}, {"base_position", r.same_time.base_position},
                                   {"base_rotation", r.same_time.base_rotation}}},
                    {"shifted", {{"joint", r.shifted.joint}, {"base_position", r.shifted.base_position},
                                 {"base_rotation", r.shifted.base_rotation}}},
                    {"angular_momentum_about_com", {{"ours", r.ours_momentum}, {"bullet", r.bullet_momentum}}},
                    {"ours_vs_continuous", {{"joint", r.ours_exact.joint}, {"base_position", r.ours_exact.base_position},
                                            {"base_rotation", r.ours_exact.base_rotation}}},
                    {"bullet_vs_continuous", {{"joint", r.bullet_exact.joint},
                                              {"base_position", r.bullet_exact.base_position},
                                              {"base_rotation", r.bullet_exact.base_rotation}}}});
  const FreeFlightResult& zero_g = cf.gravity_off;
  return {{"genes", cf.genes},
          {"seconds", cf.seconds},
          {"continuous",
           {{"rk4_step", cf.exact.h}, {"sample", cf.exact.sample}, {"joint_error", cf.exact.joint_error},
            {"compared_until", cf.exact.within_limits * cf.exact.sample}}},
          {"runs", rows},
          {"gravity_off", {{"dt", dt},
                           {"shifted_joint", zero_g.shifted.joint},
                           {"shifted_base_rotation", zero_g.shifted.base_rotation},
                           {"root_held_shifted_joint", cf.root_held.shifted.joint},
                           {"root_held_same_step_joint", cf.root_held.same_time.joint},
                           {"angular_momentum_about_com",
                            {{"ours", zero_g.ours_momentum}, {"bullet", zero_g.bullet_momentum}}}}}};
}

nlohmann::json simpleContactsJson(const SimpleContactsReport& sc) {
  nlohmann::json rows = nlohmann::json::array();
  for (const ContactCase& k : sc.cases)
    rows.push_back({{"case", k.name}, {"unit", k.unit}, {"analytic", k.analytic}, {"analytic_is", k.analytic_note},
                    {"ours", k.ours}, {"bullet", k.bullet}});
  return rows;
}

// The keys name the reference: "bullet", "ours_vs_bullet", "mujoco_half", ...
nlohmann::json gaitJson(const GaitReport& gr) {
  const GaitResult& g = gr.result;
  const std::string& ref = g.reference;
  nlohmann::json runs = nlohmann::json::array();
  for (const GaitRun& r : g.runs)
    runs.push_back({{"genes", r.genes}, {"ours", r.ours}, {"ours_half", r.ours_half}, {ref, r.reference},
                    {ref + "_half", r.reference_half}, {"failed", r.failed}});
  return {{"seconds", g.seconds},
          {"count", gr.count},
          {"reference", ref},
          {"ours_vs_" + ref, agreementJson(g.ours_vs_reference)},
          {ref + "_half_vs_" + ref, agreementJson(g.reference_half_vs_reference)},
          {"ours_half_vs_ours", agreementJson(g.ours_half_vs_ours)},
          {"ours_half_vs_" + ref + "_half", agreementJson(g.ours_half_vs_reference_half)},
          {"failed", g.failed},
          {"runs", runs}};
}

std::string divergenceText(const DivergenceResult& d, double wall_seconds) {
  std::ostringstream txt;
  const DivergenceSettings& s = d.settings;
  txt << "\n5. Divergence: " << d.runs.size() << " random controllers, " << d.seconds
      << " s; two COG paths have parted once " << s.threshold * 100 << " cm apart (sampled every " << s.sample_period
      << " s); nudged: p1 + " << s.nudge << "\n   " << std::string(30, ' ') << "median parting (s)  never\n";
  for (int p = 0; p < kPairs; ++p) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "   %-30s %12.2f %11.0f %%\n", divergencePairName(p, d.reference).c_str(),
                  d.median_parted[p], 100 * d.never[p]);
    txt << buf;
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "   ours and the reference part sooner than the reference from itself nudged: %.0f %%\n",
                100 * d.sooner_than_reference_chaos);
  txt << buf << "   in ours, in the " << s.window << " s before ours and the reference part (against any such window):\n";
  for (int b = 0; b < kDivergenceEvents; ++b) {
    std::snprintf(buf, sizeof buf, "      %-24s %5.0f %%  (%3.0f %%)\n", divergenceEventName(b), 100 * d.at_parting[b],
                  100 * d.anytime[b]);
    txt << buf;
  }
  if (d.failed) txt << "   " << d.failed << " controller(s) left out: a path diverged numerically\n";
  txt << "   " << wallText(wall_seconds) << "\n";
  return txt.str();
}

nlohmann::json divergenceJson(const DivergenceResult& d) {
  const auto num = [](double x) { return std::isnan(x) ? nlohmann::json() : nlohmann::json(x); };
  nlohmann::json pairs = nlohmann::json::object(), events = nlohmann::json::object(),
                 runs = nlohmann::json::array();
  static const char* keys[kPairs] = {"ours_vs_reference", "ours_half", "ours_nudged", "reference_half",
                                     "reference_nudged"};
  for (int p = 0; p < kPairs; ++p)
    pairs[keys[p]] = {{"median_parting_s", num(d.median_parted[p])}, {"never", d.never[p]}};
  static const char* event_keys[kDivergenceEvents] = {"box_box", "limit", "slip"};
  for (int b = 0; b < kDivergenceEvents; ++b)
    events[event_keys[b]] = {{"before_parting", num(d.at_parting[b])}, {"any_window", num(d.anytime[b])}};
  for (const DivergenceRun& r : d.runs) {
    nlohmann::json parted = nlohmann::json::object();
    for (int p = 0; p < kPairs; ++p) parted[keys[p]] = num(r.parted[p]);
    nlohmann::json before = nlohmann::json::array();
    for (int b = 0; b < kDivergenceEvents; ++b)
      if ((r.before >> b) & 1u) before.push_back(event_keys[b]);
    runs.push_back({{"genes", r.genes}, {"parted_s", parted}, {"events_before", before}, {"failed", r.failed}});
  }
  const DivergenceSettings& s = d.settings;
  return {{"reference", d.reference},
          {"seconds", d.seconds},
          {"threshold_m", s.threshold},
          {"sample_period_s", s.sample_period},
          {"window_s", s.window},
          {"nudge", s.nudge},
          {"pairs", pairs},
          {"events", events},
          {"sooner_than_reference_chaos", num(d.sooner_than_reference_chaos)},
          {"failed", d.failed},
          {"runs", runs}};
}

}  // namespace

std::string crosscheckHeaderText(const CrosscheckReport& r) {
  std::ostringstream txt;
  if (r.reference == "mujoco") {
    txt << "ubot crosscheck: our engine against MuJoCo (stiff contacts, as ubot bench --peers runs it)\n"
        << r.robot << ", " << r.controller << " controller, dt = " << r.dt << " s, seed " << r.seed
        << " (docs/performance.md, \"MuJoCo\")\n";
    return txt.str();
  }
  txt << "ubot crosscheck: our engine against Bullet 3 (btMultiBody, double precision)\n"
      << r.robot << ", " << r.controller << " controller, dt = " << r.dt << " s, seed " << r.seed
      << "; Bullet: " << r.bullet.solver_iterations << " solver iterations, margin " << r.bullet.collision_margin
      << " m, no damping, no sleeping (docs/validation.md)\n";
  return txt.str();
}

std::string crosscheckScenarioText(const CrosscheckReport& r, int scenario) {
  if (scenario == 1 && r.identity) return identityText(*r.identity);
  if (scenario == 2 && r.contact_free) return contactFreeText(*r.contact_free, r.dt);
  if (scenario == 3 && r.simple_contacts) return simpleContactsText(*r.simple_contacts);
  if (scenario == 4 && r.gaits) return gaitText(*r.gaits);
  if (scenario == 5 && r.divergence) return divergenceText(*r.divergence, r.divergence_wall_seconds);
  if (scenario == 6 && r.spread) return spreadText(*r.spread, r.spread_wall_seconds);
  return "";
}

std::string crosscheckText(const CrosscheckReport& r) {
  std::string s = crosscheckHeaderText(r);
  for (int k = 1; k <= 6; ++k) s += crosscheckScenarioText(r, k);
  return s;
}

nlohmann::json crosscheckJson(const CrosscheckReport& r) {
  nlohmann::json j;
  j["reference"] = r.reference == "mujoco" ? "mujoco (stiff contacts, as ubot bench --peers runs it)"
                                           : "bullet 3 (btMultiBody, double precision)";
  j["robot"] = r.robot;
  j["controller"] = r.controller;
  j["seed"] = r.seed;
  j["dt"] = r.dt;
  if (r.reference == "bullet")
    j["bullet_settings"] = {{"solver_iterations", r.bullet.solver_iterations},
                          {"collision_margin", r.bullet.collision_margin},
                          {"max_coordinate_velocity", r.bullet.max_coordinate_velocity},
                          {"max_applied_impulse", r.bullet.max_applied_impulse}};
  if (r.identity) j["identity"] = identityJson(*r.identity);
  if (r.contact_free) j["contact_free"] = contactFreeJson(*r.contact_free, r.dt);
  if (r.simple_contacts) j["simple_contacts"] = simpleContactsJson(*r.simple_contacts);
  if (r.gaits) j["gaits"] = gaitJson(*r.gaits);
  if (r.divergence) j["divergence"] = divergenceJson(*r.divergence);
  if (r.spread) j["spread"] = spreadJson(*r.spread);
  return j;
}

}  // namespace validation
