#include "ubot/reproduction_grid.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "search/file_io.hpp"
#include "ubot/json_reader.hpp"
#include "ubot/module_description.hpp"

namespace ubot {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::pair<ClaimTest, std::string>> kTests{
    {ClaimTest::better, "better"},
    {ClaimTest::no_advantage, "no_advantage"},
    {ClaimTest::no_difference, "no_difference"},
    {ClaimTest::sooner, "sooner"},
    {ClaimTest::reach, "reach"},
    {ClaimTest::more_diverse, "more_diverse"},
    {ClaimTest::more_pattern_runs, "more_pattern_runs"},
    {ClaimTest::rolling, "rolling"},
};

// A path in the grid, relative to the grid file's folder; "" stays "".
std::string fromGrid(const std::string& path, const std::string& grid_file) {
  if (path.empty()) return path;
  const fs::path p(path);
  return (p.is_absolute() ? p : fs::path(grid_file).parent_path() / p).lexically_normal().string();
}

std::string nameOf(const JsonReader& r) {
  const std::string name = r.text();
  const bool ok = !name.empty() && name.size() <= 80 &&
                  std::all_of(name.begin(), name.end(), [](char c) {
                    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
                  }) &&
                  name[0] != '.';
  if (!ok) r.fail("'" + name + "': a name is 1 to 80 letters, digits, '-', '_' or '.', not starting with '.'");
  return name;
}

long count(const JsonReader& r, long lo, long hi) { return r.integer(static_cast<int>(lo), static_cast<int>(hi)); }

struct Defaults {
  long particles = 20, runs = 30, generations = 500;
  std::string module;  // absolute, or "" for the reference module
  double seconds = -1;
};

void readScale(const JsonReader& r, Defaults& d, const std::string& grid_file) {
  if (r.has("particles")) d.particles = count(r.at("particles"), 1, static_cast<long>(search::kMaxParticles));
  if (r.has("runs")) d.runs = count(r.at("runs"), 1, static_cast<long>(search::kMaxRuns));
  if (r.has("generations")) d.generations = count(r.at("generations"), 1, 1000000);
  if (r.has("module")) d.module = fromGrid(r.at("module").text(), grid_file);
  if (r.has("seconds")) d.seconds = r.at("seconds").isNull() ? -1 : r.at("seconds").within(0, 3600, "s");
}

ClaimTest testFrom(const JsonReader& r) {
  const std::string name = r.text();
  for (const auto& [test, text] : kTests)
    if (text == name) return test;
  std::string allowed;
  for (const auto& [test, text] : kTests) allowed += (allowed.empty() ? "" : ", ") + text;
  r.fail("unknown test '" + name + "'; allowed: " + allowed);
}

// Sets the dotted field of a module document to value; the field must exist.
void setField(json& doc, const std::string& dotted, const json& value, const JsonReader& where) {
  json* node = &doc;
  std::size_t from = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', from);
    const std::string key = dotted.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!node->is_object() || !node->contains(key))
      where.fail("no field '" + dotted + "' in the base module file");
    node = &(*node)[key];
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  if (node->is_object() || node->is_array()) where.fail("'" + dotted + "' is not a number or a string");
  *node = value;
}

}  // namespace

std::string claimTestName(ClaimTest t) {
  for (const auto& [test, text] : kTests)
    if (test == t) return text;
  return "?";
}

std::uint64_t experimentSeed(std::uint64_t grid_seed, const std::string& name) {
  return grid_seed + search::fnv1a64(name);  // unsigned: wraps mod 2^64
}

ReproductionGrid selectExperiments(ReproductionGrid grid, const std::vector<std::string>& patterns) {
  if (patterns.empty()) return grid;
  std::set<std::string> kept;
  for (const std::string& p : patterns) {
    bool matched = false;
    for (const GridExperiment& e : grid.experiments)
      if (::fnmatch(p.c_str(), e.name.c_str(), 0) == 0) kept.insert(e.name), matched = true;
    if (!matched) throw InputError("--only '" + p + "': matches no experiment of " + grid.file);
  }
  std::erase_if(grid.experiments, [&](const GridExperiment& e) { return !kept.count(e.name); });
  std::vector<GridClaim> claims;
  for (GridClaim& c : grid.claims) {
    std::vector<std::string> needs = c.experiments;
    for (const std::string* x : {&c.a, &c.b, &c.baseline})
      if (!x->empty()) needs.push_back(*x);
    if (std::all_of(needs.begin(), needs.end(), [&](const std::string& n) { return kept.count(n) > 0; }))
      claims.push_back(std::move(c));
    else
      grid.claims_left_out.push_back(c.id);
  }
  grid.claims = std::move(claims);
  return grid;
}

const GridExperiment& gridExperiment(const ReproductionGrid& g, const std::string& name) {
  for (const GridExperiment& e : g.experiments)
    if (e.name == name) return e;
  throw InputError(g.file + ": no experiment named '" + name + "'");
}

std::string moduleVariantText(const ModuleVariant& v, const std::string& grid_file) {
  const std::string base = v.base.empty() ? dataDirectory() + "/ubot-module.json" : v.base;
  json doc = parseCommentedJson(search::readWholeFile(base, "module variant " + v.name), base);
  const JsonReader where(grid_file, v.set, "modules." + v.name + ".set");
  for (auto it = v.set.begin(); it != v.set.end(); ++it)
    setField(doc, it.key(), it.value(), where.at(it.key()));
  doc["about"] = "Module variant '" + v.name + "' of " + base + ", written by ubot reproduce from " + grid_file;
  const std::string text = doc.dump(2) + "\n";
  try {
    (void)parseModuleDescription(text, "variant " + v.name);
  } catch (const InputError& e) {
    throw InputError(grid_file + ": modules." + v.name + ": " + e.what());
  }
  return text;
}

ReproductionGrid readGrid(const std::string& path, const GridScale& scale) {
  ReproductionGrid g;
  g.file = fs::absolute(path).lexically_normal().string();
  const json doc = parseCommentedJson(search::readWholeFile(g.file, "grid"), g.file);
  const JsonReader root(g.file, doc);
  root.onlyKeys({"about", "format", "version", "title", "paper", "threshold", "top", "defaults", "modules",
                 "experiments", "claims", "random_fraction"});
  if (root.at("format").text() != kGridFormat) root.at("format").fail("expected \"" + std::string(kGridFormat) + "\"");
  (void)root.at("version").integer(kGridVersion, kGridVersion);
  if (root.has("title")) g.title = root.at("title").text();
  if (root.has("paper")) {
    const JsonReader p = root.at("paper");
    p.onlyKeys({"runs", "generations"});
    g.paper.runs = static_cast<std::size_t>(count(p.at("runs"), 1, 100000));
    g.paper.generations = static_cast<std::size_t>(count(p.at("generations"), 1, 1000000));
  }
  if (root.has("threshold")) g.threshold = root.at("threshold").within(0, 1000, "m");
  if (root.has("top")) g.top = root.at("top").integer(2, 1000);

  Defaults defaults;
  if (root.has("defaults")) {
    const JsonReader d = root.at("defaults");
    d.onlyKeys({"particles", "runs", "generations", "seed", "module", "seconds"});
    readScale(d, defaults, g.file);
    if (d.has("seed")) {
      if (!d.at("seed").raw().is_number_unsigned()) d.at("seed").fail("expected an integer >= 0");
      g.seed = d.at("seed").raw().get<std::uint64_t>();
    }
  }

  std::set<std::string> variants;
  if (root.has("modules")) {
    const JsonReader m = root.at("modules");
    for (const std::string& name : m.keys()) {
      const JsonReader v = m.at(name);
      v.onlyKeys({"about", "base", "set"});
      ModuleVariant mv;
      mv.name = name;
      (void)nameOf(JsonReader(g.file, json(name), "modules." + name));
      mv.base = v.has("base") ? fromGrid(v.at("base").text(), g.file) : defaults.module;
      if (!v.at("set").raw().is_object()) v.at("set").fail("expected an object of dotted fields");
      mv.set = v.at("set").raw();
      (void)moduleVariantText(mv, g.file);  // every field named exists and the result is a valid module
      variants.insert(name);
      g.modules.push_back(std::move(mv));
    }
  }

  std::set<std::string> names;
  const JsonReader list = root.at("experiments");
  const std::size_t n = list.arraySize(1, 10000, "experiments");
  for (std::size_t i = 0; i < n; ++i) {
    const JsonReader x = list[i];
    x.onlyKeys({"name", "robot", "controller", "algorithm", "behaviour", "particles", "runs", "generations",
                "module", "module_variant", "seconds"});
    GridExperiment e;
    e.name = nameOf(x.at("name"));
    if (!names.insert(e.name).second) x.at("name").fail("'" + e.name + "' is used twice");
    Defaults d = defaults;
    readScale(x, d, g.file);
    EvolveOptions& o = e.options;
    o.robot = x.at("robot").text();
    if (x.has("controller")) o.controller = x.at("controller").text();
    o.algorithm = x.at("algorithm").text();
    if (x.has("behaviour")) o.behaviour = x.at("behaviour").integer(1, 4);
    o.particles = scale.particles > 0 ? scale.particles : d.particles;
    o.runs = scale.runs > 0 ? scale.runs : d.runs;
    o.generations = scale.generations > 0 ? scale.generations : d.generations;
    o.seconds = d.seconds;
    o.seed = experimentSeed(g.seed, e.name);
    if (x.has("module_variant")) {
      if (x.has("module")) x.at("module").fail("give either module or module_variant");
      e.module_variant = x.at("module_variant").text();
      if (!variants.count(e.module_variant))
        x.at("module_variant").fail("no module variant '" + e.module_variant + "' in 'modules'");
    } else {
      o.module_file = d.module;
      // Checked now, as `ubot evolve` would: robot, controller, algorithm, ranges.
      try {
        (void)resolveExperiment(o);
      } catch (const InputError& err) {
        throw InputError(g.file + ": experiments[" + std::to_string(i) + "] '" + e.name + "': " + err.what());
      }
    }
    g.experiments.push_back(std::move(e));
  }

  const auto experimentName = [&](const JsonReader& r) {
    const std::string name = r.text();
    if (!names.count(name)) r.fail("no experiment named '" + name + "'");
    return name;
  };
  std::set<std::string> ids;
  if (root.has("claims")) {
    const JsonReader claims = root.at("claims");
    const std::size_t m = claims.arraySize(0, 10000, "claims");
    for (std::size_t i = 0; i < m; ++i) {
      const JsonReader c = claims[i];
      c.onlyKeys({"id", "source", "statement", "paper", "test", "a", "b", "experiments", "alpha", "paper_mean",
                  "more_than", "more_than_patterns", "baseline"});
      GridClaim claim;
      claim.id = nameOf(c.at("id"));
      if (!ids.insert(claim.id).second) c.at("id").fail("'" + claim.id + "' is used twice");
      claim.source = c.at("source").text();
      claim.statement = c.at("statement").text();
      claim.paper = c.at("paper").text();
      claim.test = testFrom(c.at("test"));
      if (claim.test == ClaimTest::rolling) {
        const JsonReader e = c.at("experiments");
        for (std::size_t k = 0; k < e.arraySize(1, 1000, "experiment names"); ++k)
          claim.experiments.push_back(experimentName(e[k]));
      } else {
        claim.a = experimentName(c.at("a"));
        if (claim.test != ClaimTest::reach) claim.b = experimentName(c.at("b"));
      }
      if (claim.test == ClaimTest::better) {
        const double alpha = c.at("alpha").number();
        if (!(alpha > 0 && alpha < 1)) c.at("alpha").fail("expected 0 < alpha < 1");
        claim.alpha = alpha;
      }
      if (claim.test == ClaimTest::reach) {
        claim.paper_mean = c.at("paper_mean").positive();
        if (c.has("more_than")) {
          if (!c.at("more_than").raw().is_boolean()) c.at("more_than").fail("expected true or false");
          claim.more_than = c.at("more_than").raw().get<bool>();
        }
      }
      if (claim.test == ClaimTest::more_pattern_runs && c.has("more_than_patterns"))
        claim.more_than_patterns = c.at("more_than_patterns").integer(0, 7);
      if (c.has("baseline")) claim.baseline = experimentName(c.at("baseline"));
      g.claims.push_back(std::move(claim));
    }
  }

  if (root.has("random_fraction")) {
    const JsonReader list = root.at("random_fraction");
    for (std::size_t i = 0; i < list.arraySize(0, 1000, "entries"); ++i) {
      const JsonReader r = list[i];
      r.onlyKeys({"robot", "controller", "module_variant", "samples"});
      RandomFraction f;
      f.robot = r.at("robot").text();
      f.controller = r.has("controller") ? r.at("controller").text() : "";
      if (r.has("module_variant")) {
        f.module_variant = r.at("module_variant").text();
        if (!variants.count(f.module_variant))
          r.at("module_variant").fail("no module variant '" + f.module_variant + "' in 'modules'");
      }
      if (r.has("samples")) f.samples = static_cast<std::size_t>(count(r.at("samples"), 1, 1000000));
      g.random_fraction.push_back(std::move(f));
    }
  }
  return g;
}

}  // namespace ubot
