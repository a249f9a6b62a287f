// `tracer compare TEST REF [--heatmap OUT.png] [--crop x,y,w,h] [--json]`: how far a rendered image is from
// a reference. The metrics and their conventions are in tracer/output/image_metrics.h and docs/compare.md.
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "texture/core/error.h"
#include "cli/commands.h"
#include "cli/heatmap.h"
#include "tracer/output/image_metrics.h"
#include "tracer/output/image_output.h"

namespace tt {
namespace {

struct CompareArgs {
  std::string test, ref, heatmap, crop;
  bool json = false;
};

PixelRect parse_crop(const std::string& text) {
  PixelRect r;
  std::istringstream in(text);
  char c1 = 0, c2 = 0, c3 = 0;
  std::string rest;
  if (!(in >> r.x >> c1 >> r.y >> c2 >> r.w >> c3 >> r.h) || c1 != ',' || c2 != ',' || c3 != ',' || (in >> rest))
    throw Error("--crop '" + text + "': expected x,y,w,h (four integers, pixels from the top-left corner)");
  return r;
}

const char* channel_name(int c) { return c == 0 ? "R" : c == 1 ? "G" : "B"; }

nlohmann::json optional_number(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

nlohmann::json to_json(const CompareArgs& a, const ImageComparison& c, const std::optional<PixelRect>& crop) {
  nlohmann::json j = {{"test", a.test},
                      {"reference", a.ref},
                      {"width", c.width},
                      {"height", c.height},
                      {"crop", crop ? nlohmann::json{{"x", crop->x}, {"y", crop->y}, {"w", crop->w}, {"h", crop->h}}
                                    : nlohmann::json()},
                      {"mse", c.mse},
                      {"rmse", c.rmse},
                      {"psnr_db", optional_number(c.psnr_db)},
                      {"psnr_peak", kPsnrPeak},
                      {"ssim", optional_number(c.ssim)},
                      {"rel_mse", c.rel_mse},
                      {"rel_mse_epsilon", kRelMseEpsilon},
                      {"max_abs_error",
                       {{"value", c.max_error.value},
                        {"x", c.max_error.x},
                        {"y", c.max_error.y},
                        {"channel", channel_name(c.max_error.channel)}}},
                      {"heatmap", a.heatmap.empty() ? nlohmann::json() : nlohmann::json(a.heatmap)}};
  return j;
}

void print_text(const CompareArgs& a, const ImageComparison& c, const std::optional<PixelRect>& crop) {
  std::printf("test       %s\n", a.test.c_str());
  std::printf("reference  %s\n", a.ref.c_str());
  if (crop)
    std::printf("region     %d x %d at (%d, %d)\n", crop->w, crop->h, crop->x, crop->y);
  else
    std::printf("region     %d x %d (whole image)\n", c.width, c.height);
  std::printf("RMSE       %.6g\n", c.rmse);
  if (c.psnr_db)
    std::printf("PSNR       %.4f dB (peak 1)\n", *c.psnr_db);
  else
    std::printf("PSNR       inf dB (identical colour)\n");
  if (c.ssim)
    std::printf("SSIM       %.6f\n", *c.ssim);
  else
    std::printf("SSIM       n/a (region smaller than the 11 x 11 window)\n");
  std::printf("relMSE     %.6g (epsilon %g)\n", c.rel_mse, kRelMseEpsilon);
  std::printf("max error  %.6g at (%d, %d) channel %s\n", c.max_error.value, c.max_error.x, c.max_error.y,
              channel_name(c.max_error.channel));
  if (!a.heatmap.empty()) std::printf("heatmap    %s\n", a.heatmap.c_str());
}

void run_compare(const CompareArgs& a) {
  if (!a.heatmap.empty()) check_output_path(a.heatmap);
  const std::optional<PixelRect> crop = a.crop.empty() ? std::nullopt : std::optional(parse_crop(a.crop));
  OutputImage test = read_image(a.test), ref = read_image(a.ref);
  check_comparable(test, ref, a.test, a.ref);
  if (crop) {
    test = crop_image(test, *crop);
    ref = crop_image(ref, *crop);
  }
  ImageComparison c = compare_images(test, ref);
  if (crop) {  // report the worst pixel where the user finds it: in the whole image
    c.max_error.x += crop->x;
    c.max_error.y += crop->y;
  }
  if (!a.heatmap.empty())
    write_image(a.heatmap, render_heatmap(abs_error_map(test, ref), test.width, test.height, c.max_error.value));
  if (a.json)
    std::cout << to_json(a, c, crop).dump(2) << "\n";
  else
    print_text(a, c, crop);
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare", "measure how far an image is from a reference (RMSE, PSNR, SSIM, ...)");
  cmd->add_option("TEST", args->test, "image to judge (EXR or PNG)")->required();
  cmd->add_option("REF", args->ref, "reference image (EXR or PNG)")->required();
  cmd->add_option("--heatmap", args->heatmap, "write a false-colour map of the per-pixel error (.png or .exr)");
  cmd->add_option("--crop", args->crop, "compare only the rectangle x,y,w,h (pixels from the top-left)");
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->callback([args] { run_compare(*args); });
}

}  // namespace tt
