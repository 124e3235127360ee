#pragma once
// A long call that Ctrl-C can stop: Python runs its signal handlers only on
// the main thread between bytecodes, never inside a C++ call, so the work runs
// on a thread of its own while the caller's thread checks for signals.
#include <atomic>
#include <functional>

namespace ubot_python {

// Runs work with the GIL released. On a pending signal (KeyboardInterrupt)
// sets `stop`, waits for work to return and raises the Python exception; an
// exception thrown by work is rethrown. Called from a thread other than the
// main one, it just runs work.
void runInterruptibly(const std::function<void(const std::atomic<bool>& stop)>& work);

}  // namespace ubot_python
