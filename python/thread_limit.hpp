#pragma once
// A call's thread limit: its parallel loops run in a oneTBB arena of that many
// threads, so concurrent calls with different limits do not disturb each other
// (tbb::global_control would change every caller's). The bits do not depend
// on it (docs/api.md, "Guarantees").
#include <pybind11/pybind11.h>
#include <tbb/task_arena.h>

#include <optional>
#include <string>
#include <utility>

namespace ubot_python {

// ValueError unless none (oneTBB's default) or at least 1.
inline void checkThreads(const std::optional<int>& threads) {
  if (threads && *threads < 1)
    throw pybind11::value_error("threads " + std::to_string(*threads) + ": allowed >= 1, or None");
}

template <class F>
auto withThreads(const std::optional<int>& threads, F&& f) {
  if (!threads) return std::forward<F>(f)();
  tbb::task_arena arena(*threads);
  return arena.execute(std::forward<F>(f));
}

// f() with the GIL released, on at most `threads` threads (checked first:
// ValueError unless none or at least 1). f must not touch Python objects.
template <class F>
auto withoutGil(const std::optional<int>& threads, F&& f) {
  checkThreads(threads);
  pybind11::gil_scoped_release release;
  return withThreads(threads, std::forward<F>(f));
}

}  // namespace ubot_python
