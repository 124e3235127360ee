// libFuzzer harness: the configuration-file parser and its geometric and
// topological checks, on the reference module. Only InputError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "search/input_error.hpp"
#include "ubot/configuration.hpp"
#include "ubot/module_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ubot::ModuleDescription module = ubot::loadModuleDescription(ubot::defaultModuleFile());
  try {
    (void)ubot::parseConfiguration(module, std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const ubot::InputError&) {
  }
  return 0;
}
