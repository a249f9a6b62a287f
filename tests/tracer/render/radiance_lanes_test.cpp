// Integrator::radiance_lanes (diffuse lanes shaded from the arrays, the rest walked breadth first with
// their specular branches traced level by level as streams) against radiance one ray at a time, bit for
// bit in double precision: the radiance, every field of the first-hit record and the number of rays
// traced. On every shipped scene with the differentials footprint (trilinear, ewa), ray cones (trilinear,
// aniso) and the reference mode, camera rays at random film points, in blocks of 1 to kLanes rays.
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
#include "tracer/packets/ray_lanes.h"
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

TEST(RadianceLanes, SameBitsAsOneRayAtATimeOnEveryShippedScene) {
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
    for (const Setup& setup :
         {Setup{"trilinear", FootprintMethod::Differentials, false},
          Setup{"ewa", FootprintMethod::Differentials, false}, Setup{"trilinear", FootprintMethod::Cones, false},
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
      std::uniform_int_distribution<int> size(1, kLanes);
      long mismatches = 0, rays = 0;
      uint64_t single_rays = 0, lane_rays = 0;
      auto lanes = std::make_unique<RayLanes>();
      auto hits = std::make_unique<HitLanes>();
      for (int call = 0; call < 40; ++call) {
        const int n = size(rng);
        std::vector<RayDifferential> ray(static_cast<size_t>(n));
        for (int i = 0; i < n; ++i) {
          ray[size_t(i)] = camera.generate(fx(rng), fy(rng));
          ray[size_t(i)].scale_differentials(0.5);
          lanes->set(i, ray[size_t(i)]);
        }
        geom.intersect_lanes(*lanes, n, *hits);
        // Half the calls record first hits (the renders with AOVs), half do not.
        const bool record = call % 2 == 0;
        FirstHit first[kLanes];
        glm::dvec3 L[kLanes];
        integrator.radiance_lanes(*lanes, *hits, n, cone, L, record ? first : nullptr, lane_rays);
        for (int i = 0; i < n; ++i, ++rays) {
          FirstHit expected_first;
          const glm::dvec3 expected =
              integrator.radiance(ray[size_t(i)], cone, record ? &expected_first : nullptr, single_rays);
          if (!same(expected, L[i]) || (record && !same(expected_first, first[i]))) {
            if (++mismatches <= 5)
              ADD_FAILURE() << name << " " << filter << ": call " << call << " ray " << i << ": one at a time ("
                            << expected.x << ", " << expected.y << ", " << expected.z << "), lanes (" << L[i].x << ", "
                            << L[i].y << ", " << L[i].z << ")";
          }
        }
      }
      EXPECT_EQ(mismatches, 0) << name << " " << filter;
      EXPECT_EQ(single_rays, lane_rays) << name << " " << filter;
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
