#pragma once
// Paths and helpers shared by the test suites.
#include <string>

namespace tt::test {

std::string tracer_exe();                        // the built `tracer`
std::string source_dir();                        // the project's top folder
std::string scratch_dir();                       // a per-suite folder under the build tree, created on first use
std::string file_text(const std::string& path);  // a file's whole contents ("" when it cannot be read)

// Runs a shell command, capturing stdout; stderr goes to `err` when given. Returns the exit status.
int run(const std::string& command, std::string* out, std::string* err = nullptr, const std::string& stdin_text = "");

}  // namespace tt::test
