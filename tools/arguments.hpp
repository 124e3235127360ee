#pragma once
// Parsing of command-line values that CLI11 does not check for us.
#include <string>
#include <vector>

namespace tools {

// "a,b,c" -> numbers; throws ubot::InputError naming the bad item.
std::vector<double> parseNumberList(const std::string& text, const std::string& option);

// Writes `content` to path atomically: a temporary file (path + ".tmp"),
// fsync, rename, fsync of the directory.
// Throws ubot::InputError when the file cannot be written.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace tools
