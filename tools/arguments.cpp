#include "arguments.hpp"

#include <charconv>
#include <cmath>

#include "ubot/module_description.hpp"

namespace tools {

std::vector<double> parseNumberList(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    double x = 0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), x);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(x))
      throw ubot::InputError(option + ": '" + item + "' is not a number (expected numbers separated by commas)");
    out.push_back(x);
    start = end + 1;
  }
  return out;
}

double episodeSeconds(const std::optional<double>& given, double module_default) {
  return ubot::checkedEpisodeSeconds(given, module_default, "--seconds");
}

}  // namespace tools
