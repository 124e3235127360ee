#pragma once
// Whole-file reads and crash-safe writes, for experiment directories and
// reports. A failed read, or a path with no directory to write into, throws
// ubot::InputError; any other failed write (full disk, read-only directory)
// WriteError; both name the file.
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>

#include "search/input_error.hpp"

namespace ubot::search {

// The environment failed a write; not the user's input (exit 1, not 2).
struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Writes `content` to path atomically: a temporary file (path + ".tmp"),
// fsync, rename, fsync of the directory. After a crash the path holds either
// the old file or the new one, complete.
void writeFileAtomically(const std::string& path, const std::string& content);

// writeFileAtomically unless the file already holds exactly `content`, so
// that, e.g., resuming a finished experiment writes nothing (and works on a
// read-only medium).
void writeFileIfChanged(const std::string& path, const std::string& content);

// Appends `content` to an existing file and fsyncs it. A crash may leave
// part of `content` at the end; readers of such a file take whole lines only.
void appendToFile(const std::string& path, const std::string& content);

// The file's bytes; `what` (an option or a command) heads the error message.
std::string readWholeFile(const std::string& path, const std::string& what);

// The file parsed as JSON; InputError naming the file when it is not JSON.
nlohmann::json readJsonFile(const std::string& path, const std::string& what);

// FNV-1a 64 of the bytes; as 16 hex digits it identifies an input file's
// content in an experiment's record.
std::uint64_t fnv1a64(const std::string& bytes);
std::string fnv1a64Hex(const std::string& bytes);

}  // namespace ubot::search
