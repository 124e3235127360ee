#pragma once
// Starts the built `ubot` binary as a child process that a test can signal
// (kill -9, Ctrl-C) and wait for; and compares directories file by file.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace cli {

// Runs `ubot args...` (split at spaces) with stdout and stderr to `log`.
inline pid_t spawn(const std::string& args, const std::string& log) {
  std::vector<std::string> words{std::string(UBOT_BINARY_DIR) + "/tools/ubot"};
  std::istringstream in(args);
  for (std::string w; in >> w;) words.push_back(w);
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* out = std::fopen(log.c_str(), "w");
    if (out != nullptr) {
      dup2(fileno(out), STDOUT_FILENO);
      dup2(fileno(out), STDERR_FILENO);
    }
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

struct Ended {
  bool exited;  // else killed by a signal
  int code;     // exit code, or the signal
};

inline Ended wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status)) return {true, WEXITSTATUS(status)};
  return {false, WIFSIGNALED(status) ? WTERMSIG(status) : -1};
}

inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every regular file of dir by name, with its bytes.
inline std::map<std::string, std::string> filesOf(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file()) files[e.path().filename().string()] = readFile(e.path());
  return files;
}

// An empty place for a test's files: the temporary directory's `name`, removed first.
inline std::filesystem::path freshTempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

// Every file under dir by relative path, with dir's own name (which
// experiment.json and the verdicts record) replaced by DIR, so that two
// studies in different places can be compared.
inline std::map<std::string, std::string> treeOf(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  const std::string name = dir.string();
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::string text = readFile(e.path());
    for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at))
      text.replace(at, name.size(), "DIR");
    files[std::filesystem::relative(e.path(), dir).string()] = text;
  }
  return files;
}

// Data lines of a CSV file (0 if it does not exist yet).
inline int csvRows(const std::string& path) {
  std::ifstream in(path);
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines > 0 ? lines - 1 : 0;
}

}  // namespace cli
