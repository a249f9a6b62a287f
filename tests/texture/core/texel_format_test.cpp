// Texel storage formats: the codecs against the definitions of IEEE binary16 and sRGB, and every pyramid /
// rip-map filter returning, from half or srgb8 levels, exactly what float32 storage of the rounded texels
// gives.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/random_image.h"
#include "texture/filters/filter_registry.h"
#include "texture/prefilter/ripmap.h"
#include "texture/core/texel_format.h"

namespace tt {
namespace {

// The value of a half code from its definition, in double: (-1)^s 2^(e-15) (1 + m/1024), or m 2^-24.
double half_value(uint16_t h) {
  const int e = (h >> 10) & 31, m = h & 1023;
  const double v = e == 0 ? std::ldexp(double(m), -24) : std::ldexp(double(1024 + m), e - 25);
  return (h & 0x8000) ? -v : v;
}

bool half_is_finite(uint16_t h) { return ((h >> 10) & 31) != 31; }

TEST(TexelFormat, NamesAndBytes) {
  for (TexelFormat f : {TexelFormat::Float32, TexelFormat::Half, TexelFormat::Srgb8})
    EXPECT_EQ(parse_texel_format(to_string(f)), f);
  EXPECT_FALSE(parse_texel_format("fp16"));
  EXPECT_EQ(bytes_per_texel(TexelFormat::Float32), 16u);
  EXPECT_EQ(bytes_per_texel(TexelFormat::Half), 8u);
  EXPECT_EQ(bytes_per_texel(TexelFormat::Srgb8), 4u);
}

// Every finite half is a float, so decoding is exact (tolerance zero) and encoding the decoded value must
// give the code back (it is its own nearest half). -0 keeps its sign.
TEST(TexelFormat, HalfRoundTripIsExactForEveryFiniteCode) {
  for (uint32_t c = 0; c < 65536; ++c) {
    const auto h = uint16_t(c);
    if (!half_is_finite(h)) continue;
    const float f = half_to_float(h);
    ASSERT_EQ(double(f), half_value(h)) << std::hex << c;
    ASSERT_EQ(float_to_half(f), h) << std::hex << c;
  }
  EXPECT_TRUE(std::isinf(half_to_float(0x7c00)));
  EXPECT_TRUE(std::isnan(half_to_float(0x7e00)));
}

TEST(TexelFormat, F16cDecodeMatchesTheScalarDecode) {
  if (!cpu_has_f16c()) GTEST_SKIP() << "no F16C on this CPU";
  for (uint32_t c = 0; c < 65536; c += 16) {  // four texels of four channels: 16 codes a call
    uint64_t v[4] = {0, 0, 0, 0};
    for (uint32_t k = 0; k < 16; ++k) v[k / 4] |= uint64_t(c + k) << (16 * (k % 4));
    glm::vec4 b[4];
    decode_half4_f16c(v, b);
    for (uint32_t k = 0; k < 16; ++k) {
      const float x = decode_half(v[k / 4])[int(k % 4)], y = b[k / 4][int(k % 4)];
      if (std::isnan(x)) {  // NaN payloads may be quieted; never stored anyway
        ASSERT_TRUE(std::isnan(y));
        continue;
      }
      ASSERT_EQ(std::memcmp(&x, &y, 4), 0) << std::hex << (c + k);
    }
  }
}

// Between two neighbouring halves (11 significant bits) the midpoint has 12 and is an exact float:
// it must go to the one with an even code, and the floats just either side of it to the nearer one.
TEST(TexelFormat, HalfEncodeRoundsToNearestTiesToEven) {
  int ties = 0;
  for (uint32_t c = 0; c < 0x7bff; ++c) {  // every positive finite neighbour pair, subnormal ones included
    for (uint16_t sign : {uint16_t(0), uint16_t(0x8000)}) {
      const auto lo = uint16_t(c | sign), hi = uint16_t((c + 1) | sign);
      const float mid = float((half_value(lo) + half_value(hi)) / 2.0);
      ASSERT_EQ(double(mid), (half_value(lo) + half_value(hi)) / 2.0);  // exact, as argued
      ASSERT_EQ(float_to_half(mid), (c & 1) ? hi : lo) << std::hex << c;
      const float toward_lo = std::nextafter(mid, float(half_value(lo)));
      const float toward_hi = std::nextafter(mid, float(half_value(hi)));
      ASSERT_EQ(float_to_half(toward_lo), lo) << std::hex << c;
      ASSERT_EQ(float_to_half(toward_hi), hi) << std::hex << c;
      ++ties;
    }
  }
  EXPECT_EQ(ties, 2 * 0x7bff);
  // Below half the smallest subnormal everything is 0; exactly half of it is a tie, to the even 0.
  EXPECT_EQ(float_to_half(0x1p-25f), 0);
  EXPECT_EQ(float_to_half(std::nextafter(0x1p-25f, 1.0f)), 1);
  EXPECT_EQ(float_to_half(std::numeric_limits<float>::denorm_min()), 0);
}

// Texels are linear RGBA; a magnitude beyond 65504 has no finite half and IEEE rounding would make it inf,
// which would poison every average it enters: it is clamped to 65504 instead, and NaN stored as 0.
TEST(TexelFormat, HalfEncodeNeverProducesInfOrNaN) {
  EXPECT_EQ(float_to_half(65504.0f), 0x7bff);
  EXPECT_EQ(float_to_half(65519.0f), 0x7bff);
  EXPECT_EQ(float_to_half(65520.0f), 0x7bff);  // IEEE: rounds to inf
  EXPECT_EQ(float_to_half(std::numeric_limits<float>::max()), 0x7bff);
  EXPECT_EQ(float_to_half(std::numeric_limits<float>::infinity()), 0x7bff);
  EXPECT_EQ(float_to_half(-std::numeric_limits<float>::infinity()), 0xfbff);
  EXPECT_EQ(float_to_half(std::numeric_limits<float>::quiet_NaN()), 0);
  std::mt19937 rng(3);
  std::uniform_int_distribution<uint32_t> bits;
  for (int i = 0; i < 200000; ++i) {
    uint32_t b = bits(rng);
    if (((b >> 23) & 0xff) == 0xff) b &= ~(1u << 30);  // finite floats only
    float f;
    std::memcpy(&f, &b, 4);
    const double back = half_to_float(float_to_half(f));
    ASSERT_TRUE(std::isfinite(back)) << f;
    const double clamped = std::clamp(double(f), -65504.0, 65504.0);
    // Nearest rounding: at most half a step, 2^-11 relative for normal halves, 2^-25 absolute below.
    ASSERT_LE(std::abs(back - clamped), std::max(std::abs(clamped) * 0x1p-11, 0x1p-25)) << f;
  }
}

// The table is the EOTF rounded once to float. Checked against the closed form evaluated independently in
// long double: within half a float ulp of the value (plus 1e-15 relative for the long double pow).
TEST(TexelFormat, Srgb8TableMatchesTheClosedFormEotf) {
  const Srgb8Tables& t = srgb8_tables();
  EXPECT_EQ(t.colour[0], 0.0f);
  EXPECT_EQ(t.colour[255], 1.0f);
  EXPECT_EQ(t.alpha[255], 1.0f);
  for (int k = 0; k < 256; ++k) {
    const long double c = (long double)k / 255.0L;
    const long double exact = c <= 0.04045L ? c / 12.92L : std::pow((c + 0.055L) / 1.055L, 2.4L);
    const double ulp = std::nextafter(float(exact), 2.0f) - float(exact);
    EXPECT_LE(std::abs((long double)t.colour[size_t(k)] - exact), 0.5L * ulp + 1e-15L * exact) << k;
    EXPECT_EQ(t.alpha[size_t(k)], float(k) / 255.0f);
    if (k > 0) {
      EXPECT_GT(t.colour[size_t(k)], t.colour[size_t(k - 1)]) << k;
    }
  }
}

TEST(TexelFormat, Srgb8EncodeOfEveryDecodedCodeIsThatCode) {
  const Srgb8Tables& t = srgb8_tables();
  for (int k = 0; k < 256; ++k) {
    EXPECT_EQ(linear_to_srgb8(t.colour[size_t(k)]), k);
    EXPECT_EQ(linear_to_alpha8(t.alpha[size_t(k)]), k);
  }
}

// Correct rounding in the encoded domain: the code is within half a step of 255 * OETF(x) (the OETF
// evaluated in double, 1e-9 of slack for its rounding); out-of-range input clamps to the ends.
TEST(TexelFormat, Srgb8EncodeRoundsInTheEncodedDomain) {
  auto oetf = [](double x) { return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055; };
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int i = 0; i < 100000; ++i) {
    const float x = i % 2 ? u(rng) : u(rng) * u(rng) * 0.01f;  // the toe as well
    ASSERT_LE(std::abs(255.0 * oetf(x) - linear_to_srgb8(x)), 0.5 + 1e-9) << x;
    ASSERT_LE(std::abs(255.0 * x - linear_to_alpha8(x)), 0.5) << x;
  }
  EXPECT_EQ(linear_to_srgb8(-1.0f), 0);
  EXPECT_EQ(linear_to_srgb8(7.0f), 255);
  EXPECT_EQ(linear_to_srgb8(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(linear_to_alpha8(1.5f), 255);
}

// ---- structures and filters ----

constexpr TexelFormat kPacked[] = {TexelFormat::Half, TexelFormat::Srgb8};
constexpr TexelLayout kLayouts[] = {TexelLayout::RowMajor, TexelLayout::Tiled};
const char* const kLevelFilters[] = {"mip-nearest", "trilinear", "aniso", "ewa", "ripmap"};

bool same_bits(const Texel& a, const Texel& b) { return std::memcmp(&a, &b, sizeof(Texel)) == 0; }

// Every level is its float32 counterpart rounded once through the format, slot by slot (tolerance zero).
TEST(TexelFormat, PyramidAndRipMapLevelsAreTheFloat32LevelsRounded) {
  const Image base = test::random_image(37, 20, 4);
  for (TexelFormat f : kPacked)
    for (TexelLayout l : kLayouts) {
      const MipPyramid ref(base), mip(base, PyramidKernel::Box, {}, l, f);
      ASSERT_EQ(mip.levels(), ref.levels());
      for (int i = 0; i < mip.levels(); ++i) {
        const Image &a = mip.level(i), &b = ref.level(i);
        ASSERT_EQ(a.format, f);
        EXPECT_EQ(a.bytes(), with_layout(b, l).texels.size() * bytes_per_texel(f));
        for (int y = 0; y < a.height; ++y)
          for (int x = 0; x < a.width; ++x)
            ASSERT_TRUE(same_bits(a.texel(a.index(x, y)), round_through(b.at(x, y), f))) << i << " " << x << "," << y;
      }
      const RipMap rref(base), rip(base, PyramidKernel::Box, {}, l, f);
      for (int j = 0; j < rip.levels_v(); ++j)
        for (int i = 0; i < rip.levels_u(); ++i) {
          const Image &a = rip.image(i, j), &b = rref.image(i, j);
          for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x)
              ASSERT_TRUE(same_bits(a.texel(a.index(x, y)), round_through(b.at(x, y), f)));
        }
    }
}

std::vector<Footprint> random_footprints(double max_d, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 1.5), d(-max_d, max_d);
  std::vector<Footprint> fps(250);
  for (Footprint& fp : fps) fp = {{u(rng), u(rng)}, {d(rng), d(rng)}, {d(rng), d(rng)}};
  return fps;
}

// Lookups of `filter` through `format` storage against float32 storage of `ref`, bit for bit.
void expect_same_bits(const char* filter, const TexturePtr& tex, const TexturePtr& ref, TexelFormat format,
                      TexelLayout layout, Wrap wrap, const std::vector<Footprint>& fps) {
  FilterOptions fo, ro;
  fo.wrap = ro.wrap = {wrap, wrap};
  fo.texel_layout = ro.texel_layout = layout;
  fo.texel_format = format;
  auto a = make_filter(filter, tex, fo), b = make_filter(filter, ref, ro);
  for (const Footprint& fp : fps) {
    const Texel x = a->lookup(fp, nullptr), y = b->lookup(fp, nullptr);
    ASSERT_TRUE(same_bits(x, y)) << filter << " " << to_string(format) << " " << to_string(layout) << " wrap "
                                 << int(wrap) << " at " << fp.uv.x << "," << fp.uv.y << ": " << x.r << " vs " << y.r;
  }
}

// Half: a 32 x 32 image of 0s and 1s has every pyramid and rip-map level exactly representable (a level
// averages 2^k texels, k <= 10, so its values are multiples of 2^-10 in [0, 1]: 11 significant bits at
// most). Rounding changes nothing, so any difference from float32 storage is a decoding bug.
TEST(TexelFormat, HalfLevelsOfRepresentableTexelsGiveFloat32Bits) {
  std::mt19937 rng(21);
  Image img(32, 32);
  for (Texel& t : img.texels) t = Texel(float(rng() & 1), float(rng() & 1), float(rng() & 1), float(rng() & 1));
  const TexturePtr tex = make_texture(img);
  const MipPyramid check(img);
  for (int i = 0; i < check.levels(); ++i)  // the premise
    for (const Texel& t : check.level(i).texels) ASSERT_TRUE(same_bits(t, round_through(t, TexelFormat::Half)));
  // Every wrap mode: packed levels copy (decode) EWA's lines that wrap round the level, float32 ones read
  // them through the level's parts (texture/prefilter/level_parts.h), so this also holds those tables to the copy.
  const auto fps = random_footprints(0.3, 5);  // up to ~10 texels: every level
  for (const char* f : kLevelFilters)
    for (TexelLayout l : kLayouts)
      for (Wrap w : {Wrap::Repeat, Wrap::Clamp, Wrap::Mirror, Wrap::Black})
        expect_same_bits(f, tex, tex, TexelFormat::Half, l, w, fps);
}

// Srgb8: the mean of distinct table values is (almost) never a table value, so only a constant image has
// every level representable; its channels are four different codes.
TEST(TexelFormat, Srgb8LevelsOfRepresentableTexelsGiveFloat32Bits) {
  const Srgb8Tables& t = srgb8_tables();
  const TexturePtr tex = make_texture(Image(16, 8, Texel(t.colour[37], t.colour[200], t.colour[1], t.alpha[128])));
  const auto fps = random_footprints(0.3, 6);
  for (const char* f : kLevelFilters)
    for (TexelLayout l : kLayouts)
      for (Wrap w : {Wrap::Repeat, Wrap::Black}) expect_same_bits(f, tex, tex, TexelFormat::Srgb8, l, w, fps);
}

// Arbitrary texels, footprints under a texel wide: every filter reads level 0 alone, which is the base
// rounded through the format, so the result has the bits of float32 storage of the pre-rounded image.
TEST(TexelFormat, ArbitraryTexelsGiveTheBitsOfThePreRoundedImageAtLevelZero) {
  const Image img = test::random_image(40, 24, 9);
  const auto fps = random_footprints(0.3 / 40.0, 7);  // |dx|, |dy| < 0.3 texel per axis: lod <= 0
  for (TexelFormat format : kPacked) {
    Image rounded = img;
    for (Texel& t : rounded.texels) t = round_through(t, format);
    const TexturePtr tex = make_texture(img), ref = make_texture(rounded);
    for (const char* f : kLevelFilters)
      for (TexelLayout l : kLayouts) expect_same_bits(f, tex, ref, format, l, Wrap::Repeat, fps);
  }
}

// Arbitrary texels, any footprint: every filter here is a convex combination of level texels (box
// pyramid, non-negative weights summing to one), so it moves by at most the largest rounding error of a
// stored texel, plus float arithmetic (~1e-6 on values in [0, 1]).
TEST(TexelFormat, ArbitraryTexelsStayWithinTheRoundingErrorOfTheLevels) {
  const Image img = test::random_image(40, 24, 10);
  const TexturePtr tex = make_texture(img);
  const auto fps = random_footprints(0.1, 8);
  for (TexelFormat format : kPacked) {
    float max_err = 0.0f;
    const MipPyramid mip(img);
    const RipMap rip(img);
    auto note = [&](const Image& l) {
      for (const Texel& t : l.texels)
        for (int c = 0; c < 4; ++c) max_err = std::max(max_err, std::abs(round_through(t, format)[c] - t[c]));
    };
    for (int i = 0; i < mip.levels(); ++i) note(mip.level(i));
    for (int j = 0; j < rip.levels_v(); ++j)
      for (int i = 0; i < rip.levels_u(); ++i) note(rip.image(i, j));
    // Half: 2^-12 at most for values below 1; srgb8: half a code step at the top, ~1/510 * 2.2.
    EXPECT_LE(max_err, format == TexelFormat::Half ? 0x1p-12f : 0.0045f);
    FilterOptions fo;
    fo.texel_format = format;
    for (const char* f : kLevelFilters) {
      auto a = make_filter(f, tex, fo), b = make_filter(f, tex, {});
      for (const Footprint& fp : fps) {
        const Texel x = a->lookup(fp, nullptr), y = b->lookup(fp, nullptr);
        for (int c = 0; c < 4; ++c) ASSERT_NEAR(x[c], y[c], max_err + 4e-6f) << f << " " << to_string(format);
      }
    }
  }
}

TEST(TexelFormat, StorageShrinksByTheFormatsBytes) {
  const Image img = test::random_image(64, 64, 2);
  const size_t f32 = MipPyramid(img).bytes();
  EXPECT_EQ(MipPyramid(img, PyramidKernel::Box, {}, TexelLayout::RowMajor, TexelFormat::Half).bytes() * 2, f32);
  EXPECT_EQ(MipPyramid(img, PyramidKernel::Box, {}, TexelLayout::RowMajor, TexelFormat::Srgb8).bytes() * 4, f32);
}

}  // namespace
}  // namespace tt
