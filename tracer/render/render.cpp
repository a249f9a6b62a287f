#include "tracer/render/render.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>

#include "texture/core/error.h"
#include "texture/core/parallel.h"
#include "tracer/geometry/camera.h"
#include "tracer/geometry/embree_scene.h"
#include "tracer/render/integrator.h"
#include "tracer/render/sampling.h"

namespace tt {
namespace {

constexpr int kTile = 16;
// The packet path's blocks: kBlock^2 = kLanes camera rays (ray_lanes.h), traced as Embree packets of one
// row (8 wide) or two (16 wide; EmbreeScene::packet_width).
constexpr int kBlock = 8;
static_assert(kBlock * kBlock <= kLanes && kTile % kBlock == 0);

struct AovGroup {
  std::string name;
  std::vector<std::string> channels;
};

const std::vector<AovGroup>& aov_groups() {
  static const std::vector<AovGroup> groups = {
      {"uv", {"uv.u", "uv.v"}},
      {"J", {"J.dudx", "J.dvdx", "J.dudy", "J.dvdy"}},
      {"lod", {"lod"}},
      {"aniso", {"aniso"}},
      {"depth", {"depth"}},
      {"N", {"N.x", "N.y", "N.z"}},
  };
  return groups;
}

// The AOV values of one sample, in aov_groups() channel order.
constexpr int kAovValues = 12;
void aov_values(const FirstHit& f, double inv_scale, double* v) {
  if (!f.hit) {
    std::fill(v, v + kAovValues, 0.0);
    return;
  }
  const double all[kAovValues] = {f.uv.x,  f.uv.y, f.dx.x * inv_scale, f.dx.y * inv_scale, f.dy.x * inv_scale,
                                  f.dy.y * inv_scale, f.lod, f.aniso, f.depth, f.n.x, f.n.y, f.n.z};
  std::copy(all, all + kAovValues, v);
}

// What a pixel sums over its samples: radiance and the kAovValues.
struct PixelSum {
  glm::dvec3 L{0.0};
  double aov[kAovValues] = {};
};

// Index of each aov_groups() channel in the full kAovValues list.
int value_offset(const std::string& group) {
  int off = 0;
  for (const auto& g : aov_groups()) {
    if (g.name == group) return off;
    off += int(g.channels.size());
  }
  return -1;
}

}  // namespace

const std::vector<std::string>& aov_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& g : aov_groups()) n.push_back(g.name);
    return n;
  }();
  return names;
}

void require_aov_names(const std::vector<std::string>& names) {
  for (const auto& n : names) {
    if (value_offset(n) < 0) {
      std::string all;
      for (const auto& a : aov_names()) all += (all.empty() ? "" : ", ") + a;
      throw Error("unknown AOV '" + n + "'; expected a comma-separated list of: " + all + " (or all, none)");
    }
  }
}

std::vector<std::string> render_channels(const RenderOptions& opt) {
  std::vector<std::string> channels = {"R", "G", "B"};
  for (const auto& name : opt.aovs)
    for (const auto& g : aov_groups())
      if (g.name == name) channels.insert(channels.end(), g.channels.begin(), g.channels.end());
  return channels;
}

FilterOptions resolved_filtering(const RenderOptions& opt) {
  FilterOptions f = opt.filtering;
  if (opt.ewa_from_pixel_filter) {
    const EwaKernel k = ewa_kernel_for(opt.pixel_filter);
    f.ewa_alpha = k.alpha;
    f.ewa_radius = k.radius;
  }
  return f;
}

RenderOptions options_from_scene(const SceneDescription& scene) {
  RenderOptions o;
  o.filter = scene.film.filter;
  o.width = scene.film.width;
  o.height = scene.film.height;
  o.spp = scene.film.spp;
  o.seed = scene.film.seed;
  o.filtering = scene.film.filtering;
  o.pixel_filter = scene.film.pixel_filter;
  o.aovs = aov_names();
  return o;
}

struct Renderer::Built {
  std::vector<std::unique_ptr<SurfaceTexture>> textures;
  std::unique_ptr<EmbreeScene> geometry;
  std::unique_ptr<Integrator> integrator;
  std::unique_ptr<Camera> camera;
};

Renderer::Renderer(const SceneDescription& scene, const RenderOptions& opt)
    : scene_(scene), options_(opt), built_(std::make_unique<Built>()) {
  if (opt.width <= 0 || opt.height <= 0) {
    throw Error("render: resolution " + std::to_string(opt.width) + "x" + std::to_string(opt.height) +
                " must be positive");
  }
  if (opt.spp <= 0) throw Error("render: spp " + std::to_string(opt.spp) + " must be at least 1");
  if (opt.crop && !inside(*opt.crop, opt.width, opt.height))
    throw Error("render: crop " + to_string(*opt.crop) + " is not a window inside the " + std::to_string(opt.width) +
                "x" + std::to_string(opt.height) + " image");
  require_aov_names(opt.aovs);
  built_->textures.resize(scene.textures.size());
  for (const MaterialDesc& m : scene.materials) {
    if (m.texture < 0) continue;
    if (m.texture >= int(scene.textures.size())) {
      throw Error(scene.file + ": material '" + m.name + "': texture index " + std::to_string(m.texture) +
                  " out of range");
    }
    auto& slot = built_->textures[m.texture];
    if (slot) continue;
    // The reference reads level 0 bilinearly (it ignores the footprint) and the checker at points.
    SurfaceTextureOptions t;
    t.filter = opt.reference ? "bilinear" : opt.filter;
    t.filtering = resolved_filtering(opt);
    t.filtering.mip_filter = scene.textures[m.texture].mip_filter.value_or(opt.filtering.mip_filter);
    t.point_sample = opt.reference;
    slot = make_surface_texture(scene.textures[m.texture], t);
  }
  built_->geometry = std::make_unique<EmbreeScene>(scene);
  built_->integrator =
      std::make_unique<Integrator>(scene, *built_->geometry, built_->textures, opt.footprint, opt.reference);
  built_->camera = std::make_unique<Camera>(scene.camera, opt.width, opt.height);
}

Renderer::~Renderer() = default;

OutputImage render(const SceneDescription& scene, const RenderOptions& opt, RenderStats* stats) {
  auto start = std::chrono::steady_clock::now();
  std::optional<tbb::global_control> limit;
  if (opt.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, size_t(opt.threads));
  Renderer renderer(scene, opt);
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  OutputImage img = renderer.run(stats);
  if (stats) stats->build_seconds = build;
  return img;
}

OutputImage Renderer::run(RenderStats* stats) const {
  auto start = std::chrono::steady_clock::now();
  const RenderOptions& opt = options_;
  const Integrator& integrator = *built_->integrator;
  const Camera& camera = *built_->camera;
  const std::vector<std::string> channels = render_channels(opt);
  std::vector<int> offsets;  // for each AOV channel, its index in the kAovValues list
  for (const auto& name : opt.aovs)
    for (const auto& g : aov_groups())
      if (g.name == name)
        for (size_t c = 0; c < g.channels.size(); ++c) offsets.push_back(value_offset(name) + int(c));
  const PixelWindow win = opt.crop.value_or(PixelWindow{0, 0, opt.width, opt.height});
  // Every value is written by its tile (store, store_colour), in parallel.
  OutputImage img = make_unwritten_output_image(win.width(), win.height(), channels);
  const int tiles_x = (win.width() + kTile - 1) / kTile, tiles_y = (win.height() + kTile - 1) / kTile;
  const double scale = spp_footprint_scale(opt.spp), inv_scale = 1.0 / scale, inv_spp = 1.0 / opt.spp;
  RayCone cone = camera_ray_cone(scene_.camera, opt.height);  // per sample, like the differentials
  cone.width *= scale;
  cone.spread *= scale;
  const PixelSampler sampler(opt.seed, opt.spp);
  const bool centred = opt.samples == PixelSamples::Centred && !opt.reference;
  const bool lens = camera.has_lens(), aovs = !offsets.empty();
  std::atomic<uint64_t> total_rays{0};
  std::atomic<long> nonfinite{0};

  const EmbreeScene& geometry = *built_->geometry;
  // The packet path in arrays where it applies: the differentials footprint.
  const bool arrays = opt.packets && integrator.lanes_apply();
  // Its blocks' arrays, one set a thread for the whole frame: made per range of tiles they were ~40 KB
  // allocated and zeroed each time TBB split the work. Nothing inside a tile runs TBB work, so a thread
  // never holds two ranges at once (a nested parallel loop here would need its own scratch).
  struct LaneScratch {
    RayLanes rays;
    HitLanes hits;
    PixelSum sums[kLanes];  // with AOVs
  };
  tbb::enumerable_thread_specific<std::unique_ptr<LaneScratch>> lane_scratch;
  tt::parallel_for(tbb::blocked_range<int>(0, tiles_x * tiles_y, 1), [&](const tbb::blocked_range<int>& range) {
    uint64_t rays = 0;
    long bad = 0;
    std::unique_ptr<LaneScratch>& scratch = lane_scratch.local();
    if (arrays && !scratch) scratch = std::make_unique<LaneScratch>();
    RayLanes* ray_lanes = arrays ? &scratch->rays : nullptr;
    HitLanes* hit_lanes = arrays ? &scratch->hits : nullptr;
    PixelSum* lane_sums = arrays ? scratch->sums : nullptr;
    auto camera_ray = [&](int x, int y, int s) {
      glm::dvec2 p = warp_to_pixel_filter(opt.pixel_filter,
                                          centred ? sampler.pixel_centre(x, y, s) : sampler.pixel(x, y, s));
      glm::dvec2 l = lens ? sampler.lens(x, y, s) : glm::dvec2(0.5);
      RayDifferential ray = camera.generate(x + p.x, y + p.y, l.x, l.y);
      ray.scale_differentials(scale);
      return ray;
    };
    // camera_ray()'s film and lens positions for sample s of a w-wide block of n pixels from (bx, by),
    // lane i pixel (bx + i % w, by + i / w).
    auto sample_block = [&](int bx, int by, int w, int n, int s, double* fx, double* fy, double* lx, double* ly) {
      int xs[kLanes], ys[kLanes];
      // Walked without dividing.
      for (int i = 0, x = bx, y = by; i < n; ++i, x = x + 1 < bx + w ? x + 1 : bx, y += x == bx) {
        xs[i] = x;
        ys[i] = y;
      }
      // One loop a decision, so that the usual case (jittered, box filter, pinhole) is three plain loops.
      if (centred) {
        for (int i = 0; i < n; ++i) {
          const glm::dvec2 p = sampler.pixel_centre(xs[i], ys[i], s);
          fx[i] = p.x;
          fy[i] = p.y;
        }
      } else {
        sampler.pixel_lanes(xs, ys, n, s, fx, fy);
      }
      if (opt.pixel_filter != PixelFilter::Box) {
        for (int i = 0; i < n; ++i) {
          const glm::dvec2 p = warp_to_pixel_filter(opt.pixel_filter, {fx[i], fy[i]});
          fx[i] = p.x;
          fy[i] = p.y;
        }
      }
      for (int i = 0; i < n; ++i) {
        fx[i] += xs[i];
        fy[i] += ys[i];
      }
      if (lens) {
        for (int i = 0; i < n; ++i) {
          const glm::dvec2 l = sampler.lens(xs[i], ys[i], s);
          lx[i] = l.x;
          ly[i] = l.y;
        }
      } else {
        std::fill(lx, lx + n, 0.5);
        std::fill(ly, ly + n, 0.5);
      }
    };
    // One sample's radiance and first hit into its pixel's sums. Without AOVs the first hit is not
    // recorded (saves the footprint statistics per sample) and its values, all 0, are not summed.
    auto add = [&](PixelSum& sum, const glm::dvec3& L, const FirstHit& first) {
      if (aovs) {
        double v[kAovValues];
        aov_values(first, inv_scale, v);
        for (int i = 0; i < kAovValues; ++i) {
          if (std::isfinite(v[i])) {
            sum.aov[i] += v[i];
          } else {
            ++bad;
          }
        }
      }
      sum.L += L;
    };
    auto store = [&](int x, int y, const PixelSum& sum) {
      float* px = img.pixel(x - win.x0, y - win.y0);
      px[0] = float(sum.L.x * inv_spp);
      px[1] = float(sum.L.y * inv_spp);
      px[2] = float(sum.L.z * inv_spp);
      for (size_t c = 0; c < offsets.size(); ++c) px[3 + c] = float(sum.aov[offsets[c]] * inv_spp);
      for (size_t c = 0; c < channels.size(); ++c) {
        if (!std::isfinite(px[c])) {
          px[c] = 0.0f;  // e.g. a float overflow of a huge depth; counted, never written
          ++bad;
        }
      }
    };
    // store() for an image of colour alone (the arrays path; 3 floats a pixel), without reading back.
    auto store_colour = [&](float* px, const glm::dvec3& L) {
      const float v[3] = {float(L.x * inv_spp), float(L.y * inv_spp), float(L.z * inv_spp)};
      for (int c = 0; c < 3; ++c) {
        const bool finite = std::isfinite(v[c]);
        px[c] = finite ? v[c] : 0.0f;
        bad += !finite;
      }
    };
    for (int tile = range.begin(); tile != range.end(); ++tile) {
      const int x0 = win.x0 + (tile % tiles_x) * kTile, y0 = win.y0 + (tile / tiles_x) * kTile;
      const int x1 = std::min(x0 + kTile, win.x1), y1 = std::min(y0 + kTile, win.y1);
      if (!opt.packets) {
        for (int y = y0; y < y1; ++y) {
          for (int x = x0; x < x1; ++x) {
            PixelSum sum;
            for (int s = 0; s < opt.spp; ++s) {
              FirstHit first;
              add(sum, integrator.radiance(camera_ray(x, y, s), cone, aovs ? &first : nullptr, rays), first);
            }
            store(x, y, sum);
          }
        }
      } else {
        // Blocks of kBlock x kBlock pixels (fewer at the window's edge), each sample index's camera rays
        // traced as Embree packets, each lane then shaded by the scalar code. A pixel still sums its
        // samples in sample order, so the image is the single-ray path's bits.
        for (int by = y0; by < y1; by += kBlock) {
          for (int bx = x0; bx < x1; bx += kBlock) {
            const int w = std::min(kBlock, x1 - bx), h = std::min(kBlock, y1 - by), n = w * h;
            if (arrays) {
              // The same rays and shading as below in structures of arrays (ray_lanes.h).
              glm::dvec3 sums[kBlock * kBlock];
              std::fill(sums, sums + n, glm::dvec3(0.0));
              if (aovs) std::fill(lane_sums, lane_sums + n, PixelSum{});
              for (int s = 0; s < opt.spp; ++s) {
                double fx[kLanes], fy[kLanes], lx[kLanes], ly[kLanes];
                sample_block(bx, by, w, n, s, fx, fy, lx, ly);
                camera.generate_lanes(fx, fy, lx, ly, n, scale, *ray_lanes);
                geometry.intersect_lanes(*ray_lanes, n, *hit_lanes);
                glm::dvec3 L[kLanes];
                if (!aovs) {
                  integrator.radiance_lanes(*ray_lanes, *hit_lanes, n, cone, L, nullptr, rays);
                  for (int i = 0; i < n; ++i) sums[i] += L[i];
                  continue;
                }
                FirstHit first[kLanes];
                integrator.radiance_lanes(*ray_lanes, *hit_lanes, n, cone, L, first, rays);
                for (int i = 0; i < n; ++i) add(lane_sums[i], L[i], first[i]);
              }
              for (int r = 0, i = 0; r < h; ++r) {
                float* px = img.pixel(bx - win.x0, by + r - win.y0);
                for (int c = 0; c < w; ++c, ++i, px += 3) {
                  if (aovs) {
                    store(bx + c, by + r, lane_sums[i]);
                  } else {
                    store_colour(px, sums[i]);
                  }
                }
              }
              continue;
            }
            PixelSum sums[kBlock * kBlock];
            RayDifferential ray[kBlock * kBlock];
            Ray primary[kBlock * kBlock];
            SurfaceHit hit[kBlock * kBlock];
            bool found[kBlock * kBlock];
            for (int s = 0; s < opt.spp; ++s) {
              for (int i = 0; i < n; ++i) {
                ray[i] = camera_ray(bx + i % w, by + i / w, s);
                primary[i] = ray[i].ray;
              }
              geometry.intersect_packet(primary, n, hit, found);
              const SurfaceHit* hits[kBlock * kBlock];
              FirstHit first[kBlock * kBlock];
              FirstHit* first_of[kBlock * kBlock];
              glm::dvec3 L[kBlock * kBlock];
              for (int i = 0; i < n; ++i) {
                hits[i] = found[i] ? &hit[i] : nullptr;
                first_of[i] = &first[i];
              }
              integrator.radiance_stream(ray, hits, n, cone, L, aovs ? first_of : nullptr, rays);
              for (int i = 0; i < n; ++i) add(sums[i], L[i], first[i]);
            }
            for (int i = 0; i < n; ++i) store(bx + i % w, by + i / w, sums[i]);
          }
        }
      }
      if (opt.on_progress) opt.on_progress(long(x1 - x0) * long(y1 - y0));
    }
    total_rays += rays;
    nonfinite += bad;
  });

  if (stats) {
    stats->texture_bytes = stats->texture_base_bytes = 0;
    for (const auto& t : built_->textures) {
      if (!t) continue;
      stats->texture_bytes += t->bytes();
      stats->texture_base_bytes += t->base_bytes();
    }
    stats->rays = total_rays.load();
    stats->nonfinite = nonfinite.load();
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return img;
}

}  // namespace tt
