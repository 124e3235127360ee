// libFuzzer harness: the module-file parser with its range checks, then a
// worm-2 built from what it accepted (the checks must leave nothing the
// builder trips on). Only InputError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "search/input_error.hpp"
#include "ubot/configuration.hpp"
#include "ubot/module_description.hpp"
#include "ubot/robot.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const ubot::ModuleDescription d =
        ubot::parseModuleDescription(std::string(reinterpret_cast<const char*>(data), size), "module.json");
    (void)ubot::buildRobot(d, ubot::wormConfiguration(d, 2));
  } catch (const ubot::InputError&) {
  }
  return 0;
}
