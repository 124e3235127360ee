// Preloaded into a real `ubot` (LD_PRELOAD) to inject the faults of a full or
// read-only disk into the files under one directory, without root or a mount.
//   UBOT_FAULT_DIR       absolute directory the faults apply to
//   UBOT_FAULT_SPACE     bytes that may still be written there (then ENOSPC,
//                        after a short write, as a full disk does)
//   UBOT_FAULT_READONLY  "1": opening a file there to write fails with EROFS
//   UBOT_FAULT_WRITTEN   file that receives, at exit, the bytes written there
#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <bitset>
#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>

namespace {

struct Faults {
  std::string dir;
  long long space = -1;  // < 0: unlimited
  bool readonly = false;
  std::string written_file;
  long long written = 0;
  std::bitset<65536> watched;  // fds open for writing under dir
  std::mutex mutex;

  Faults() {
    if (const char* d = std::getenv("UBOT_FAULT_DIR")) dir = d;
    if (const char* s = std::getenv("UBOT_FAULT_SPACE")) space = std::atoll(s);
    if (const char* r = std::getenv("UBOT_FAULT_READONLY")) readonly = std::strcmp(r, "1") == 0;
    if (const char* w = std::getenv("UBOT_FAULT_WRITTEN")) written_file = w;
  }
  ~Faults() {
    if (written_file.empty()) return;
    if (std::FILE* f = std::fopen(written_file.c_str(), "w")) {
      std::fprintf(f, "%lld\n", written);
      std::fclose(f);
    }
  }
  bool under(const char* path) const {
    if (dir.empty() || path == nullptr) return false;
    std::string p = path;
    if (p.empty() || p[0] != '/') {
      char cwd[4096];
      if (::getcwd(cwd, sizeof cwd) == nullptr) return false;
      p = std::string(cwd) + "/" + p;
    }
    return p.compare(0, dir.size(), dir) == 0 && (p.size() == dir.size() || p[dir.size()] == '/');
  }
};

Faults& faults() {
  static Faults f;
  return f;
}

template <class F>
F next(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

bool writes(int flags) { return (flags & (O_WRONLY | O_RDWR | O_CREAT | O_TRUNC | O_APPEND)) != 0; }

// Common part of open/openat: refuse (read-only) or watch the new fd.
int opened(int fd, const char* path, int flags) {
  Faults& f = faults();
  if (fd >= 0 && writes(flags) && f.under(path) && fd < 65536) {
    std::lock_guard<std::mutex> lock(f.mutex);
    f.watched.set(static_cast<std::size_t>(fd));
  }
  return fd;
}

bool refused(const char* path, int flags) {
  Faults& f = faults();
  if (f.readonly && writes(flags) && f.under(path)) {
    errno = EROFS;
    return true;
  }
  return false;
}

}  // namespace

extern "C" {

// open and open64: the same, through the real function of that name.
#define UBOT_FAULTY_OPEN(name)                                          \
  int name(const char* path, int flags, ...) {                          \
    mode_t mode = 0;                                                    \
    if (flags & O_CREAT) {                                              \
      va_list ap;                                                       \
      va_start(ap, flags);                                              \
      mode = static_cast<mode_t>(va_arg(ap, int));                      \
      va_end(ap);                                                       \
    }                                                                   \
    if (refused(path, flags)) return -1;                                \
    static const auto real = next<int (*)(const char*, int, ...)>(#name); \
    return opened(real(path, flags, mode), path, flags);                \
  }
UBOT_FAULTY_OPEN(open)
UBOT_FAULTY_OPEN(open64)
#undef UBOT_FAULTY_OPEN

int mkdir(const char* path, mode_t mode) {
  if (refused(path, O_CREAT)) return -1;
  static const auto real = next<int (*)(const char*, mode_t)>("mkdir");
  return real(path, mode);
}

int close(int fd) {
  Faults& f = faults();
  if (fd >= 0 && fd < 65536) {
    std::lock_guard<std::mutex> lock(f.mutex);
    f.watched.reset(static_cast<std::size_t>(fd));
  }
  static const auto real = next<int (*)(int)>("close");
  return real(fd);
}

ssize_t write(int fd, const void* data, size_t count) {
  static const auto real = next<ssize_t (*)(int, const void*, size_t)>("write");
  Faults& f = faults();
  if (fd < 0 || fd >= 65536) return real(fd, data, count);
  std::unique_lock<std::mutex> lock(f.mutex);
  if (!f.watched.test(static_cast<std::size_t>(fd))) {
    lock.unlock();
    return real(fd, data, count);
  }
  if (f.space >= 0 && static_cast<long long>(count) > f.space) {
    if (f.space == 0) {
      errno = ENOSPC;
      return -1;
    }
    count = static_cast<size_t>(f.space);
  }
  const ssize_t n = real(fd, data, count);
  if (n > 0) {
    f.written += n;
    if (f.space >= 0) f.space -= n;
  }
  return n;
}

}  // extern "C"
