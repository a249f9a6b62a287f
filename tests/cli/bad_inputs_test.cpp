// The bad-input table (tests/bad_inputs/cases.json): every case runs `tracer` on one broken input and
// checks its exit status and that stderr says what is wrong. One test walks the whole table so ctest
// starts one process; each failure names its case.
//
// Table fields: name, args (after `tracer`; {in} is tests/bad_inputs, {out} a scratch folder), optional
// stdin, exit (the status: 0 for inputs that are accepted with a warning, 1 for errors), expect (fragments
// stderr must contain), optional forbid (fragments it must not contain), optional absent (a file under
// {out} that must not exist afterwards) and optional stdout / stdout_forbid (fragments stdout must / must not contain).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/test_paths.h"

namespace tt {
namespace {

namespace fs = std::filesystem;

std::string expand(std::string s, const std::string& in, const std::string& out) {
  for (auto [key, value] : {std::pair<std::string, std::string>{"{in}", in}, {"{out}", out}}) {
    for (size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
  }
  return s;
}

struct Result {
  int status = -1;
  std::string out, err;
};

// One case's run, with its own stdin/stdout/stderr files (named after the case) so cases run in parallel.
Result run_case(const std::string& args, const std::string& stdin_text, const std::string& base) {
  { std::ofstream(base + ".in") << stdin_text; }
  const std::string cmd = test::tracer_exe() + " " + args + " < " + base + ".in > " + base + ".out 2> " + base + ".err";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), test::file_text(base + ".out"),
          test::file_text(base + ".err")};
}

nlohmann::json read_table() {
  std::ifstream f(test::source_dir() + "/tests/bad_inputs/cases.json");
  return nlohmann::json::parse(f);
}

TEST(BadInputs, EveryCaseFailsCleanlyWithItsMessage) {
  const std::string in = test::source_dir() + "/tests/bad_inputs";
  const std::string out = test::scratch_dir() + "/bad_inputs";
  fs::create_directories(out);
  const nlohmann::json table = read_table();
  ASSERT_GE(table.size(), 40u) << "the table should cover at least 40 inputs";
  // Most of a case's time is the process starting up, not the work: four at a time.
  std::vector<std::future<Result>> results;
  for (const auto& c : table) {
    results.push_back(std::async(std::launch::async, run_case, expand(c.at("args"), in, out),
                                 c.value("stdin", std::string()), out + "/" + c.at("name").get<std::string>()));
    if (results.size() >= 4) results[results.size() - 4].wait();
  }
  std::set<std::string> names;
  for (size_t i = 0; i < table.size(); ++i) {
    const auto& c = table[i];
    const std::string name = c.at("name");
    SCOPED_TRACE("case " + name);
    EXPECT_TRUE(names.insert(name).second) << "duplicate case name";
    const Result r = results[i].get();
    const int status = r.status;
    const std::string& stdout_text = r.out;
    const std::string& stderr_text = r.err;
    EXPECT_EQ(status, c.at("exit").get<int>()) << stderr_text;
    // Never a crash, a sanitizer report or an exception that escaped as an internal error.
    EXPECT_EQ(stderr_text.find("internal error"), std::string::npos) << stderr_text;
    EXPECT_EQ(stderr_text.find("Sanitizer"), std::string::npos) << stderr_text;
    for (const auto& f : c.at("expect")) {
      EXPECT_NE(stderr_text.find(f.get<std::string>()), std::string::npos)
          << "missing '" << f << "' in: " << stderr_text;
    }
    for (const auto& f : c.value("forbid", nlohmann::json::array())) {
      EXPECT_EQ(stderr_text.find(f.get<std::string>()), std::string::npos)
          << "unexpected '" << f << "' in: " << stderr_text;
    }
    for (const auto& f : c.value("stdout", nlohmann::json::array())) {
      EXPECT_NE(stdout_text.find(f.get<std::string>()), std::string::npos)
          << "missing '" << f << "' in stdout: " << stdout_text;
    }
    for (const auto& f : c.value("stdout_forbid", nlohmann::json::array())) {
      EXPECT_EQ(stdout_text.find(f.get<std::string>()), std::string::npos)
          << "unexpected '" << f << "' in stdout: " << stdout_text;
    }
    if (c.contains("absent")) {
      EXPECT_FALSE(fs::exists(expand(c.at("absent"), in, out))) << "an output was written anyway";
    }
  }
}

}  // namespace
}  // namespace tt
