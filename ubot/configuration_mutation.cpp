#include "configuration_mutation.hpp"

#include <algorithm>

#include "search/input_error.hpp"

namespace ubot {
namespace {

constexpr int kTurns[] = {0, 90, 180, 270};

// Uniform on 0 .. n-1 (n > 0) from one draw.
int pick(search::Rng& rng, std::size_t n) {
  return std::min(static_cast<int>(rng.uniform01() * static_cast<double>(n)), static_cast<int>(n) - 1);
}

std::vector<std::string> faceNames(const ModuleDescription& d) {
  std::vector<std::string> names;
  for (const auto& [name, face] : d.faces) names.push_back(name);
  return names;
}

// Module m's faces that nothing docks to, in the module file's order.
std::vector<std::string> freeFaces(const ModuleDescription& d, const ConfigurationGenome& g, int m) {
  std::vector<std::string> free;
  for (const std::string& f : faceNames(d)) {
    bool used = m > 0 && g.modules[m].face == f;
    for (std::size_t k = 1; k < g.modules.size(); ++k)
      used = used || (g.modules[k].parent == m && g.modules[k].parent_face == f);
    if (!used) free.push_back(f);
  }
  return free;
}

Locomotion randomLocomotion(search::Rng& rng) { return static_cast<Locomotion>(pick(rng, 3)); }

// Adds a module docked to a random free face; false when no face is free.
bool addModule(const ModuleDescription& d, ConfigurationGenome& g, search::Rng& rng) {
  std::vector<int> open;
  for (int m = 0; m < static_cast<int>(g.modules.size()); ++m)
    if (!freeFaces(d, g, m).empty()) open.push_back(m);
  if (open.empty()) return false;
  GenomeModule x;
  x.parent = open[pick(rng, open.size())];
  const std::vector<std::string> free = freeFaces(d, g, x.parent);
  x.parent_face = free[pick(rng, free.size())];
  const std::vector<std::string> all = faceNames(d);
  x.face = all[pick(rng, all.size())];
  x.turn_deg = kTurns[pick(rng, 4)];
  x.locomotion = randomLocomotion(rng);
  g.modules.push_back(x);
  return true;
}

std::vector<int> leaves(const ConfigurationGenome& g) {
  std::vector<int> out;
  for (int m = 1; m < static_cast<int>(g.modules.size()); ++m) {
    bool parent = false;
    for (const GenomeModule& x : g.modules) parent = parent || x.parent == m;
    if (!parent) out.push_back(m);
  }
  return out;
}

void removeLeaf(ConfigurationGenome& g, int leaf) {
  g.modules.erase(g.modules.begin() + leaf);
  for (GenomeModule& x : g.modules)
    if (x.parent > leaf) --x.parent;
}

void redock(const ModuleDescription& d, ConfigurationGenome& g, int m, search::Rng& rng) {
  GenomeModule& x = g.modules[m];
  // The faces freed by undocking m are free again for the redraw.
  x.parent_face = x.face = "";
  std::vector<std::string> parent_free = freeFaces(d, g, x.parent);
  x.parent_face = parent_free[pick(rng, parent_free.size())];
  std::vector<std::string> own_free = freeFaces(d, g, m);
  x.face = own_free[pick(rng, own_free.size())];
  x.turn_deg = kTurns[pick(rng, 4)];
}

}  // namespace

std::string whyInvalid(const ValidityRule& rule, const ConfigurationGenome& g) {
  const int n = static_cast<int>(g.modules.size());
  if (n < rule.min_modules || n > rule.max_modules)
    return std::to_string(n) + " modules; allowed " + std::to_string(rule.min_modules) + " .. " +
           std::to_string(rule.max_modules);
  if (locomotiveJoints(g) == 0) return "no locomotive joint";
  const ModuleDescription& d = *rule.module;
  for (int m = 1; m < n; ++m) {
    const GenomeModule& x = g.modules[m];
    if (x.parent < 0 || x.parent >= m) return "module " + std::to_string(m) + ": its parent is not an earlier module";
    if (!d.faces.count(x.parent_face) || !d.faces.count(x.face)) return "module " + std::to_string(m) + ": unknown face";
    if (std::find(std::begin(kTurns), std::end(kTurns), x.turn_deg) == std::end(kTurns))
      return "module " + std::to_string(m) + ": turn " + std::to_string(x.turn_deg) + "; allowed 0, 90, 180, 270";
  }
  Configuration c = toConfiguration(g, rule.controller, "candidate");
  try {
    checkConfiguration(d, c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Mutation mutate(const ConfigurationGenome& g, const ValidityRule& rule, search::Rng& rng) {
  const ModuleDescription& d = *rule.module;
  const int n = static_cast<int>(g.modules.size());
  std::vector<std::string> ops;
  if (n < rule.max_modules) ops.push_back("add-module");
  if (n > rule.min_modules && !leaves(g).empty()) ops.push_back("remove-leaf");
  if (n > 1) ops.push_back("redock");
  ops.push_back("locomotion");
  Mutation out{g, ops[pick(rng, ops.size())]};
  ConfigurationGenome& c = out.genome;
  if (out.op == "add-module") {
    addModule(d, c, rng);
  } else if (out.op == "remove-leaf") {
    const std::vector<int> l = leaves(c);
    removeLeaf(c, l[pick(rng, l.size())]);
  } else if (out.op == "redock") {
    redock(d, c, 1 + pick(rng, n - 1), rng);
  } else {
    GenomeModule& x = c.modules[pick(rng, n)];
    x.locomotion = static_cast<Locomotion>((static_cast<int>(x.locomotion) + 1 + pick(rng, 2)) % 3);
  }
  return out;
}

Drawn validMutation(const ConfigurationGenome& parent, const ValidityRule& rule, search::Rng& rng, int tries,
                    const std::vector<const ConfigurationGenome*>& known) {
  Drawn out;
  for (int t = 0; t < tries; ++t) {
    Mutation m = mutate(parent, rule, rng);
    // A redock to the same faces, or a body already in hand: nothing new to evaluate.
    if (m.genome == parent ||
        std::any_of(known.begin(), known.end(), [&](const ConfigurationGenome* k) { return *k == m.genome; }))
      continue;
    if (!whyInvalid(rule, m.genome).empty()) {
      ++out.rejected;
      continue;
    }
    out.genome = std::move(m.genome);
    out.op = m.op;
    return out;
  }
  return out;
}

Drawn validRandomGenome(const ValidityRule& rule, search::Rng& rng, int tries) {
  const ModuleDescription& d = *rule.module;
  // The growth checks the tree's geometry alone: every joint locomotive, so
  // that any controller fits the partial tree.
  ValidityRule geometry = rule;
  geometry.min_modules = 1;
  const auto withAllJoints = [](ConfigurationGenome g) {
    for (GenomeModule& x : g.modules) x.locomotion = Locomotion::both;
    return g;
  };
  Drawn out;
  out.op = "random";
  for (int t = 0; t < tries; ++t) {
    const int target = rule.min_modules + pick(rng, static_cast<std::size_t>(rule.max_modules - rule.min_modules + 1));
    ConfigurationGenome g;
    g.modules.push_back({-1, "", "", 0, randomLocomotion(rng)});
    for (int grow = 0; static_cast<int>(g.modules.size()) < target && grow < tries; ++grow) {
      ConfigurationGenome bigger = g;
      if (!addModule(d, bigger, rng)) break;
      if (whyInvalid(geometry, withAllJoints(bigger)).empty()) g = std::move(bigger);
    }
    if (!whyInvalid(rule, g).empty()) {
      ++out.rejected;
      continue;
    }
    out.genome = std::move(g);
    return out;
  }
  return out;
}

}  // namespace ubot
