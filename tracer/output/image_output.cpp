#include "tracer/output/image_output.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

#include <unistd.h>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfStringVectorAttribute.h>
#include <OpenImageIO/imageio.h>

#include "texture/core/color_space.h"
#include "texture/core/error.h"

namespace tt {

namespace fs = std::filesystem;

int OutputImage::channel(std::string_view name) const {
  for (size_t i = 0; i < channels.size(); ++i)
    if (channels[i] == name) return int(i);
  return -1;
}

OutputImage make_output_image(int width, int height, std::vector<std::string> channels, float fill) {
  OutputImage img;
  img.width = width;
  img.height = height;
  img.channels = std::move(channels);
  img.data.assign(size_t(width) * size_t(height) * img.channels.size(), fill);
  return img;
}

OutputImage make_unwritten_output_image(int width, int height, std::vector<std::string> channels) {
  OutputImage img;
  img.width = width;
  img.height = height;
  img.channels = std::move(channels);
  img.data.resize(size_t(width) * size_t(height) * img.channels.size());  // UninitializedAllocator: no fill
  return img;
}

namespace {

enum class Format { Unknown, Exr, Png };

constexpr const char* kOrderAttribute = "channelOrder";

Format format_of(std::string_view path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".exr") return Format::Exr;
  if (ext == ".png") return Format::Png;
  return Format::Unknown;
}

Format require_format(const std::string& path) {
  Format f = format_of(path);
  if (f == Format::Unknown)
    throw Error(path + ": unknown output extension '" + fs::path(path).extension().string() +
                "' (expected .exr or .png)");
  return f;
}

fs::path folder_of(const std::string& path) {
  fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

void check_consistent(const std::string& path, const OutputImage& img) {
  if (img.width <= 0 || img.height <= 0 || img.channels.empty())
    throw Error(path + ": cannot write an empty image (" + std::to_string(img.width) + " x " +
                std::to_string(img.height) + ", " + std::to_string(img.channels.size()) + " channels)");
  const size_t expected = size_t(img.width) * size_t(img.height) * img.channels.size();
  if (img.data.size() != expected)
    throw Error(path + ": image data holds " + std::to_string(img.data.size()) + " values, expected " +
                std::to_string(expected) + " (" + std::to_string(img.width) + " x " + std::to_string(img.height) +
                " x " + std::to_string(img.channels.size()) + " channels)");
  for (size_t i = 0; i < img.channels.size(); ++i) {
    if (img.channels[i].empty()) throw Error(path + ": channel " + std::to_string(i) + " has an empty name");
    for (size_t j = 0; j < i; ++j)
      if (img.channels[i] == img.channels[j]) throw Error(path + ": channel '" + img.channels[i] + "' appears twice");
  }
}

// The last guard against non-finite values reaching a file: zero them, and say how many there were.
const ImageValues& finite_data(const std::string& path, const OutputImage& img, ImageValues& copy) {
  size_t bad = 0;
  for (float v : img.data) bad += std::isfinite(v) ? 0 : 1;
  if (bad == 0) return img.data;
  copy = img.data;
  for (float& v : copy)
    if (!std::isfinite(v)) v = 0.0f;
  std::fprintf(stderr, "tracer: warning: %s: %zu non-finite value%s (NaN or Inf) written as 0\n", path.c_str(), bad,
               bad == 1 ? "" : "s");
  return copy;
}

// A name in the final file's folder that no other writer (thread or process) picks at the same time. It
// keeps the extension so format detection by name still works on it.
fs::path temporary_name(const fs::path& final_path) {
  static std::atomic<unsigned> counter{0};
  std::string name = ".";  // appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "." + string
  name += final_path.stem().string();
  name += ".tmp" + std::to_string(getpid()) + "_" + std::to_string(counter.fetch_add(1));
  name += final_path.extension().string();
  return final_path.parent_path() / name;
}

// The EXR data window (inclusive corners, in display coordinates) the image is written into.
Imath::Box2i data_window_of(const std::string& path, const OutputImage& img, const ImageWriteOptions& o) {
  if (o.display_width <= 0) return Imath::Box2i({0, 0}, {img.width - 1, img.height - 1});
  const PixelWindow& w = o.data_window;
  if (!inside(w, o.display_width, o.display_height))
    throw Error(path + ": data window " + to_string(w) + " is not a non-empty window inside the " +
                std::to_string(o.display_width) + "x" + std::to_string(o.display_height) + " display window");
  if (w.width() != img.width || w.height() != img.height)
    throw Error(path + ": data window " + to_string(w) + " is " + std::to_string(w.width()) + "x" +
                std::to_string(w.height()) + " but the image is " + std::to_string(img.width) + "x" +
                std::to_string(img.height));
  return Imath::Box2i({w.x0, w.y0}, {w.x1 - 1, w.y1 - 1});
}

void write_exr(const std::string& final_path, const std::string& file, const OutputImage& img, const ImageValues& data,
               const ImageWriteOptions& options) {
  const Imath::Box2i dw = data_window_of(final_path, img, options);
  const Imath::Box2i display =
      options.display_width > 0 ? Imath::Box2i({0, 0}, {options.display_width - 1, options.display_height - 1}) : dw;
  Imf::Header header(display, dw);
  header.compression() = Imf::ZIP_COMPRESSION;
  header.insert(kOrderAttribute, Imf::StringVectorAttribute(img.channels));
  for (const auto& [name, value] : options.attributes) header.insert(name, Imf::StringAttribute(value));
  Imf::FrameBuffer fb;
  const size_t nc = img.channels.size(), pixels = size_t(img.width) * size_t(img.height);
  // The scanline writer does not convert float to half, so half channels get their own planar buffer.
  std::vector<std::vector<Imath::half>> halves;
  halves.reserve(nc);
  for (size_t c = 0; c < nc; ++c) {
    const std::string& name = img.channels[c];
    const bool half = options.all_half || std::find(options.half_channels.begin(), options.half_channels.end(), name) !=
                                              options.half_channels.end();
    header.channels().insert(name, Imf::Channel(half ? Imf::HALF : Imf::FLOAT));
    if (half) {
      std::vector<Imath::half>& plane = halves.emplace_back(pixels);
      for (size_t i = 0; i < pixels; ++i) plane[i] = Imath::half(data[i * nc + c]);
      fb.insert(name, Imf::Slice::Make(Imf::HALF, plane.data(), dw, sizeof(Imath::half),
                                       sizeof(Imath::half) * size_t(img.width)));
    } else {
      fb.insert(name, Imf::Slice::Make(Imf::FLOAT, data.data() + c, dw, sizeof(float) * nc,
                                       sizeof(float) * nc * size_t(img.width)));
    }
  }
  Imf::OutputFile out(file.c_str(), header);
  out.setFrameBuffer(fb);
  out.writePixels(img.height);
}

uint8_t to_byte(float v) { return uint8_t(std::floor(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f)); }

void write_png(const std::string& final_path, const std::string& file, const OutputImage& img,
               const ImageValues& data) {
  const int rgb[3] = {img.channel("R"), img.channel("G"), img.channel("B")};
  if (rgb[0] < 0 || rgb[1] < 0 || rgb[2] < 0)
    throw Error(final_path + ": a PNG needs channels R, G and B; the image has none of at least one of them");
  const int alpha = img.channel("A");
  const int nc = alpha >= 0 ? 4 : 3;
  const size_t stride = img.channels.size();
  std::vector<uint8_t> bytes(size_t(img.width) * size_t(img.height) * size_t(nc));
  for (size_t i = 0, n = size_t(img.width) * size_t(img.height); i < n; ++i) {
    const float* p = data.data() + i * stride;
    const float a = alpha >= 0 ? p[alpha] : 1.0f;
    // Straight colour = premultiplied / alpha; where alpha is 0 there is no colour to recover, keep it.
    const float inv = a > 0.0f ? 1.0f / a : 1.0f;
    for (int c = 0; c < 3; ++c) bytes[i * nc + c] = to_byte(linear_to_srgb(std::clamp(p[rgb[c]] * inv, 0.0f, 1.0f)));
    if (alpha >= 0) bytes[i * nc + 3] = to_byte(a);
  }
  auto out = OIIO::ImageOutput::create("png");
  if (!out) throw Error(final_path + ": cannot write PNG: " + OIIO::geterror());
  OIIO::ImageSpec spec(img.width, img.height, nc, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  spec.attribute("oiio:UnassociatedAlpha", 1);  // the bytes are already straight; do not divide again
  if (alpha >= 0) spec.alpha_channel = 3;
  if (!out->open(file, spec) || !out->write_image(OIIO::TypeDesc::UINT8, bytes.data()) || !out->close())
    throw Error(final_path + ": cannot write PNG: " + out->geterror());
}

// The order a reader should present EXR channels in: the recorded order when it names exactly the file's
// channels, otherwise R, G, B, A first and the rest as stored.
std::vector<std::string> exr_channel_order(const Imf::Header& header) {
  std::vector<std::string> stored;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) stored.push_back(it.name());
  if (auto* attr = header.findTypedAttribute<Imf::StringVectorAttribute>(kOrderAttribute)) {
    std::vector<std::string> a = attr->value(), b = stored;
    std::sort(a.begin(), a.end());
    if (a == b) return attr->value();
  }
  std::vector<std::string> order;
  for (const char* first : {"R", "G", "B", "A"})
    if (std::find(stored.begin(), stored.end(), first) != stored.end()) order.push_back(first);
  for (const std::string& s : stored)
    if (std::find(order.begin(), order.end(), s) == order.end()) order.push_back(s);
  return order;
}

OutputImage read_exr(const std::string& path, ImageFileInfo* info) {
  Imf::InputFile in(path.c_str());
  const Imath::Box2i dw = in.header().dataWindow();
  if (info) {
    const Imath::Box2i display = in.header().displayWindow();
    info->display_width = display.max.x - display.min.x + 1;
    info->display_height = display.max.y - display.min.y + 1;
    // Relative to the display window's corner, which OpenEXR allows to be anywhere.
    info->data_window = {dw.min.x - display.min.x, dw.min.y - display.min.y, dw.max.x - display.min.x + 1,
                         dw.max.y - display.min.y + 1};
    info->attributes.clear();
    for (auto it = in.header().begin(); it != in.header().end(); ++it)
      if (auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
        info->attributes.emplace_back(it.name(), s->value());
  }
  OutputImage img = make_output_image(dw.max.x - dw.min.x + 1, dw.max.y - dw.min.y + 1, exr_channel_order(in.header()));
  Imf::FrameBuffer fb;
  const size_t xstride = sizeof(float) * img.channels.size();
  for (size_t c = 0; c < img.channels.size(); ++c)
    fb.insert(img.channels[c], Imf::Slice::Make(Imf::FLOAT, img.data.data() + c, dw, xstride));
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
  return img;
}

bool is_integer(OIIO::TypeDesc t) {
  return t.basetype != OIIO::TypeDesc::FLOAT && t.basetype != OIIO::TypeDesc::HALF &&
         t.basetype != OIIO::TypeDesc::DOUBLE;
}

OutputImage read_other(const std::string& path) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // decode straight colour first, premultiply in linear light
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) throw Error(path + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  const int w = spec.width, h = spec.height, nc = spec.nchannels;
  if (w <= 0 || h <= 0 || nc <= 0) throw Error(path + ": image has no pixels");
  std::vector<float> raw(size_t(w) * size_t(h) * size_t(nc));
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, raw.data()))
    throw Error(path + ": cannot decode image: " + in->geterror());
  const int alpha = spec.alpha_channel;
  const int colour = (alpha >= 0 ? nc - 1 : nc);
  const bool grey = colour == 1;
  const bool srgb = is_integer(spec.format);
  std::vector<std::string> names;
  if (grey)
    names = {"R", "G", "B"};
  else
    for (int c = 0; c < nc; ++c)
      if (c != alpha) names.push_back(spec.channel_name(c));
  if (alpha >= 0) names.push_back("A");
  OutputImage img = make_output_image(w, h, names);
  const size_t out_nc = img.channels.size();
  for (size_t i = 0, n = size_t(w) * size_t(h); i < n; ++i) {
    const float* p = &raw[i * size_t(nc)];
    float* q = &img.data[i * out_nc];
    const float a = alpha >= 0 ? p[alpha] : 1.0f;
    size_t k = 0;
    for (int c = 0; c < nc; ++c) {
      if (c == alpha) continue;
      const float v = (srgb ? srgb_to_linear(p[c]) : p[c]) * a;
      for (int rep = 0; rep < (grey ? 3 : 1); ++rep) q[k++] = v;
    }
    if (alpha >= 0) q[k] = a;
  }
  return img;
}

}  // namespace

bool is_output_extension(std::string_view path) { return format_of(path) != Format::Unknown; }

void check_output_path(const std::string& path, bool create_dirs) {
  require_format(path);
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(path + ": output path is a folder, expected a file name");
  const fs::path dir = folder_of(path);
  if (!fs::exists(dir, ec)) {
    if (!create_dirs) throw Error(path + ": output folder '" + dir.string() + "' does not exist");
    fs::create_directories(dir, ec);
    if (ec) throw Error(path + ": cannot create output folder '" + dir.string() + "': " + ec.message());
  }
  if (!fs::is_directory(dir, ec)) throw Error(path + ": '" + dir.string() + "' is not a folder");
  if (access(dir.c_str(), W_OK | X_OK) != 0)
    throw Error(path + ": output folder '" + dir.string() +
                "' is not writable: " + std::error_code(errno, std::generic_category()).message());
}

void write_image(const std::string& path, const OutputImage& img, const ImageWriteOptions& options) {
  const Format format = require_format(path);
  check_consistent(path, img);
  for (const std::string& name : options.half_channels)
    if (img.channel(name) < 0) throw Error(path + ": half channel '" + name + "' is not in the image");
  if (format == Format::Png && options.display_width > 0)
    throw Error(path + ": a PNG cannot record that it is the window " + to_string(options.data_window) +
                " of a larger image; write the window as .exr");
  const fs::path dir = folder_of(path);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(path + ": output folder '" + dir.string() + "' does not exist");
  if (fs::is_directory(path, ec)) throw Error(path + ": output path is a folder, expected a file name");

  ImageValues copy;
  const ImageValues& data = finite_data(path, img, copy);
  const fs::path tmp = temporary_name(dir / fs::path(path).filename());
  try {
    if (format == Format::Exr)
      write_exr(path, tmp.string(), img, data, options);
    else
      write_png(path, tmp.string(), img, data);
    fs::rename(tmp, path);
  } catch (const Error&) {
    fs::remove(tmp, ec);
    throw;
  } catch (const std::exception& e) {
    fs::remove(tmp, ec);
    throw Error(path + ": cannot write image: " + e.what());
  }
}

OutputImage read_image(const std::string& path) { return read_image(path, nullptr); }

OutputImage read_image(const std::string& path, ImageFileInfo* info) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error(path + ": no such image file");
  try {
    if (format_of(path) == Format::Exr) return read_exr(path, info);
    OutputImage img = read_other(path);
    if (info) *info = {img.width, img.height, {0, 0, img.width, img.height}, {}};
    return img;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path + ": cannot read image: " + e.what());
  }
}

}  // namespace tt
