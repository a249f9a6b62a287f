#pragma once
// A one-line progress bar for long jobs (rendering, table builds), safe to advance from many threads.
//
// It draws only when its stream is a terminal, so logs, pipes and CI output stay clean, and redraws at
// most ten times a second however often it is advanced; finish() draws the final state and ends the
// line. The line reads:  "<label> [#########.........]  45%  4500/10000  1.2 s, 1.5 s left".
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace tt {

class Progress {
 public:
  // Draws on stderr when stderr is a terminal (isatty), otherwise stays silent.
  Progress(std::string label, int64_t total);
  // Draws on `out` when `draw` is true (tests, or a caller that knows better).
  Progress(std::string label, int64_t total, std::FILE* out, bool draw);
  ~Progress();  // finishes the line if finish() was not called
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(int64_t n = 1);  // thread-safe; cheap when no redraw is due (two atomic operations)
  void finish();                // thread-safe and idempotent

  int64_t done() const { return done_.load(std::memory_order_relaxed); }
  int64_t total() const { return total_; }
  bool drawing() const { return draw_; }

  static constexpr std::chrono::milliseconds kRedrawInterval{100};

 private:
  void draw(int64_t done, bool final);
  int64_t now_ns() const;

  std::string label_;
  int64_t total_;
  std::FILE* out_;
  bool draw_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<int64_t> done_{0};
  std::atomic<int64_t> next_draw_ns_{0};  // time (since start_) before which no redraw happens
  std::atomic<bool> busy_{false};         // one thread draws at a time
  std::atomic<bool> finished_{false};
};

}  // namespace tt
