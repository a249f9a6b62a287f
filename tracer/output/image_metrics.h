#pragma once
// Image comparison metrics on the colour of two OutputImages: a test image against a reference.
//
// Every metric looks at the R, G and B channels only (other AOVs and alpha are ignored) and treats them
// as linear values:
//   MSE      mean over all pixels and the three channels of (t - r)^2; RMSE = sqrt(MSE).
//   PSNR     10 log10(peak^2 / MSE) dB with peak = 1 (the white of a linear image in [0, 1]). Identical
//            images have MSE 0 and infinite PSNR, reported as `std::nullopt`.
//   SSIM     Wang, Bovik, Sheikh, Simoncelli 2004 on luminance Y = 0.2126 R + 0.7152 G + 0.0722 B (linear
//            Rec. 709 weights), 11x11 Gaussian window with sigma 1.5 normalised to sum 1, K1 = 0.01,
//            K2 = 0.03, dynamic range L = 1, averaged over every window that lies wholly inside the image
//            (no padding, no downsampling). Needs at least 11x11 pixels, otherwise `std::nullopt`.
//   relMSE   mean over pixels and channels of (t - r)^2 / (r^2 + eps), eps = 0.01: squared error relative
//            to the reference's brightness, so dark regions count as much as bright ones.
//   max      the largest |t - r| over pixels and channels, with the first pixel (row by row from the top)
//            and channel where it occurs.
// Sums are accumulated in double.
#include <optional>
#include <string>
#include <vector>

#include "tracer/output/image_output.h"

namespace tt {

inline constexpr double kPsnrPeak = 1.0;
inline constexpr double kRelMseEpsilon = 1e-2;
inline constexpr int kSsimWindow = 11;
inline constexpr double kSsimSigma = 1.5;
inline constexpr double kSsimK1 = 0.01, kSsimK2 = 0.03, kSsimRange = 1.0;

struct MaxError {
  double value = 0.0;
  int x = 0, y = 0;
  int channel = 0;  // 0 = R, 1 = G, 2 = B
};

struct ImageComparison {
  int width = 0, height = 0;
  double mse = 0.0;
  double rmse = 0.0;
  std::optional<double> psnr_db;  // nullopt: identical colour (infinite PSNR)
  std::optional<double> ssim;     // nullopt: image smaller than the SSIM window
  double rel_mse = 0.0;
  MaxError max_error;
};

// A rectangle of pixels, x and y from the top-left corner.
struct PixelRect {
  int x = 0, y = 0, w = 0, h = 0;
};

// Throws tt::Error (naming `test_name` and `ref_name`) unless both images have the same size, the same set
// of channel names, and R, G and B.
void check_comparable(const OutputImage& test, const OutputImage& ref, const std::string& test_name,
                      const std::string& ref_name);

// The pixels of `rect`, every channel. Throws tt::Error when the rectangle is empty or leaves the image.
OutputImage crop_image(const OutputImage& img, const PixelRect& rect);

// The single metrics; `test` and `ref` must be comparable (see check_comparable).
double mse_rgb(const OutputImage& test, const OutputImage& ref);
std::optional<double> psnr_from_mse(double mse, double peak = kPsnrPeak);
double rel_mse_rgb(const OutputImage& test, const OutputImage& ref, double epsilon = kRelMseEpsilon);
MaxError max_abs_error_rgb(const OutputImage& test, const OutputImage& ref);
std::optional<double> ssim_luminance(const OutputImage& test, const OutputImage& ref);

// Luminance of every pixel, row by row: 0.2126 R + 0.7152 G + 0.0722 B.
std::vector<double> luminance(const OutputImage& img);

// The normalised 1-D Gaussian of the SSIM window (the 2-D window is its outer product with itself).
std::vector<double> ssim_gaussian_1d();

// Per-pixel max over R, G, B of |t - r|, row by row: the map the heatmap draws.
std::vector<float> abs_error_map(const OutputImage& test, const OutputImage& ref);

// All of the above at once (checks comparability first).
ImageComparison compare_images(const OutputImage& test, const OutputImage& ref);

}  // namespace tt
