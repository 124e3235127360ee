#pragma once
// The UBot module, servo, world and engine settings, read from the module
// description file (ubot/data/ubot-module.json; format in docs/module-file.md).
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/model.hpp"
#include "search/input_error.hpp"

namespace ubot {

struct BodySpec {
  double mass = 0;
  engine::Vec3 centre = engine::Vec3::Zero();        // in the module frame M
  engine::Vec3 inertia_box = engine::Vec3::Zero();   // full size of the solid box giving its inertia
  bool collides = false;
  engine::Vec3 collision_box = engine::Vec3::Zero(); // full size, centred on `centre`
};

struct JointSpec {
  std::string parent, child;
  engine::Vec3 axis = engine::Vec3::UnitZ(), through = engine::Vec3::Zero();
  double q_min = 0, q_max = 0;  // rad
};

struct FaceSpec {
  std::string body;
  engine::Vec3 centre, normal, up;  // in M; `up` is the zero of a connection's turn
};

struct ModuleDescription {
  std::string file;  // where it was read from
  double length = 0;
  std::vector<std::string> body_order;  // P00, axis, P10 (file order is not kept by JSON)
  std::map<std::string, BodySpec> bodies;
  std::vector<std::string> joint_order;  // J00, J10
  std::map<std::string, JointSpec> joints;
  std::map<std::string, FaceSpec> faces;
  std::vector<std::pair<std::string, std::string>> exclude;  // body pairs of one module
  bool self_collision = true;  // false: no box-box contacts at all (a study of what they decide)
  engine::ServoParams servo;
  engine::Options options;  // gravity, ground, friction, dt, contact and limit settings
  double episode_seconds = 10.0;
  double sample_period = 1.0;
  double rest_height = 0.04;  // module frame height in the zero pose
};

// The time step and episode length a module file or option may ask for: the
// engine is tested stable up to dt = 0.01 s.
inline constexpr double kMaxTimeStep = 0.01;         // s
inline constexpr double kMaxEpisodeSeconds = 3600;  // s

// The episode length asked for (none: the module file's), checked to be in
// (0, kMaxEpisodeSeconds]; the InputError names it as `name` ("--seconds").
double checkedEpisodeSeconds(const std::optional<double>& given, double module_default, const std::string& name);

// Reads and checks the file; throws InputError.
ModuleDescription loadModuleDescription(const std::string& path);
// The same from the file's text; `path` names it in errors.
ModuleDescription parseModuleDescription(const std::string& text, const std::string& path);

// The data directory: $UBOT_DATA_DIR, else the one compiled in.
std::string dataDirectory();
std::string defaultModuleFile();

}  // namespace ubot
