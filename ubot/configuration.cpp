#include "configuration.hpp"

#include <fstream>
#include <sstream>

#include "controller.hpp"
#include "json_reader.hpp"

namespace ubot {
namespace {

using nlohmann::json;

const std::vector<std::string> kControllerNames = {"independent", "wave", "two-joint-wave"};

std::vector<std::string> faceNames(const ModuleDescription& d) {
  std::vector<std::string> names;
  for (const auto& [name, face] : d.faces) names.push_back(name);
  return names;
}

ConfigModule readModule(const ModuleDescription& d, const JsonReader& m) {
  m.onlyKeys({"locomotive", "note"});
  const JsonReader loco = m.at("locomotive");
  const std::string allowed = "allowed: [], [\"" + d.joint_order[0] + "\"], [\"" + d.joint_order[0] + "\", \"" +
                              d.joint_order[1] + "\"]";
  if (!loco.raw().is_array()) loco.fail("expected a list of joint names; " + allowed);
  ConfigModule cm;
  for (std::size_t k = 0; k < loco.raw().size(); ++k) {
    const std::string j = loco[k].oneOf(d.joint_order, "joint");
    bool& flag = j == d.joint_order[0] ? cm.loco00 : cm.loco10;
    if (flag) loco[k].fail("joint " + j + " is listed twice; " + allowed);
    flag = true;
  }
  // The spec: where one joint of a module is locomotive, it is J00.
  if (cm.loco10 && !cm.loco00)
    loco.fail(d.joint_order[1] + " alone: where one joint of a module is locomotive it is " + d.joint_order[0] +
              "; " + allowed);
  return cm;
}

int moduleNumber(const JsonReader& r, int modules) {
  const std::string allowed = "allowed: 0 .. " + std::to_string(modules - 1) + " (the " + std::to_string(modules) +
                              " entries of 'modules')";
  if (!r.raw().is_number_integer()) r.fail("expected a module number; " + allowed);
  const long long m = r.raw().get<long long>();
  if (m < 0 || m >= modules) r.fail("module " + std::to_string(m) + " does not exist; " + allowed);
  return static_cast<int>(m);
}

Connection readConnection(const ModuleDescription& d, const JsonReader& c, int modules) {
  c.onlyKeys({"a", "a_face", "b", "b_face", "turn_deg", "note"});
  Connection k;
  const std::vector<std::string> faces = faceNames(d);
  k.a = moduleNumber(c.at("a"), modules);
  k.a_face = c.at("a_face").oneOf(faces, "face");
  k.b = moduleNumber(c.at("b"), modules);
  k.b_face = c.at("b_face").oneOf(faces, "face");
  if (k.a == k.b) c.at("b").fail("module " + std::to_string(k.b) + " cannot dock to itself; b must differ from a");
  if (c.has("turn_deg")) {
    const JsonReader t = c.at("turn_deg");
    if (!t.raw().is_number_integer() || (t.raw().get<long long>() % 90) != 0 || t.raw().get<long long>() < 0 ||
        t.raw().get<long long>() > 270)
      t.fail("expected one of 0, 90, 180, 270 (degrees about a_face's normal)");
    k.turn_deg = t.raw().get<int>();
  }
  return k;
}

void readController(const JsonReader& r, Configuration& c) {
  r.onlyKeys({"type", "gene_modules", "wave_index", "note"});
  const JsonReader type = r.at("type");
  if (type.raw().is_string() && type.raw().get<std::string>().rfind("expr:", 0) == 0) {
    try {
      c.controller = parseController(type.raw().get<std::string>());
    } catch (const InputError& e) {
      type.fail(e.what());
    }
  } else {
    c.controller = parseController(type.oneOf(kControllerNames, "controller"));
  }
  const int n = static_cast<int>(c.modules.size());
  if (r.has("gene_modules")) {
    const JsonReader g = r.at("gene_modules");
    const std::size_t count = g.arraySize(1, n, "module numbers");
    c.gene_modules.clear();
    for (std::size_t k = 0; k < count; ++k) {
      const int m = moduleNumber(g[k], n);
      for (std::size_t e = 0; e < k; ++e)
        if (c.gene_modules[e] == m)
          g[k].fail("module " + std::to_string(m) + " is listed twice (also gene_modules[" + std::to_string(e) +
                    "]); each module gets its own genes once");
      if (!c.modules[m].loco00)
        g[k].fail("module " + std::to_string(m) +
                  " has no locomotive joint, so eq. 4 genes would drive nothing; list only modules with a locomotive "
                  "J00");
      c.gene_modules.push_back(m);
    }
    for (int m = 0; m < n; ++m) {
      bool listed = false;
      for (int x : c.gene_modules) listed = listed || x == m;
      if (c.modules[m].loco00 && !listed)
        g.fail("module " + std::to_string(m) +
               " has a locomotive J00 but no genes; add it to gene_modules or make it non-locomotive");
    }
  }
  if (r.has("wave_index")) {
    const JsonReader w = r.at("wave_index");
    w.arraySize(n, n, "integers (one per module, i in eqs. 5 and 10)");
    for (int m = 0; m < n; ++m) c.wave_index[m] = w[m].integer(0, kMaxModules - 1);
  }
}

// Genes and phases by default: eq. 4 genes for every locomotive module in
// order, i = the module's number.
void setControllerDefaults(Configuration& c) {
  c.gene_modules.clear();
  c.wave_index.clear();
  for (int m = 0; m < static_cast<int>(c.modules.size()); ++m) {
    if (c.modules[m].loco00) c.gene_modules.push_back(m);
    c.wave_index.push_back(m);
  }
}

}  // namespace

Configuration parseConfiguration(const ModuleDescription& d, const std::string& text, const std::string& file) {
  const json doc = parseCommentedJson(text, file);
  const JsonReader root(file, doc);
  root.onlyKeys({"about", "name", "modules", "connections", "controller"});
  Configuration c;
  c.file = file;
  if (root.has("name")) {
    c.name = root.at("name").text();
    if (c.name.empty() || c.name.find_first_of(" \t\n/\\\"<>&") != std::string::npos)
      root.at("name").fail("expected a non-empty name without spaces, slashes, quotes or <>&");
  } else {
    const std::size_t slash = file.find_last_of('/');
    c.name = file.substr(slash == std::string::npos ? 0 : slash + 1);
    if (c.name.size() > 5 && c.name.substr(c.name.size() - 5) == ".json") c.name.resize(c.name.size() - 5);
  }
  const JsonReader mods = root.at("modules");
  const std::size_t n = mods.arraySize(1, kMaxModules, "modules");
  for (std::size_t k = 0; k < n; ++k) c.modules.push_back(readModule(d, mods[k]));
  setControllerDefaults(c);

  const JsonReader conns = root.at("connections");
  const std::size_t nc = conns.arraySize(0, 2 * kMaxModules, "connections");
  for (std::size_t k = 0; k < nc; ++k) c.connections.push_back(readConnection(d, conns[k], static_cast<int>(n)));

  readController(root.at("controller"), c);
  checkConfiguration(d, c);
  return c;
}

Configuration loadConfiguration(const ModuleDescription& d, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the configuration file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseConfiguration(d, text.str(), path);
}

Configuration wormConfiguration(const ModuleDescription& d, int n) {
  if (n < 1 || n > 32) throw InputError("worm-" + std::to_string(n) + ": allowed worm-1 .. worm-32");
  for (const char* face : {"P00.end", "P10.end"})
    if (!d.faces.count(face)) throw InputError(d.file + ": field 'module.faces': worm-N needs the face " + face);
  Configuration c;
  c.name = "worm-" + std::to_string(n);
  c.modules.assign(n, ConfigModule{true, true});
  for (int i = 1; i < n; ++i) c.connections.push_back({i - 1, i, "P10.end", "P00.end", 0});
  c.controller = ControllerType::Wave;
  setControllerDefaults(c);
  checkConfiguration(d, c);
  return c;
}

}  // namespace ubot
