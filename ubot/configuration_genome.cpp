#include "configuration_genome.hpp"

#include <sstream>

#include "search/input_error.hpp"

namespace ubot {

bool operator==(const GenomeModule& a, const GenomeModule& b) {
  return a.parent == b.parent && a.parent_face == b.parent_face && a.face == b.face && a.turn_deg == b.turn_deg &&
         a.locomotion == b.locomotion;
}

bool ConfigurationGenome::operator==(const ConfigurationGenome& o) const { return modules == o.modules; }

Configuration toConfiguration(const ConfigurationGenome& g, ControllerType controller, const std::string& name) {
  Configuration c;
  c.name = name;
  for (std::size_t m = 0; m < g.modules.size(); ++m) {
    const GenomeModule& x = g.modules[m];
    c.modules.push_back({x.locomotion != Locomotion::none, x.locomotion == Locomotion::both});
    if (m > 0) c.connections.push_back({x.parent, static_cast<int>(m), x.parent_face, x.face, x.turn_deg});
    if (x.locomotion != Locomotion::none) c.gene_modules.push_back(static_cast<int>(m));
    c.wave_index.push_back(static_cast<int>(m));
  }
  c.controller = controller;
  return c;
}

int locomotiveJoints(const ConfigurationGenome& g) {
  int n = 0;
  for (const GenomeModule& m : g.modules) n += static_cast<int>(m.locomotion);
  return n;
}

std::string genomeCode(const ConfigurationGenome& g) {
  std::string code;
  for (std::size_t m = 0; m < g.modules.size(); ++m) {
    const GenomeModule& x = g.modules[m];
    const std::string loco = std::to_string(static_cast<int>(x.locomotion));
    if (m == 0) {
      code = loco;
      continue;
    }
    code += " " + std::to_string(x.parent) + ":" + x.parent_face + ">" + x.face + "@" + std::to_string(x.turn_deg) +
            "/" + loco;
  }
  return code;
}

ConfigurationGenome genomeFromCode(const std::string& code, const std::string& where) {
  const auto bad = [&](const std::string& what) -> ConfigurationGenome {
    throw InputError(where + ": configuration code '" + code + "': " + what);
  };
  const auto locomotion = [&](const std::string& s) {
    if (s != "0" && s != "1" && s != "2") bad("locomotion '" + s + "'; allowed 0, 1, 2");
    return static_cast<Locomotion>(s[0] - '0');
  };
  ConfigurationGenome g;
  std::istringstream in(code);
  std::string word;
  if (!(in >> word)) return bad("empty");
  g.modules.push_back({-1, "", "", 0, locomotion(word)});
  while (in >> word) {
    const std::size_t colon = word.find(':'), arrow = word.find('>'), at = word.find('@'), slash = word.find('/');
    if (colon == std::string::npos || arrow == std::string::npos || at == std::string::npos ||
        slash == std::string::npos || !(colon < arrow && arrow < at && at < slash))
      return bad("module '" + word + "'; expected parent:FACE>FACE@TURN/LOCOMOTION");
    GenomeModule x;
    try {
      x.parent = std::stoi(word.substr(0, colon));
      x.turn_deg = std::stoi(word.substr(at + 1, slash - at - 1));
    } catch (const std::exception&) {
      return bad("module '" + word + "': parent and turn must be integers");
    }
    if (x.parent < 0 || x.parent >= static_cast<int>(g.modules.size()))
      return bad("module '" + word + "': the parent must be an earlier module");
    x.parent_face = word.substr(colon + 1, arrow - colon - 1);
    x.face = word.substr(arrow + 1, at - arrow - 1);
    x.locomotion = locomotion(word.substr(slash + 1));
    g.modules.push_back(x);
  }
  return g;
}

}  // namespace ubot
