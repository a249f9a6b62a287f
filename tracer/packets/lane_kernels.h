#pragma once
// The packet path's lane loops (ray_lanes.h) as kernels over plain arrays: the pixel samples' jitter, the
// pinhole camera, the refinement and frame of triangle hits, and the hits' footprints. Each repeats the
// one-ray code's operations in its order (SampleRng, Camera::generate, EmbreeScene's triangle_hit and
// triangle_frame, compute_differentials with hit_footprint), every early return turned into a per-lane
// flag, so each lane has the one-ray bits. The same source (lane_kernels.inc) is built for baseline
// x86-64 (two doubles a vector), for AVX2 (four) and for AVX-512 (eight); kernels() picks by the CPU
// (texture/core/simd_path.h's active_simd_path(), so TT_SIMD=scalar or avx2 forces a narrower build). All
// give the same bits; tests/CMakeLists.txt runs the lane tests under each.
#include "tracer/packets/ray_lanes.h"

namespace tt::lanes {

// What the pinhole camera needs (camera.h), as plain numbers.
struct Pinhole {
  double two_over_w, two_over_h, aspect, half_h;
  double eye[3], forward[3], right[3], up[3], dsdx[3], dsdy[3];
};

// What the frame kernel reads of a triangle, in one record (EmbreeScene keeps one per triangle that has
// a stored TriangleBasis): its first vertex, the basis, the vertex normals and uvs (zeros when the mesh
// has none).
struct LaneTriangle {
  double p0[3], e1[3], e2[3], ng[3], dpdu[3], dpdv[3];
  double n0[3], n1[3], n2[3];
  double t0[2], t1[2], t2[2];
  double b1u, b2u, b1v, b2v;
  double ns[3];  // the shading normal where flat
  bool uv_valid;
  bool flat;  // n1 - n0 and n2 - n0 are +0 in every component (the frame's normal derivatives are +0 and
              // its shading normal is ns; EmbreeScene's TriangleBasis::flat)
};

struct Kernels {
  // Camera::generate for a pinhole at film points (x[i], y[i]), i < kLanes, differentials times `scale`.
  void (*pinhole)(const Pinhole& cam, const double* x, const double* y, double scale, RayLanes& out);
  // Moller-Trumbore and triangle_frame for lanes i < n against tri[i], into out's Frame arrays;
  // framed[i] (i below n rounded up to whole vectors; tri[] and candidate[] that long) when candidate[i]
  // and the lane passes refine's checks with all three barycentrics above edge_margin.
  void (*frame)(const RayLanes& rays, const LaneTriangle* const* tri, const bool* candidate, int n, double edge_margin,
                HitLanes& out, bool* framed);
  // The footprint's J of each lane i < n: compute_differentials then hit_footprint.
  void (*footprints)(const RayLanes& rays, const HitLanes& hits, int n, double (*dx)[kLanes], double (*dy)[kLanes]);
  // The first two numbers of SampleRng(Premixed{seed}, x[i], y[i], s) (sampling.h) for every lane
  // i < kLanes, into u0[i] and u1[i]. Null in the builds without 64-bit vector multiplies (the caller
  // then hashes lane by lane).
  void (*jitter)(uint64_t seed, const int* x, const int* y, int s, double* u0, double* u1);
};

const Kernels& kernels();

extern const Kernels kBaselineKernels;
extern const Kernels kAvx2Kernels;  // these two only where the build has them (TT_X86_LANES)
extern const Kernels kAvx512Kernels;

}  // namespace tt::lanes
