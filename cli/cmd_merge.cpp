// `tracer merge PARTS... -o OUT [-o OUT]...`: assembles windows made by `tracer render --crop` into the
// full image.
//
// Each part is an EXR whose data window is a window of the full picture (its display window) and whose
// header names the render it belongs to (render_identity.h). The merge refuses, naming the files and
// their windows: a file that is not such a part, parts of different renders (any identity field differs,
// or the display window disagrees with the recorded resolution), windows that overlap, and windows that
// leave pixels uncovered. Only then are the pixels copied, unchanged, into place, so the merged image is
// the full render's bits; it is written like `tracer render` writes one (no window, no identity), and
// the EXR file is the same bytes as the single full render's.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "texture/core/error.h"
#include "cli/commands.h"
#include "tracer/output/image_output.h"
#include "tracer/render/render_identity.h"

namespace tt {
namespace {

struct MergeArgs {
  std::vector<std::string> parts, outputs;
};

struct Part {
  std::string path;
  OutputImage img;
  ImageFileInfo info;
  std::string name() const { return path + " (window " + to_string(info.data_window) + ")"; }
};

const std::string* find_attribute(const ImageFileInfo& info, const std::string& name) {
  for (const auto& [n, v] : info.attributes)
    if (n == name) return &v;
  return nullptr;
}

Part read_part(const std::string& path) {
  Part p{path, {}, {}};
  p.img = read_image(path, &p.info);
  if (!find_attribute(p.info, std::string(kIdentityPrefix) + "scene"))
    throw Error(path + ": not a part made by `tracer render --crop` (its header has no " +
                std::string(kIdentityPrefix) + "scene attribute)");
  // A file written elsewhere could place its window anywhere; only one inside the picture can be copied.
  if (!inside(p.info.data_window, p.info.display_width, p.info.display_height))
    throw Error(path + ": data window " + to_string(p.info.data_window) + " is not inside its " +
                std::to_string(p.info.display_width) + "x" + std::to_string(p.info.display_height) + " display window");
  const std::string res = std::to_string(p.info.display_width) + "x" + std::to_string(p.info.display_height);
  const std::string* recorded = find_attribute(p.info, std::string(kIdentityPrefix) + "resolution");
  if (!recorded || *recorded != res)
    throw Error(path + ": display window " + res + " disagrees with its recorded resolution '" +
                (recorded ? *recorded : std::string("(none)")) + "'");
  return p;
}

// Every identity field either part has must have the same value in both.
void require_same_render(const Part& a, const Part& b) {
  const std::string prefix = kIdentityPrefix;
  for (const Part* x : {&a, &b}) {
    for (const auto& [name, value] : x->info.attributes) {
      if (name.rfind(prefix, 0) != 0) continue;
      const std::string *va = find_attribute(a.info, name), *vb = find_attribute(b.info, name);
      if (va && vb && *va == *vb) continue;
      throw Error(a.name() + " and " + b.name() + " are not parts of the same render: " + name + " is '" +
                  (va ? *va : "(none)") + "' in the first and '" + (vb ? *vb : "(none)") + "' in the second");
    }
  }
  if (a.img.channels != b.img.channels) throw Error(a.name() + " and " + b.name() + " hold different channels");
}

void require_no_overlap(const Part& a, const Part& b) {
  const PixelWindow &p = a.info.data_window, &q = b.info.data_window;
  const PixelWindow both{std::max(p.x0, q.x0), std::max(p.y0, q.y0), std::min(p.x1, q.x1), std::min(p.y1, q.y1)};
  if (both.width() > 0 && both.height() > 0)
    throw Error(a.name() + " and " + b.name() + " overlap in " + to_string(both));
}

// With no overlaps, the parts cover the image exactly when their areas add up to it. Otherwise the first
// uncovered run of pixels in reading order names the gap, found row by row from the windows' spans
// (no per-pixel map: a display window may be large).
void require_no_gap(const std::vector<Part>& parts, int width, int height) {
  long long area = 0;
  for (const Part& p : parts) area += (long long)p.info.data_window.width() * p.info.data_window.height();
  if (area == (long long)width * height) return;
  std::string names;
  for (const Part& p : parts) names += (names.empty() ? "" : ", ") + p.name();
  for (int y = 0; y < height; ++y) {
    std::vector<std::pair<int, int>> spans;
    for (const Part& p : parts)
      if (p.info.data_window.y0 <= y && y < p.info.data_window.y1)
        spans.emplace_back(p.info.data_window.x0, p.info.data_window.x1);
    std::sort(spans.begin(), spans.end());
    int x = 0;
    for (const auto& [x0, x1] : spans) {
      if (x0 > x) break;  // spans do not overlap, so x..x0 is uncovered
      x = x1;
    }
    if (x >= width) continue;
    int end = width;
    for (const auto& [x0, x1] : spans)
      if (x0 >= x) {
        end = x0;
        break;
      }
    throw Error("the parts leave " + std::to_string((long long)width * height - area) + " of the " +
                std::to_string(width) + "x" + std::to_string(height) + " pixels uncovered, first the window " +
                to_string(PixelWindow{x, y, end, y + 1}) + "; parts: " + names);
  }
}

void run_merge(const MergeArgs& a) {
  for (const auto& o : a.outputs) check_output_path(o);
  std::vector<Part> parts;
  for (const auto& path : a.parts) parts.push_back(read_part(path));
  for (size_t i = 1; i < parts.size(); ++i) require_same_render(parts[0], parts[i]);
  for (size_t i = 0; i < parts.size(); ++i)
    for (size_t j = i + 1; j < parts.size(); ++j) require_no_overlap(parts[i], parts[j]);
  const int width = parts[0].info.display_width, height = parts[0].info.display_height;
  require_no_gap(parts, width, height);

  OutputImage full = make_output_image(width, height, parts[0].img.channels);
  const size_t nc = full.channels.size();
  for (const Part& p : parts) {
    const PixelWindow& w = p.info.data_window;
    for (int y = w.y0; y < w.y1; ++y)
      std::copy_n(p.img.pixel(0, y - w.y0), size_t(w.width()) * nc, full.pixel(w.x0, y));
  }
  std::string names;
  for (const auto& o : a.outputs) {
    write_image(o, full);
    names += (names.empty() ? "" : ", ") + o;
  }
  std::fprintf(stderr, "merge: %zu parts -> %dx%d, %zu channels -> %s\n", parts.size(), width, height, nc,
               names.c_str());
}

}  // namespace

void add_merge_command(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand("merge", "assemble the windows of `render --crop` into the full image");
  cmd->add_option("PARTS", args->parts, "EXR parts written by `tracer render --crop`")->required();
  cmd->add_option("-o,--output", args->outputs, "output file, .exr or .png; may be repeated")->required();
  cmd->callback([args] { run_merge(*args); });
}

}  // namespace tt
