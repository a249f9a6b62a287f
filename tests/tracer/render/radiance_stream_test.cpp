// Integrator::radiance_stream (specular branches traced level by level as streams, diffuse hits filtered
// in batches) against radiance_from one ray at a time, bit for bit in double precision: the radiance,
// every field of the first-hit record and the number of rays traced. On every shipped scene with the
// differentials footprint (trilinear, ewa), ray cones (trilinear, aniso) and the reference mode (which
// the packet render sends through it too), camera rays at random film points, in calls of 1 to 37 rays (the
// renderer's calls are at most 16; longer ones put several levels of many rays through the same walk).
// Exact equality is the contract: the packet render must make the single-ray image, and comparing the
// doubles here also catches differences that rounding to a float image would hide.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <random>
#include <vector>

#include "tests/support/same_bits.h"
#include "tests/support/test_paths.h"
#include "tracer/geometry/camera.h"
#include "tracer/geometry/embree_scene.h"
#include "tracer/render/integrator.h"
#include "tracer/footprint/ray_cone.h"
#include "tracer/scene/scene_file.h"

namespace tt {
namespace {

namespace fs = std::filesystem;

using test::same;

bool same(const FirstHit& a, const FirstHit& b) {
  return a.hit == b.hit && same(a.uv, b.uv) && same(a.dx, b.dx) && same(a.dy, b.dy) && same(a.lod, b.lod) &&
         same(a.aniso, b.aniso) && same(a.depth, b.depth) && same(a.n, b.n);
}

bool specular(const SceneDescription& s) {
  for (const MaterialDesc& m : s.materials)
    if (m.kind != MaterialDesc::Kind::Diffuse) return true;
  return false;
}

TEST(RadianceStream, SameBitsAsOneRayAtATimeOnEveryShippedScene) {
  int scenes = 0, with_branches = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(test::source_dir()) / "scenes")) {
    if (entry.path().extension() != ".json") continue;
    const SceneDescription s = load_scene_file(entry.path().string());
    const std::string name = entry.path().filename().string();
    const EmbreeScene geom(s);
    const int width = 64, height = 40;
    const Camera camera(s.camera, width, height);
    // The footprints: differentials with two filters, both kinds of ray cone, and the reference mode.
    struct Setup {
      const char* filter;
      FootprintMethod method;
      bool reference;
    };
    const RayCone camera_cone = camera_ray_cone(s.camera, height);
    for (const Setup& setup : {Setup{"trilinear", FootprintMethod::Differentials, false},
                               Setup{"ewa", FootprintMethod::Differentials, false},
                               Setup{"trilinear", FootprintMethod::Cones, false},
                               Setup{"aniso", FootprintMethod::ConesAniso, false},
                               Setup{"bilinear", FootprintMethod::Differentials, true}}) {
      const char* filter = setup.filter;
      std::vector<std::unique_ptr<SurfaceTexture>> textures(s.textures.size());
      SurfaceTextureOptions t;
      t.filter = filter;
      t.point_sample = setup.reference;
      for (const MaterialDesc& m : s.materials)
        if (m.texture >= 0 && !textures[size_t(m.texture)])
          textures[size_t(m.texture)] = make_surface_texture(s.textures[size_t(m.texture)], t);
      const Integrator integrator(s, geom, textures, setup.method, setup.reference);
      const RayCone cone = setup.method == FootprintMethod::Differentials ? RayCone{} : camera_cone;
      std::mt19937 rng(77u + uint32_t(scenes));
      std::uniform_real_distribution<double> fx(0.0, width), fy(0.0, height);
      std::uniform_int_distribution<int> size(1, 37);
      long mismatches = 0, rays = 0;
      uint64_t single_rays = 0, stream_rays = 0;
      for (int call = 0; call < 40; ++call) {
        const int n = size(rng);
        const size_t count = size_t(n);
        std::vector<RayDifferential> ray(count);
        std::vector<SurfaceHit> hit(count);
        std::vector<const SurfaceHit*> hits(count);
        for (int i = 0; i < n; ++i) {
          ray[size_t(i)] = camera.generate(fx(rng), fy(rng));
          ray[size_t(i)].scale_differentials(0.5);
          hits[size_t(i)] = geom.intersect(ray[size_t(i)].ray, hit[size_t(i)]) ? &hit[size_t(i)] : nullptr;
        }
        // Half the calls record first hits (the renders with AOVs), half do not.
        const bool record = call % 2 == 0;
        std::vector<FirstHit> first(count), expected_first(count);
        std::vector<FirstHit*> first_ptr(count);
        for (int i = 0; i < n; ++i) first_ptr[size_t(i)] = &first[size_t(i)];
        std::vector<glm::dvec3> L(count);
        integrator.radiance_stream(ray.data(), hits.data(), n, cone, L.data(), record ? first_ptr.data() : nullptr,
                                   stream_rays);
        for (int i = 0; i < n; ++i, ++rays) {
          const glm::dvec3 expected = integrator.radiance_from(ray[size_t(i)], cone, hits[size_t(i)],
                                                               record ? &expected_first[size_t(i)] : nullptr, single_rays);
          if (!same(expected, L[size_t(i)]) || !same(expected_first[size_t(i)], first[size_t(i)])) {
            if (++mismatches <= 5)
              ADD_FAILURE() << name << " " << filter << ": call " << call << " ray " << i << ": one at a time ("
                            << expected.x << ", " << expected.y << ", " << expected.z << "), stream (" << L[size_t(i)].x
                            << ", " << L[size_t(i)].y << ", " << L[size_t(i)].z << ")";
          }
        }
      }
      EXPECT_EQ(mismatches, 0) << name << " " << filter;
      EXPECT_EQ(single_rays, stream_rays) << name << " " << filter;
      // Not vacuous where the scene has mirrors or glass: some camera rays spawned secondary rays.
      if (specular(s) && single_rays > uint64_t(rays)) ++with_branches;
    }
    ++scenes;
  }
  EXPECT_GE(scenes, 8);
  EXPECT_GE(with_branches, 10);  // default, mirror-sphere, glass-slab, ... each in every setup
}

}  // namespace
}  // namespace tt
