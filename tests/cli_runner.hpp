#pragma once
// Runs the built `ubot` binary for the command-line tests.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace cli {

struct Result {
  int code;         // exit code, -1 if it did not exit normally
  std::string out;  // stdout and stderr
};

// Runs a shell command line, stderr merged into stdout.
inline Result runCommand(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// `env` ("NAME=value ..."), if given, is set for this one command.
inline Result run(const std::string& args, const std::string& env = "") {
  return runCommand((env.empty() ? "" : "env " + env + " ") + std::string(UBOT_BINARY_DIR) + "/tools/ubot " + args);
}

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace cli
