// `oblique_view OUT_DIR`: every filter of the catalogue on the same oblique view of a checkered plane
// (bench/oblique_plane.h: each pixel's uv and J computed analytically, no renderer), written as
// OUT_DIR/oblique_<filter>.png (sRGB, 256 x 160), and the error table of every filter against `reference`
// printed as Markdown on standard output. The pictures and the table of docs/filters.md come from
//     build/bench/oblique_view docs/img
// Two footprint sets:
//   plane   the view's pixels whose footprint is at most 64 texels wide (the reference integrates with
//           128 x 128 samples, so >= 2 samples per texel across), on the 256^2 checker;
//   random  2000 footprints, width 0.5 .. 32 texels (log-uniform), anisotropy 1 .. 16, any angle, random
//           uv, on 256^2 white noise (uniform [0, 1) per channel), repeat wrap.
// Errors are over R, G, B in linear light: RMSE and the largest absolute error.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <tbb/parallel_for.h>

#include "bench/oblique_plane.h"
#include "texture/core/color_space.h"
#include "texture/filters/filter_registry.h"
#include "texture/core/lod.h"

namespace tt {
namespace {

constexpr int kTex = 256;

// 16 x 16 squares of 16 texels per period, dark blue and cream (pure texels: every square edge lies on a
// texel edge, so the texture itself is alias-free and every error is the filter's).
TexturePtr checker() {
  Image img(kTex, kTex);
  for (int y = 0; y < kTex; ++y)
    for (int x = 0; x < kTex; ++x)
      img.at(x, y) = ((x / 16 + y / 16) % 2) ? Texel(0.85f, 0.80f, 0.65f, 1.0f) : Texel(0.05f, 0.08f, 0.20f, 1.0f);
  return make_texture(std::move(img), "checker 256^2, 16-texel squares");
}

TexturePtr noise() {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Image img(kTex, kTex);
  for (Texel& t : img.texels) t = Texel(u(rng), u(rng), u(rng), 1.0f);
  return make_texture(std::move(img), "white noise 256^2");
}

std::vector<Footprint> random_footprints() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Footprint> out;
  for (int k = 0; k < 2000; ++k) {
    const double width = 0.5 * std::pow(64.0, u(rng)) / kTex;  // 0.5 .. 32 texels, in uv
    const double ratio = std::pow(16.0, u(rng)), theta = 2 * std::numbers::pi * u(rng);
    const double c = std::cos(theta), s = std::sin(theta);
    out.push_back({{u(rng), u(rng)}, {width * c, width * s}, {-width / ratio * s, width / ratio * c}});
  }
  return out;
}

struct Errors {
  double rmse = 0.0, max = 0.0;
};

Errors compare(const TextureFilter& f, const std::vector<Footprint>& fps, const std::vector<Texel>& truth) {
  std::vector<double> sq(fps.size()), mx(fps.size());
  tbb::parallel_for(size_t(0), fps.size(), [&](size_t i) {
    const Texel c = f.lookup(fps[i], nullptr);
    double s = 0.0, m = 0.0;
    for (int ch = 0; ch < 3; ++ch) {
      const double e = double(c[ch]) - double(truth[i][ch]);
      s += e * e;
      m = std::max(m, std::abs(e));
    }
    sq[i] = s;
    mx[i] = m;
  });
  Errors e;
  for (size_t i = 0; i < fps.size(); ++i) {
    e.rmse += sq[i];
    e.max = std::max(e.max, mx[i]);
  }
  e.rmse = std::sqrt(e.rmse / (3.0 * double(fps.size())));
  return e;
}

std::vector<Texel> reference(TexturePtr tex, const std::vector<Footprint>& fps) {
  FilterOptions opt;
  opt.reference_samples = 128 * 128;
  auto ref = make_filter("reference", tex, opt);
  std::vector<Texel> out(fps.size());
  tbb::parallel_for(size_t(0), fps.size(), [&](size_t i) { out[i] = ref->lookup(fps[i], nullptr); });
  return out;
}

void write_png(const std::string& path, const bench::ObliqueView& view, const TextureFilter& f) {
  std::vector<unsigned char> px(size_t(view.width) * size_t(view.height) * 3);
  tbb::parallel_for(0, view.height, [&](int y) {
    for (int x = 0; x < view.width; ++x) {
      const auto fp = view.footprint(x, y);
      const Texel c = fp ? f.lookup(*fp, nullptr) : Texel(0.55f, 0.65f, 0.80f, 1.0f);  // sky
      for (int ch = 0; ch < 3; ++ch) {
        const float e = linear_to_srgb(std::clamp(c[ch], 0.0f, 1.0f));
        px[(size_t(y) * size_t(view.width) + size_t(x)) * 3 + size_t(ch)] = (unsigned char)std::lround(e * 255.0f);
      }
    }
  });
  auto out = OIIO::ImageOutput::create(path);
  if (!out || !out->open(path, OIIO::ImageSpec(view.width, view.height, 3, OIIO::TypeDesc::UINT8)) ||
      !out->write_image(OIIO::TypeDesc::UINT8, px.data()) || !out->close()) {
    std::fprintf(stderr, "%s: cannot write: %s\n", path.c_str(), OIIO::geterror().c_str());
    std::exit(1);
  }
}

}  // namespace
}  // namespace tt

int main(int argc, char** argv) {
  using namespace tt;
  if (argc != 2) {
    std::fprintf(stderr,
                 "usage: oblique_view OUT_DIR   (writes OUT_DIR/oblique_<filter>.png, prints the error table)\n");
    return 2;
  }
  const std::string dir = argv[1];
  const bench::ObliqueView view;
  TexturePtr board = checker(), white = noise();
  std::vector<Footprint> plane;
  for (const Footprint& fp : view.scan())
    if (footprint_width_texels(fp, kTex, kTex) <= 64.0) plane.push_back(fp);
  const std::vector<Footprint> rnd = random_footprints();
  const std::vector<Texel> plane_truth = reference(board, plane), rnd_truth = reference(white, rnd);

  std::printf("| filter | plane RMSE | plane max | random RMSE | random max |\n|---|---|---|---|---|\n");
  for (const FilterEntry& e : filter_catalog()) {
    FilterOptions opt;  // defaults: repeat, max_aniso 16, ewa_alpha 2, 1024 reference samples
    auto on_board = e.make(board, opt);
    write_png(dir + "/oblique_" + e.name + ".png", view, *on_board);
    if (e.name == "reference") continue;
    const Errors p = compare(*on_board, plane, plane_truth);
    const Errors r = compare(*e.make(white, opt), rnd, rnd_truth);
    std::printf("| %s | %.4f | %.3f | %.4f | %.3f |\n", e.name.c_str(), p.rmse, p.max, r.rmse, r.max);
    std::fflush(stdout);
  }
  // EWA's one width parameter, measured: alpha sets the Gaussian's spread against the pixel step.
  for (double alpha : {1.0, 4.0, 6.0, 8.0}) {
    FilterOptions opt;
    opt.ewa_alpha = alpha;
    const Errors p = compare(*make_filter("ewa", board, opt), plane, plane_truth);
    const Errors r = compare(*make_filter("ewa", white, opt), rnd, rnd_truth);
    std::printf("| ewa, alpha %g | %.4f | %.3f | %.4f | %.3f |\n", alpha, p.rmse, p.max, r.rmse, r.max);
  }
  std::printf("\n%zu plane footprints (<= 64 texels wide), %zu random footprints\n", plane.size(), rnd.size());
  return 0;
}
