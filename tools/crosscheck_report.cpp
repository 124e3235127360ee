// ubot crosscheck with Bullet: runs the scenarios of bench/peers/crosscheck.hpp
// and prints the report (text or JSON).
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <unistd.h>

#include "arguments.hpp"
#include "bench/peers/crosscheck.hpp"
#include "crosscheck_command.hpp"
#include "ubot/catalogue.hpp"

namespace tools {

namespace {

constexpr double kIdentityTolerance = 1e-12;
constexpr int kIdentitySamples = 100;
constexpr double kFreeFlightSeconds = 1.0;

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

// Shortest text that reads back to the same doubles: gaits are chaotic, so a
// person re-running a listed controller with `ubot sim --genes` needs every bit.
std::string geneText(const std::vector<double>& g) {
  std::string s;
  for (std::size_t k = 0; k < g.size(); ++k) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, g[k]);
    s += (k ? "," : "") + std::string(buf, res.ptr);
  }
  return s;
}

std::set<int> parseScenarios(const std::string& text) {
  std::set<int> out;
  for (double x : parseNumberList(text, "--scenarios")) {
    if (x != std::floor(x) || x < 1 || x > 4) throw ubot::InputError("--scenarios: allowed 1, 2, 3, 4 (e.g. 1,3)");
    out.insert(static_cast<int>(x));
  }
  return out;
}

nlohmann::json agreementJson(const peers::Agreement& a) {
  return {{"n", a.n}, {"pearson", a.pearson}, {"spearman", a.spearman}, {"median_abs_diff", a.median_abs_diff},
          {"max_abs_diff", a.max_abs_diff}};
}

std::string agreementLine(const char* name, const peers::Agreement& a) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "   %-28s %8.3f %9.3f %12.4f %10.4f\n", name, a.pearson, a.spearman,
                a.median_abs_diff, a.max_abs_diff);
  return buf;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int runCrosscheckReport(const CrosscheckOptions& o) {
  if (o.reference != "bullet") throw ubot::InputError("--reference " + o.reference + ": allowed: bullet");
  const std::set<int> scenarios = parseScenarios(o.scenarios);
  ubot::ModuleDescription d =
      ubot::loadModuleDescription(o.module_file.empty() ? ubot::defaultModuleFile() : o.module_file);
  if (o.dt >= 0) {
    if (!(o.dt > 0 && o.dt <= 0.01)) throw ubot::InputError("--dt " + std::to_string(o.dt) + ": allowed 0 < dt <= 0.01 s");
    d.options.dt = o.dt;
  }
  const double seconds = o.seconds >= 0 ? o.seconds : d.episode_seconds;
  if (!(seconds > 0 && seconds <= 3600)) throw ubot::InputError("--seconds: allowed 0 < seconds <= 3600");
  if (o.count < 2 || o.count > 100000) throw ubot::InputError("--count: allowed 2 .. 100000");
  if (o.worst < 0) throw ubot::InputError("--worst: allowed >= 0");
  ubot::Robot robot = ubot::buildNamedRobot(d, o.robot);
  robot.model.options.dt = d.options.dt;
  const ubot::ControllerType c = o.controller.empty() ? robot.config.controller : ubot::parseController(o.controller);
  ubot::checkControllerFits(c, robot);
  const double dt = robot.model.options.dt;
  const peers::BulletSettings bs;

  nlohmann::json j;
  std::ostringstream txt;
  j["reference"] = "bullet 3 (btMultiBody, double precision)";
  j["robot"] = robot.name;
  j["controller"] = ubot::controllerName(c);
  j["seed"] = o.seed;
  j["dt"] = dt;
  j["bullet_settings"] = {{"solver_iterations", bs.solver_iterations},
                          {"collision_margin", bs.collision_margin},
                          {"max_coordinate_velocity", bs.max_coordinate_velocity},
                          {"max_applied_impulse", bs.max_applied_impulse}};
  txt << "ubot crosscheck: our engine against Bullet 3 (btMultiBody, double precision)\n"
      << robot.name << ", " << ubot::controllerName(c) << " controller, dt = " << dt << " s, seed " << o.seed
      << "; Bullet: " << bs.solver_iterations << " solver iterations, margin " << bs.collision_margin
      << " m, no damping, no sleeping (docs/validation.md)\n";
  int status = 0;
  // Text goes out scenario by scenario (scenario 4 takes minutes); JSON at the end.
  auto flush = [&] {
    if (o.json) return;
    std::cout << txt.str() << std::flush;
    txt.str("");
  };
  flush();

  if (scenarios.count(1)) {
    const auto t0 = std::chrono::steady_clock::now();
    const peers::IdentityResult r = peers::checkIdentity(robot.model, kIdentitySamples, o.seed, bs);
    const double worst = std::max({r.position, r.rotation, r.cog, r.velocity});
    const bool pass = worst <= kIdentityTolerance;
    if (!pass) status = 1;
    j["identity"] = {{"samples", r.samples}, {"position", r.position}, {"rotation", r.rotation}, {"cog", r.cog},
                     {"velocity", r.velocity}, {"tolerance", kIdentityTolerance}, {"pass", pass}};
    txt << "\n1. Model identity: " << r.samples << " random root poses, velocities and joint states\n"
        << "   body positions  " << fmt("%.2e", r.position) << " m      body rotations  " << fmt("%.2e", r.rotation)
        << " rad\n   COG             " << fmt("%.2e", r.cog) << " m      body velocities " << fmt("%.2e", r.velocity)
        << " (rad/s, m/s)\n   largest difference " << fmt("%.2e", worst) << (pass ? " <= " : " > ")
        << fmt("%.0e", kIdentityTolerance) << (pass ? ": PASS" : ": FAIL") << "  (" << fmt("%.1f", seconds_since(t0))
        << " s)\n";
  }

  flush();

  if (scenarios.count(2)) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<double> genes = peers::freeFlightGenes(c, robot, o.seed);
    std::vector<peers::FreeFlightResult> rs;
    for (double h : {dt, dt / 10, dt / 100}) rs.push_back(peers::checkFreeFlight(robot, c, genes, h, kFreeFlightSeconds, bs));
    txt << "\n2. Contact-free: no ground or self-contacts, gravity on, released at rest 1 m up, genes "
        << geneText(genes) << ", " << kFreeFlightSeconds << " s\n   largest difference over time" << std::string(19, ' ');
    for (const auto& r : rs) txt << fmt("   dt = %.0e", r.dt);
    txt << "\n";
    using Getter = double (*)(const peers::FreeFlightResult&);
    const std::vector<std::pair<const char*, Getter>> rows_txt = {
        {"joints, same step (rad)", [](const peers::FreeFlightResult& r) { return r.same_time.joint; }},
        {"base position, same step (m)", [](const peers::FreeFlightResult& r) { return r.same_time.base_position; }},
        {"base rotation, same step (rad)", [](const peers::FreeFlightResult& r) { return r.same_time.base_rotation; }},
        {"joints, Bullet one step behind (rad)", [](const peers::FreeFlightResult& r) { return r.shifted.joint; }},
        {"base position, Bullet one step behind (m)", [](const peers::FreeFlightResult& r) { return r.shifted.base_position; }},
        {"base rotation, Bullet one step behind (rad)", [](const peers::FreeFlightResult& r) { return r.shifted.base_rotation; }},
        {"|angular momentum about COM|, ours (kg m2/s)", [](const peers::FreeFlightResult& r) { return r.ours_momentum; }},
        {"|angular momentum about COM|, Bullet", [](const peers::FreeFlightResult& r) { return r.bullet_momentum; }}};
    for (const auto& [name, get] : rows_txt) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "   %-46s", name);
      txt << buf;
      for (const auto& r : rs) txt << fmt("%12.2e", get(r));
      txt << "\n";
    }
    txt << "   order of convergence of the same-step joint difference:";
    for (std::size_t k = 1; k < rs.size(); ++k)
      txt << fmt(" %.2f", std::log10(rs[k - 1].same_time.joint / rs[k].same_time.joint));
    // Without gravity the robot has no linear momentum: this separates the
    // drift of each integrator's angular momentum about the COM from the rest.
    const peers::FreeFlightResult zero_g = peers::checkFreeFlight(robot, c, genes, dt, kFreeFlightSeconds, bs, false);
    txt << "\n   gravity off, dt = " << fmt("%.0e", dt) << ": joints, Bullet one step behind "
        << fmt("%.2e", zero_g.shifted.joint) << " rad; base rotation " << fmt("%.2e", zero_g.shifted.base_rotation)
        << " rad; |L about COM| ours " << fmt("%.1e", zero_g.ours_momentum) << ", Bullet "
        << fmt("%.1e", zero_g.bullet_momentum) << "\n";
    // With the root held (and no gravity, so no joint sags into a limit) the
    // two integrators are the same recursion one step apart: what is left is
    // the joint dynamics themselves.
    const peers::FreeFlightResult held =
        peers::checkFreeFlight(robot, c, genes, dt, kFreeFlightSeconds, bs, false, true);
    txt << "   root held, gravity off, dt = " << fmt("%.0e", dt) << ": joints, same step "
        << fmt("%.2e", held.same_time.joint) << " rad, Bullet one step behind " << fmt("%.2e", held.shifted.joint)
        << " rad  (" << fmt("%.1f", seconds_since(t0)) << " s)\n";
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : rs)
      rows.push_back({{"dt", r.dt},
                      {"same_time", {{"joint", r.same_time.joint}, {"base_position", r.same_time.base_position},
                                     {"base_rotation", r.same_time.base_rotation}}},
                      {"shifted", {{"joint", r.shifted.joint}, {"base_position", r.shifted.base_position},
                                   {"base_rotation", r.shifted.base_rotation}}},
                      {"angular_momentum_about_com", {{"ours", r.ours_momentum}, {"bullet", r.bullet_momentum}}}});
    j["contact_free"] = {{"genes", genes},
                         {"seconds", kFreeFlightSeconds},
                         {"runs", rows},
                         {"gravity_off", {{"dt", dt},
                                          {"shifted_joint", zero_g.shifted.joint},
                                          {"shifted_base_rotation", zero_g.shifted.base_rotation},
                                          {"root_held_shifted_joint", held.shifted.joint},
                                          {"root_held_same_step_joint", held.same_time.joint},
                                          {"angular_momentum_about_com",
                                           {{"ours", zero_g.ours_momentum}, {"bullet", zero_g.bullet_momentum}}}}}};
  }

  flush();

  if (scenarios.count(3)) {
    const auto t0 = std::chrono::steady_clock::now();
    const ubot::BodySpec* box = nullptr;
    for (const std::string& name : d.body_order)
      if (d.bodies.at(name).collides && box == nullptr) box = &d.bodies.at(name);
    if (box == nullptr) throw ubot::InputError(d.file + ": no body with a collision box for scenario 3");
    const std::vector<peers::ContactCase> cases =
        peers::checkSimpleContacts(robot.model.options, box->mass, box->collision_box, bs);
    txt << "\n3. Simple contacts: one box " << box->collision_box.x() << " x " << box->collision_box.y() << " x "
        << box->collision_box.z() << " m, " << box->mass << " kg, mu = " << robot.model.options.contact.ground_friction
        << "\n   " << std::string(44, ' ') << "   analytic      ours (error)          Bullet (error)\n";
    nlohmann::json rows = nlohmann::json::array();
    for (const peers::ContactCase& k : cases) {
      char buf[240];
      std::snprintf(buf, sizeof buf, "   %-44s %10.5f  %10.6f (%+.1e)  %10.6f (%+.1e)  %s\n", k.name.c_str(), k.analytic,
                    k.ours, k.ours - k.analytic, k.bullet, k.bullet - k.analytic, k.unit.c_str());
      txt << buf;
      rows.push_back({{"case", k.name}, {"unit", k.unit}, {"analytic", k.analytic}, {"analytic_is", k.analytic_note},
                      {"ours", k.ours}, {"bullet", k.bullet}});
    }
    txt << "   (" << fmt("%.1f", seconds_since(t0)) << " s)\n";
    j["simple_contacts"] = rows;
  }

  flush();

  if (scenarios.count(4)) {
    const auto t0 = std::chrono::steady_clock::now();
    auto progress = [&](int done) {
      if (isatty(2)) std::cerr << "\r   scenario 4: " << done << " / " << o.count << " controllers" << std::flush;
    };
    const peers::GaitResult g =
        peers::compareGaits(robot, c, o.count, o.seed, dt, seconds, d.sample_period, bs, progress);
    if (isatty(2)) std::cerr << "\r" << std::string(50, ' ') << "\r";
    txt << "\n4. Gaits: behaviour 4 (COG distance after " << seconds << " s) of " << o.count
        << " random controllers\n   " << std::string(28, ' ') << "  pearson  spearman  median |d| (m)  max |d| (m)\n"
        << agreementLine("ours vs Bullet", g.ours_vs_bullet)
        << agreementLine("Bullet dt/2 vs Bullet dt", g.bullet_half_vs_bullet)
        << agreementLine("ours dt/2 vs ours dt", g.ours_half_vs_ours)
        << agreementLine("ours dt/2 vs Bullet dt/2", g.ours_half_vs_bullet_half);
    if (g.failed) txt << "   " << g.failed << " run(s) diverged in an engine (kept at their last good COG)\n";
    std::vector<const peers::GaitRun*> order;
    for (const peers::GaitRun& r : g.runs) order.push_back(&r);
    std::sort(order.begin(), order.end(), [](const peers::GaitRun* a, const peers::GaitRun* b) {
      return std::abs(a->ours - a->bullet) > std::abs(b->ours - b->bullet);
    });
    order.resize(std::min<std::size_t>(order.size(), o.worst));
    if (!order.empty())
      txt << "   worst agreement (|ours - Bullet|), distances in m:\n"
          << "      ours  ours dt/2    Bullet  Bullet dt/2  genes\n";
    for (const peers::GaitRun* r : order) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "   %7.3f %10.3f %9.3f %12.3f  ", r->ours, r->ours_half, r->bullet, r->bullet_half);
      txt << buf << geneText(r->genes) << (r->failed ? "  (diverged)" : "") << "\n";
    }
    nlohmann::json runs = nlohmann::json::array();
    for (const peers::GaitRun& r : g.runs)
      runs.push_back({{"genes", r.genes}, {"ours", r.ours}, {"ours_half", r.ours_half}, {"bullet", r.bullet},
                      {"bullet_half", r.bullet_half}, {"failed", r.failed}});
    txt << "   (" << fmt("%.1f", seconds_since(t0)) << " s)\n";
    j["gaits"] = {{"seconds", seconds},
                  {"count", o.count},
                  {"ours_vs_bullet", agreementJson(g.ours_vs_bullet)},
                  {"bullet_half_vs_bullet", agreementJson(g.bullet_half_vs_bullet)},
                  {"ours_half_vs_ours", agreementJson(g.ours_half_vs_ours)},
                  {"ours_half_vs_bullet_half", agreementJson(g.ours_half_vs_bullet_half)},
                  {"failed", g.failed},
                  {"runs", runs}};
  }
  if (o.json) std::cout << j.dump(2) << "\n";
  flush();
  return status;
}

}  // namespace tools
