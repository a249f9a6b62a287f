#include "tests/support/test_paths.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace tt::test {

std::string tracer_exe() { return TT_TRACER_EXE; }
std::string source_dir() { return TT_SOURCE_DIR; }

std::string scratch_dir() {
  static const std::string dir = [] {
    auto d = std::filesystem::path(TT_BINARY_DIR) / "test-scratch" / std::to_string(getpid());
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir;
}

std::string file_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

int run(const std::string& command, std::string* out, std::string* err, const std::string& stdin_text) {
  static int counter = 0;
  const std::string base = scratch_dir() + "/run" + std::to_string(++counter);
  { std::ofstream(base + ".in") << stdin_text; }
  const std::string full = command + " < " + base + ".in > " + base + ".out 2> " + base + ".err";
  int status = std::system(full.c_str());
  if (out) *out = file_text(base + ".out");
  if (err) *err = file_text(base + ".err");
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace tt::test
