#include "configuration_json.hpp"

#include <nlohmann/json.hpp>

#include "controller.hpp"

namespace ubot {

std::string configurationJson(const ModuleDescription& d, const Configuration& c, const std::string& about) {
  using nlohmann::ordered_json;
  ordered_json doc;
  if (!about.empty()) doc["about"] = about;
  doc["name"] = c.name;
  ordered_json modules = ordered_json::array();
  for (const ConfigModule& m : c.modules) {
    ordered_json loco = ordered_json::array();
    if (m.loco00) loco.push_back(d.joint_order[0]);
    if (m.loco10) loco.push_back(d.joint_order[1]);
    modules.push_back({{"locomotive", loco}});
  }
  doc["modules"] = modules;
  ordered_json connections = ordered_json::array();
  for (const Connection& k : c.connections)
    connections.push_back({{"a", k.a}, {"a_face", k.a_face}, {"b", k.b}, {"b_face", k.b_face}, {"turn_deg", k.turn_deg}});
  doc["connections"] = connections;
  ordered_json controller{{"type", controllerName(c.controller)}};
  // The reader refuses an empty list: a configuration without a locomotive
  // J00 is refused anyway (no controller moves it).
  if (!c.gene_modules.empty()) controller["gene_modules"] = c.gene_modules;
  controller["wave_index"] = c.wave_index;
  doc["controller"] = controller;
  return doc.dump(2) + "\n";
}

bool sameConfiguration(const Configuration& a, const Configuration& b) {
  if (a.modules.size() != b.modules.size() || a.connections.size() != b.connections.size()) return false;
  for (std::size_t m = 0; m < a.modules.size(); ++m)
    if (a.modules[m].loco00 != b.modules[m].loco00 || a.modules[m].loco10 != b.modules[m].loco10) return false;
  for (std::size_t k = 0; k < a.connections.size(); ++k) {
    const Connection &x = a.connections[k], &y = b.connections[k];
    if (x.a != y.a || x.b != y.b || x.a_face != y.a_face || x.b_face != y.b_face || x.turn_deg != y.turn_deg)
      return false;
  }
  return controllerName(a.controller) == controllerName(b.controller) && a.gene_modules == b.gene_modules &&
         a.wave_index == b.wave_index;
}

}  // namespace ubot
