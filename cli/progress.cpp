#include "cli/progress.h"

#include <algorithm>

#include <unistd.h>

namespace tt {

namespace {
constexpr int kProgressBarWidth = 30;
}

Progress::Progress(std::string label, int64_t total)
    : Progress(std::move(label), total, stderr, isatty(fileno(stderr)) == 1) {}

Progress::Progress(std::string label, int64_t total, std::FILE* out, bool draw)
    : label_(std::move(label)),
      total_(std::max<int64_t>(total, 0)),
      out_(out),
      draw_(draw && out != nullptr),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

int64_t Progress::now_ns() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::advance(int64_t n) {
  const int64_t done = done_.fetch_add(n, std::memory_order_relaxed) + n;
  if (!draw_ || finished_.load(std::memory_order_relaxed)) return;
  int64_t due = next_draw_ns_.load(std::memory_order_relaxed);
  const int64_t now = now_ns();
  if (now < due) return;
  // Whoever moves the deadline forward draws; the others skip this round rather than wait.
  const int64_t next = now + std::chrono::duration_cast<std::chrono::nanoseconds>(kRedrawInterval).count();
  if (!next_draw_ns_.compare_exchange_strong(due, next, std::memory_order_relaxed)) return;
  if (busy_.exchange(true, std::memory_order_acquire)) return;
  if (!finished_.load(std::memory_order_relaxed)) draw(done, false);
  busy_.store(false, std::memory_order_release);
}

void Progress::finish() {
  if (finished_.exchange(true)) return;
  if (!draw_) return;
  while (busy_.exchange(true, std::memory_order_acquire)) {
  }  // a redraw in flight takes microseconds; the final line must come after it
  draw(done(), true);
  busy_.store(false, std::memory_order_release);
}

void Progress::draw(int64_t done, bool final) {
  const double fraction = total_ > 0 ? std::clamp(double(done) / double(total_), 0.0, 1.0) : 1.0;
  const int filled = int(fraction * kProgressBarWidth + 0.5);
  char bar[kProgressBarWidth + 1];
  for (int i = 0; i < kProgressBarWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kProgressBarWidth] = '\0';
  const double elapsed = double(now_ns()) * 1e-9;
  char eta[48] = "";
  if (!final && fraction > 0.0 && fraction < 1.0)
    std::snprintf(eta, sizeof eta, ", %.1f s left", elapsed * (1.0 - fraction) / fraction);
  // "\r" returns to the line's start; "\033[K" clears what a longer previous line left behind.
  std::fprintf(out_, "\r%s [%s] %3d%%  %lld/%lld  %.1f s%s\033[K%s", label_.c_str(), bar, int(fraction * 100.0),
               static_cast<long long>(done), static_cast<long long>(total_), elapsed, eta, final ? "\n" : "");
  std::fflush(out_);
}

}  // namespace tt
