#pragma once
// Parsing of command-line values that CLI11 does not check for us.
#include <optional>
#include <string>
#include <vector>

namespace tools {

// --seconds: the episode length given, or the module file's; InputError
// naming the value given unless 0 < seconds <= 3600 (NaN included).
double episodeSeconds(const std::optional<double>& given, double module_default);

// "a,b,c" -> numbers; throws ubot::InputError naming the bad item.
std::vector<double> parseNumberList(const std::string& text, const std::string& option);

}  // namespace tools
