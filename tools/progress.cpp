#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

namespace tools {
namespace {

constexpr double kTerminalPeriod = 0.2;  // s between redraws of the bar
constexpr double kPlainPeriod = 10.0;    // s between plain lines

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

std::string formatDuration(double s) {
  char text[32];
  const long t = std::lround(s);
  if (t < 60)
    std::snprintf(text, sizeof text, "%ld s", t);
  else if (t < 3600)
    std::snprintf(text, sizeof text, "%ld min %02ld s", t / 60, t % 60);
  else
    std::snprintf(text, sizeof text, "%ld h %02ld min", t / 3600, (t % 3600) / 60);
  return text;
}

Progress::Progress(std::size_t total, std::size_t done, std::vector<double> best, std::string label)
    : terminal_(::isatty(STDERR_FILENO) == 1),
      total_(total),
      done_at_start_(done),
      done_(done),
      best_(std::move(best)),
      label_(std::move(label)),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

std::string Progress::line(bool bar) const {
  double fraction = total_ == 0 ? 1.0 : static_cast<double>(done_) / static_cast<double>(total_);
  double best = -std::numeric_limits<double>::infinity();
  for (double b : best_) best = std::max(best, b);
  const double elapsed = seconds(std::chrono::steady_clock::now() - start_);
  const std::size_t new_done = done_ - done_at_start_;
  std::string eta = "--";
  if (!weight_.empty()) {
    // Cost-weighted: a generation of worm-16 is not one of worm-4.
    if (weight_done_ > 0) eta = formatDuration(elapsed / weight_done_ * (weight_left_ - weight_done_));
  } else if (new_done > 0) {
    eta = formatDuration(elapsed / static_cast<double>(new_done) * static_cast<double>(total_ - done_));
  }
  char text[256];
  char best_text[32];
  if (std::isfinite(best))
    std::snprintf(best_text, sizeof best_text, "%.4f m", best);
  else
    std::snprintf(best_text, sizeof best_text, "--");
  std::snprintf(text, sizeof text, "%zu/%zu generations (%3.0f%%), best distance %s, elapsed %s, ETA %s", done_,
                total_, 100.0 * fraction, best_text, formatDuration(elapsed).c_str(), eta.c_str());
  std::string out = bar ? "[" : label_ + ": ";
  if (bar) {
    constexpr int kWidth = 24;
    const int filled = static_cast<int>(std::floor(fraction * kWidth));
    out.append(static_cast<std::size_t>(filled), '#');
    out.append(static_cast<std::size_t>(kWidth - filled), '.');
    out += "] ";
  }
  return out + text + (note_.empty() ? "" : ", " + note_);
}

void Progress::weigh(std::vector<double> per_run, double left) {
  std::lock_guard<std::mutex> lock(mutex_);
  weight_ = std::move(per_run);
  weight_left_ = left;
  weight_done_ = 0;
}

void Progress::note(std::string text) {
  std::lock_guard<std::mutex> lock(mutex_);
  note_ = std::move(text);
}

void Progress::generationDone(std::size_t run, double best_objective) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  best_[run] = best_objective;
  if (!weight_.empty()) weight_done_ += weight_[run];
  if (silent_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = seconds(now - last_print_);
  if (terminal_) {
    if (since < kTerminalPeriod && done_ != total_) return;
    std::cerr << "\r\033[K" << line(true) << std::flush;
  } else {
    if (since < kPlainPeriod) return;
    std::cerr << line(false) << "\n" << std::flush;
  }
  last_print_ = now;
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (silent_) return;
  if (terminal_)
    std::cerr << "\r\033[K" << line(true) << "\n";
  else
    std::cerr << line(false) << "\n";
}

}  // namespace tools
