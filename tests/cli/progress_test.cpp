// The progress bar: silent off a terminal, correct counts from many threads, bounded redraw rate.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cli/progress.h"

namespace tt {
namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
  return s;
}

TEST(Progress, SilentWhenStderrIsNotATerminal) {
  // Capturing stderr points it at a file, which is exactly the "not a terminal" case of a log or CI run.
  testing::internal::CaptureStderr();
  {
    Progress p("render", 1000);
    EXPECT_FALSE(p.drawing());
    for (int i = 0; i < 1000; ++i) p.advance();
    EXPECT_EQ(p.done(), 1000);
    p.finish();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(Progress, DrawsCountPercentAndEndsTheLine) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p("tiles", 8, f, true);
    p.advance(2);  // the first advance always draws
    const std::string first = contents(f);
    EXPECT_NE(first.find("tiles ["), std::string::npos) << first;
    EXPECT_NE(first.find(" 25%"), std::string::npos) << first;
    EXPECT_NE(first.find("2/8"), std::string::npos) << first;
    EXPECT_EQ(first.find('\n'), std::string::npos);  // still on the same line
    std::fseek(f, 0, SEEK_END);
    p.advance(6);
    p.finish();
    p.finish();  // idempotent
  }              // and the destructor adds nothing after finish
  const std::string all = contents(f);
  EXPECT_NE(all.find("100%"), std::string::npos) << all;
  EXPECT_NE(all.find("8/8"), std::string::npos) << all;
  EXPECT_EQ(std::count(all.begin(), all.end(), '\n'), 1);
  EXPECT_EQ(all.back(), '\n');
  std::fclose(f);
}

TEST(Progress, ManyThreadsCountEveryStepAndRedrawAtMostTenTimesASecond) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  const int threads = 4, steps = 50000;
  const auto start = std::chrono::steady_clock::now();
  int64_t done = 0;
  {
    Progress p("work", int64_t(threads) * steps, f, true);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&] {
        for (int i = 0; i < steps; ++i) p.advance();
      });
    for (auto& th : pool) th.join();
    p.finish();
    done = p.done();
  }
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(done, int64_t(threads) * steps);
  const std::string all = contents(f);
  const auto redraws = std::count(all.begin(), all.end(), '\r');
  // One draw at the start of each 100 ms interval that saw an advance, plus the final one.
  EXPECT_GE(redraws, 2);
  EXPECT_LE(double(redraws), elapsed_s / 0.1 + 2.0) << "over " << elapsed_s << " s";
  EXPECT_NE(all.find("200000/200000"), std::string::npos);
  std::fclose(f);
}

TEST(Progress, ZeroTotalIsComplete) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  { Progress p("empty", 0, f, true); }
  EXPECT_NE(contents(f).find("100%"), std::string::npos);
  std::fclose(f);
}

}  // namespace
}  // namespace tt
