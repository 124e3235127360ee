#pragma once
// A call's thread limit: its parallel loops run in a oneTBB arena of that many
// threads, so concurrent calls with different limits do not disturb each other
// (tbb::global_control would change every caller's). The bits do not depend
// on it (docs/api.md, "Guarantees").
#include <tbb/task_arena.h>

#include <optional>
#include <utility>

namespace ubot_python {

template <class F>
auto withThreads(const std::optional<int>& threads, F&& f) {
  if (!threads) return std::forward<F>(f)();
  tbb::task_arena arena(*threads);
  return arena.execute(std::forward<F>(f));
}

}  // namespace ubot_python
