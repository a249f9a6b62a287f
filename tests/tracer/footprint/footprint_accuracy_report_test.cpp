// The footprint-accuracy table of docs/footprints.md: every case x every method, printed as Markdown.
//
//   tracer_tests --gtest_filter='FootprintAccuracyReport.*'
//
// With TT_FOOTPRINT_CSV=<file> it also writes the rows as CSV (bench/footprint_plot.py plots the tilted
// planes' level errors from it). The test itself checks that every row is a statistic worth printing.
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/tracer/footprint/footprint_cases.h"

namespace tt {
namespace {

TEST(FootprintAccuracyReport, EveryCaseMeasuresEnoughPixelsAndPrintsItsRow) {
  const char* csv_path = std::getenv("TT_FOOTPRINT_CSV");
  std::ofstream csv;
  if (csv_path) {
    csv.open(csv_path);
    ASSERT_TRUE(csv) << csv_path;
    csv << "case,method,pixels,rejected,j_median,j_p99,ellipse_median,ellipse_p99,level_median,level_p99,"
           "level_signed_median,minor_median,minor_p99\n";
  }
  std::printf(
      "\n| case | pixels (rejected) | method | J err median | J err p99 | ellipse err median | ellipse err p99 "
      "| level err median | level err p99 | minor level err median | minor level err p99 |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const test::FootprintCase& c : test::all_footprint_cases()) {
    const test::CaseResult r = test::measure_case(c);
    // A row needs a sample: at least 1/8 of the 32 x 32 image on the case's surface, and no more than 5%
    // of it without a converged truth (else the statistic describes the truth's failures, not the method).
    EXPECT_GE(r.pixels, test::kCaseResolution * test::kCaseResolution / 8) << c.name;
    EXPECT_LE(r.rejected, r.pixels / 20) << c.name;
    for (int i = 0; i < kFootprintMethods; ++i) {
      const test::ErrorStats& s = r.method[size_t(i)];
      const std::string method = footprint_method_name(kAllFootprintMethods[size_t(i)]);
      std::printf("| %s | %d (%d) | %s | %.2e | %.2e | %.2e | %.2e | %.3f | %.3f | %.3f | %.3f |\n", c.name.c_str(),
                  r.pixels, r.rejected, method.c_str(), s.j_median, s.j_p99, s.ellipse_median, s.ellipse_p99,
                  s.level_median, s.level_p99, s.minor_median, s.minor_p99);
      if (csv_path)
        csv << c.name << ',' << method << ',' << r.pixels << ',' << r.rejected << ',' << s.j_median << ',' << s.j_p99
            << ',' << s.ellipse_median << ',' << s.ellipse_p99 << ',' << s.level_median << ',' << s.level_p99 << ','
            << s.level_signed_median << ',' << s.minor_median << ',' << s.minor_p99 << '\n';
    }
  }
}

}  // namespace
}  // namespace tt
