// Ctrl-C during `tracer render`: the first SIGINT stops the render at its next tile with a message and
// nothing under the output's final name; a second SIGINT exits at once with status 130.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace tt {
namespace {

namespace fs = std::filesystem;

// Bit SIGINT - 1 of one of the hexadecimal signal masks in /proc/PID/status ("SigCgt:", "SigPnd:", ...).
bool sigint_bit(pid_t pid, const std::string& field) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(field, 0) == 0) return (std::stoull(line.substr(field.size()), nullptr, 16) >> (SIGINT - 1)) & 1u;
  return false;
}

// Whether process `pid` has a handler for SIGINT.
bool catches_sigint(pid_t pid) { return sigint_bit(pid, "SigCgt:"); }

// Whether a SIGINT is still waiting to be delivered to `pid` (to a thread or to the process).
bool sigint_pending(pid_t pid) { return sigint_bit(pid, "SigPnd:") || sigint_bit(pid, "ShdPnd:"); }

// Starts a render long enough (640x360 at `spp` on one thread: minutes) that it is surely still running
// when the signals arrive, sends `signals` SIGINTs, each once the one before has been delivered (two
// pending SIGINTs would merge into one), and returns the exit status, or minus the signal number when the
// signal killed it (so the handler's _exit(130) differs from the default action's death by SIGINT).
// stderr goes to `err_path`.
int render_and_interrupt(const std::string& out, const std::string& err_path, int signals, double* seconds_after,
                         int spp = 256) {
  const std::string scene = test::source_dir() + "/scenes/default.json";
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    const std::string spp_text = std::to_string(spp);
    execl(test::tracer_exe().c_str(), "tracer", "render", scene.c_str(), "--res", "640x360", "--spp", spp_text.c_str(),
          "--threads", "1", "-o", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the process catches SIGINT (its handler is installed before rendering starts), as the
  // kernel reports in /proc/PID/status, instead of guessing a start-up time: under a sanitizer on a
  // loaded machine start-up alone can take seconds. Then 0.5 s more so the render is under way.
  for (int i = 0; i < 600 && !catches_sigint(pid); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto sent = std::chrono::steady_clock::now();
  for (int i = 0; i < signals; ++i) {
    kill(pid, SIGINT);
    for (int k = 0; k < 100000 && sigint_pending(pid); ++k) std::this_thread::yield();
  }
  int status = 0;
  waitpid(pid, &status, 0);
  *seconds_after = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

TEST(InterruptCli, FirstSigintStopsTheRenderAndWritesNothing) {
  const std::string out = test::scratch_dir() + "/interrupted.exr", err = test::scratch_dir() + "/interrupted.err";
  fs::remove(out);
  double after = 0.0;
  EXPECT_EQ(render_and_interrupt(out, err, 1, &after), 1);
  const std::string text = test::file_text(err);
  EXPECT_NE(text.find("interrupted (SIGINT): image not written"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out));
  // One 16x16 tile at 256 spp is well under a second; 20 s only guards against "ran to completion".
  EXPECT_LT(after, 20.0);
  for (const auto& e : fs::directory_iterator(test::scratch_dir()))
    EXPECT_EQ(e.path().filename().string().find("interrupted.exr"), std::string::npos) << "left " << e.path();
}

TEST(InterruptCli, SecondSigintExitsAtOnce) {
  const std::string out = test::scratch_dir() + "/interrupted2.exr", err = test::scratch_dir() + "/interrupted2.err";
  fs::remove(out);
  double after = 0.0;
  // The first SIGINT only stops the render at its next tile: at 4096 spp a 16x16 tile of this scene
  // takes about a second in Release (more under a sanitizer), so the second SIGINT, sent as soon as the
  // first is delivered, arrives while the render still runs, even when this process is slow to be
  // scheduled on a loaded machine.
  EXPECT_EQ(render_and_interrupt(out, err, 2, &after, 4096), 130) << test::file_text(err);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace tt
