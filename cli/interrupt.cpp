#include "cli/interrupt.h"

#include <atomic>
#include <csignal>
#include <string>

#include <unistd.h>

#include "texture/core/error.h"

namespace tt {
namespace {

std::atomic<int> g_interrupts{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler may only touch lock-free atomics");

extern "C" void on_sigint(int) {
  // Only async-signal-safe calls here: an atomic increment, write(2) and _exit(2).
  if (g_interrupts.fetch_add(1) == 0) {
    const char msg[] = "\ntracer: interrupted; stopping (Ctrl-C again to quit at once)\n";
    ssize_t ignored = write(STDERR_FILENO, msg, sizeof msg - 1);
    (void)ignored;
  } else {
    _exit(130);
  }
}

}  // namespace

void install_interrupt_handler() {
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
}

bool interrupt_requested() { return g_interrupts.load(std::memory_order_relaxed) > 0; }

void throw_if_interrupted(const char* what) {
  if (interrupt_requested()) throw Error(std::string("interrupted (SIGINT): ") + what + " not written");
}

}  // namespace tt
