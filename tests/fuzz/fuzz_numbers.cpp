// libFuzzer harness: the number parsing of the options (--genes and other
// lists, --seconds) and of the search's hex floats. Only InputError and
// std::invalid_argument may come out, and what is accepted must be finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

#include "../../tools/arguments.hpp"
#include "search/hexfloat.hpp"
#include "search/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    for (double x : tools::parseNumberList(text, "--genes"))
      if (!std::isfinite(x)) std::abort();
  } catch (const ubot::InputError&) {
  }
  try {
    const double x = ubot::search::fromHexString(text, "fuzz");
    if (ubot::search::fromHexString(ubot::search::toHexString(x), "round trip") != x && !std::isnan(x)) std::abort();
  } catch (const std::invalid_argument&) {
  }
  try {
    if (size >= sizeof(double)) {
      double given;
      std::memcpy(&given, data, sizeof given);
      const double s = tools::episodeSeconds(given, 10.0);
      if (!(s > 0 && s <= 3600)) std::abort();
    }
  } catch (const ubot::InputError&) {
  }
  return 0;
}
