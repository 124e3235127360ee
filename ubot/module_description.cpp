#include "module_description.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <numbers>
#include <nlohmann/json.hpp>

#include "json_reader.hpp"

namespace ubot {
namespace {

using nlohmann::json;

using Reader = JsonReader;

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

std::string dataDirectory() {
  if (const char* env = std::getenv("UBOT_DATA_DIR"); env && *env) return env;
  return UBOT_DATA_DIR;
}

std::string defaultModuleFile() { return dataDirectory() + "/ubot-module.json"; }

ModuleDescription loadModuleDescription(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the module description file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parseModuleDescription(text, path);
}

ModuleDescription parseModuleDescription(const std::string& text, const std::string& path) {
  const json doc = parseCommentedJson(text, path);
  const Reader root(path, doc);
  ModuleDescription d;
  d.file = path;

  const Reader mod = root.at("module");
  d.length = mod.at("length").positive();
  d.body_order = {"P00", "axis", "P10"};
  const Reader bodies = mod.at("bodies");
  for (const std::string& name : bodies.keys())
    if (name != "P00" && name != "axis" && name != "P10")
      bodies.at(name).fail("unknown body; allowed: P00, axis, P10");
  for (const std::string& name : d.body_order) {
    const Reader b = bodies.at(name);
    BodySpec s;
    s.mass = b.at("mass").positive();
    s.centre = b.at("centre").vec3();
    s.inertia_box = b.at("inertia_box").vec3();
    if (!(s.inertia_box.minCoeff() > 0)) b.at("inertia_box").fail("expected 3 sizes > 0");
    const Reader cb = b.at("collision_box");
    s.collides = !cb.isNull();
    if (s.collides) {
      s.collision_box = cb.vec3();
      if (!(s.collision_box.minCoeff() > 0)) cb.fail("expected 3 sizes > 0, or null for no collision");
    }
    d.bodies[name] = s;
  }

  d.joint_order = {"J00", "J10"};
  const Reader joints = mod.at("joints");
  for (const std::string& name : joints.keys())
    if (name != "J00" && name != "J10") joints.at(name).fail("unknown joint; allowed: J00, J10");
  for (const std::string& name : d.joint_order) {
    const Reader jr = joints.at(name);
    JointSpec s;
    s.parent = jr.at("parent").text();
    s.child = jr.at("child").text();
    for (const std::string* b : {&s.parent, &s.child})
      if (!d.bodies.count(*b)) jr.fail("body '" + *b + "' is not one of P00, axis, P10");
    s.axis = jr.at("axis").unitVec3();
    s.through = jr.at("through").vec3();
    const Reader range = jr.at("range_deg");
    if (!range.raw().is_array() || range.raw().size() != 2) range.fail("expected [min, max] in degrees");
    s.q_min = Reader(path, range.raw()[0], range.path() + "[0]").number() * kDeg;
    s.q_max = Reader(path, range.raw()[1], range.path() + "[1]").number() * kDeg;
    if (!(s.q_min < s.q_max)) range.fail("expected min < max");
    d.joints[name] = s;
  }

  const Reader faces = mod.at("faces");
  for (const std::string& name : faces.keys()) {
    const Reader f = faces.at(name);
    FaceSpec s;
    s.body = f.at("body").text();
    if (!d.bodies.count(s.body)) f.at("body").fail("expected one of P00, axis, P10");
    s.centre = f.at("centre").vec3();
    s.normal = f.at("normal").unitVec3();
    s.up = f.at("up").unitVec3();
    if (std::abs(s.up.dot(s.normal)) > 1e-9) f.at("up").fail("must be perpendicular to the normal");
    d.faces[name] = s;
  }

  if (mod.has("self_collision_exclude")) {
    const Reader ex = mod.at("self_collision_exclude");
    if (!ex.raw().is_array()) ex.fail("expected a list of [body, body] pairs");
    for (std::size_t k = 0; k < ex.raw().size(); ++k) {
      const json& pr = ex.raw()[k];
      if (!pr.is_array() || pr.size() != 2 || !pr[0].is_string() || !pr[1].is_string() ||
          !d.bodies.count(pr[0].get<std::string>()) || !d.bodies.count(pr[1].get<std::string>()))
        ex.fail("entry " + std::to_string(k) + ": expected [body, body] with bodies P00, axis, P10");
      d.exclude.emplace_back(pr[0].get<std::string>(), pr[1].get<std::string>());
    }
  }

  const Reader servo = root.at("servo");
  d.servo.enabled = true;
  d.servo.kp = servo.at("kp").nonNegative();
  d.servo.kd = servo.at("kd").nonNegative();
  d.servo.stall_torque = servo.at("stall_torque").positive();
  d.servo.no_load_speed = servo.at("no_load_speed").raw().is_string() &&
                                  servo.at("no_load_speed").text() == "inf"
                              ? INFINITY
                              : servo.at("no_load_speed").positive();

  const Reader world = root.at("world");
  engine::Options& o = d.options;
  o.gravity = world.at("gravity").vec3();
  o.contact.ground_friction = world.at("ground_friction").nonNegative();
  o.contact.self_friction = world.at("self_friction").nonNegative();
  o.dt = world.at("dt").within(0, kMaxTimeStep, "s");
  d.episode_seconds = world.at("episode_seconds").within(0, kMaxEpisodeSeconds, "s");
  d.sample_period = world.at("sample_period").within(0, d.episode_seconds, "s (the episode's length)");
  d.rest_height = world.at("rest_height").number();
  if (world.has("self_collision")) d.self_collision = world.at("self_collision").flag();  // optional

  const Reader eng = root.at("engine");
  o.contact.stiffness = eng.at("ground_stiffness").positive();
  o.contact.damping = eng.at("ground_damping").nonNegative();
  o.contact.tangent_stiffness = eng.at("ground_tangent_stiffness").positive();
  o.contact.tangent_damping = eng.at("ground_tangent_damping").nonNegative();
  o.contact.self_time_constant = eng.at("self_time_constant").positive();
  o.contact.self_max_speed = eng.at("self_max_speed").positive();
  o.limit_stiffness = eng.at("limit_stiffness").positive();
  o.limit_damping = eng.at("limit_damping").nonNegative();
  o.max_speed = eng.at("max_speed").positive();
  // Optional: module files from before it have the default.
  if (eng.has("root_step"))
    o.com_follows_momentum = eng.at("root_step").oneOf({"com-follows-momentum", "plain"}, "root step") ==
                             "com-follows-momentum";
  if (eng.has("stick_speed")) o.contact.stick_speed = eng.at("stick_speed").positive();
  if (eng.has("slip_onset"))
    o.slip_onset_breaking_force =
        eng.at("slip_onset").oneOf({"breaking-force", "slip-velocity"}, "slip onset") == "breaking-force";
  if (eng.has("sliding_normal")) {
    const std::string normal = eng.at("sliding_normal").oneOf({"this-step", "last-step", "implicit"}, "sliding normal");
    o.sliding_friction_this_step = normal == "this-step";
    o.sliding_friction_implicit = normal == "implicit";
  }
  if (eng.has("landing"))
    o.landing_by_new_velocity =
        eng.at("landing").oneOf({"new-velocity", "start-of-step"}, "landing") == "new-velocity";
  return d;
}

double checkedEpisodeSeconds(const std::optional<double>& given, double module_default, const std::string& name) {
  const auto text = [](double x) {
    char t[32];
    std::snprintf(t, sizeof t, "%g", x);
    return std::string(t);
  };
  const double seconds = given.value_or(module_default);
  if (!(seconds > 0 && seconds <= kMaxEpisodeSeconds))
    throw InputError(name + " " + (given ? text(*given) : text(seconds) + " (the module file's)") +
                     ": allowed 0 < seconds <= " + text(kMaxEpisodeSeconds));
  return seconds;
}

}  // namespace ubot
