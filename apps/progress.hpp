// The heartbeat of a long run: a thread that every ~2 s writes one status line on stderr (what
// `line` returns for the seconds elapsed), so that a person or a log sees the run is alive. On a
// terminal the line is rewritten in place (\r) and erased at the end; otherwise each beat is a
// plain line of its own. The line reads ftk::Progress counters the work updates; the work never
// waits for the heartbeat, so its results do not depend on it.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include "ftk/progress.hpp"

namespace ftk::app {

/// Seconds as a person reads a duration: "42 s", "3 min 05 s", "1 h 02 min".
inline std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char text[32];
  if (s < 60)
    std::snprintf(text, sizeof text, "%ld s", s);
  else if (s < 3600)
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, s / 60 % 60);
  return text;
}

/// Writes `line(elapsed seconds)` on stderr every `period` from construction until destruction
/// (or stop()). Disabled (`enabled` false, e.g. --quiet): no thread, nothing written.
class Heartbeat {
 public:
  using Line = std::function<std::string(double)>;

  Heartbeat(bool enabled, Line line,
            std::chrono::steady_clock::duration period = std::chrono::seconds(2))
      : line_(std::move(line)),
        period_(period),
        terminal_(isatty(STDERR_FILENO) != 0),
        t0_(std::chrono::steady_clock::now()) {
    if (enabled) thread_ = std::thread([this] { beat(); });
  }
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;
  ~Heartbeat() { stop(); }

  /// Ends the heartbeat at once (a condition variable wakes the thread; no beat is waited for)
  /// and erases the terminal's status line, so that what follows starts on a clean line.
  void stop() {
    {
      std::lock_guard<std::mutex> guard(mutex_);
      stopped_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    if (terminal_ && wrote_) {
      std::fputs("\r\033[K", stderr);
      std::fflush(stderr);
      wrote_ = false;
    }
  }

 private:
  void beat() {
    std::unique_lock<std::mutex> guard(mutex_);
    auto next = t0_ + period_;
    while (!wake_.wait_until(guard, next, [this] { return stopped_; })) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
      const std::string text = line_(elapsed);
      if (terminal_)
        std::fprintf(stderr, "\r\033[K%s", text.c_str());
      else
        std::fprintf(stderr, "%s\n", text.c_str());
      std::fflush(stderr);
      wrote_ = true;
      next += period_;
    }
  }

  Line line_;
  std::chrono::steady_clock::duration period_;
  bool terminal_;
  std::chrono::steady_clock::time_point t0_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopped_ = false;
  bool wrote_ = false;  ///< written by the thread, read after it is joined
  std::thread thread_;
};

/// ", best 24.93 of 25.13 rad" from a Progress's best size, or "" before there is one.
inline std::string best_so_far(const Progress& progress, double optimal_size,
                               const char* objective = nullptr) {
  const double best = progress.best.load(std::memory_order_relaxed);
  if (std::isnan(best)) return "";
  char text[96];
  if (objective != nullptr)  // a region objective's figure, of at most 1
    std::snprintf(text, sizeof text, ", best %s %.3f of 1", objective, best);
  else
    std::snprintf(text, sizeof text, ", best %.2f of %.2f rad", best, optimal_size);
  return text;
}

/// ", about 3 min 05 s left" from the share of the work done so far, or "" when nothing or all
/// of it is done.
inline std::string time_left(double elapsed, long done, long total) {
  if (done <= 0 || total <= done) return "";
  return ", about " + format_duration(elapsed * static_cast<double>(total - done) / done) + " left";
}

/// ftk_design's beat: restarts done of total, evaluations, the best size so far of the optimum,
/// the time elapsed and an estimate of the time left: from the restarts done, or before the
/// first ends from the time limit (a restart ends at it, but for its final measure).
/// `objective`: the name of a region objective, whose figure the best is; nullptr: the size.
inline Heartbeat::Line design_beat(const char* tool, const Progress& progress, double optimal_size,
                                   double time_limit, int threads,
                                   const char* objective = nullptr) {
  return [=, &progress](double elapsed) {
    const long done = progress.done.load(), total = progress.total.load();
    std::string s = std::string(tool) + ": " + std::to_string(done) + " of " +
                    std::to_string(total) + " restarts done, " +
                    std::to_string(progress.evaluations.load()) + " evaluations" +
                    best_so_far(progress, optimal_size, objective) + ", " +
                    format_duration(elapsed) + " elapsed";
    if (done > 0 && total > done) {
      s += time_left(elapsed, done, total);
    } else if (done == 0 && time_limit > 0 && total > 0) {
      const long waves = (total + threads - 1) / std::max(1, threads);
      s += ", at most about " + format_duration(std::max(0.0, waves * time_limit - elapsed)) +
           " left";
    }
    return s;
  };
}

/// ftk_analyze's beat: for --find-max the starts done of total and the largest location's size
/// so far (its screening measure), else how long the measure has run.
inline Heartbeat::Line analyze_beat(const char* tool, const Progress& progress,
                                    double optimal_size) {
  return [=, &progress](double elapsed) {
    const long done = progress.done.load(), total = progress.total.load();
    if (total == 0)
      return std::string(tool) + ": measuring, " + format_duration(elapsed) + " elapsed";
    std::string s = std::string(tool) + ": --find-max: " + std::to_string(done) + " of " +
                    std::to_string(total) + " starts" + best_so_far(progress, optimal_size) + ", " +
                    format_duration(elapsed) + " elapsed";
    if (done > 0 && total > done)
      s += time_left(elapsed, done, total);
    else if (done == total)
      s += "; measuring the largest";
    return s;
  };
}

/// ftk_map's beat: locations measured of total, the largest size so far, the time elapsed and
/// an estimate of the time left.
inline Heartbeat::Line map_beat(const char* tool, const Progress& progress, double optimal_size) {
  return [=, &progress](double elapsed) {
    const long done = progress.done.load(), total = progress.total.load();
    return std::string(tool) + ": " + std::to_string(done) + " of " + std::to_string(total) +
           " locations" + best_so_far(progress, optimal_size) + ", " + format_duration(elapsed) +
           " elapsed" + time_left(elapsed, done, total);
  };
}

}  // namespace ftk::app
