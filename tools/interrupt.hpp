#pragma once
// Ctrl-C (SIGINT) and SIGTERM ask a long command to stop at its next safe
// point instead of killing it; a second signal kills as usual (the handler
// resets itself), which is still safe because every file is written atomically.
namespace tools {

class InterruptGuard {
 public:
  InterruptGuard();   // installs the handlers
  ~InterruptGuard();  // restores the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  static bool requested();
  static int signal();  // the signal received, 0 if none
};

}  // namespace tools
