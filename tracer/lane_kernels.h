#pragma once
// The packet path's lane loops (ray_lanes.h) as kernels over plain arrays: the pinhole camera, the
// refinement and frame of triangle hits, and the hits' footprints. Each repeats the one-ray code's
// double operations in its order (Camera::generate, EmbreeScene's triangle_hit and triangle_frame,
// compute_differentials with hit_footprint), every early return turned into a per-lane flag, so each
// lane has the one-ray bits. The same source (lane_kernels.inc) is built for baseline x86-64 (two
// doubles a vector) and for AVX2 (four); kernels() picks by the CPU (texture/batch_lookup.h's
// active_simd_path(), so TT_SIMD=scalar forces the baseline build). Both give the same bits.
#include "tracer/ray_lanes.h"

namespace tt::lanes {

// What the pinhole camera needs (camera.h), as plain numbers.
struct Pinhole {
  double width, height, aspect, half_h;
  double eye[3], forward[3], right[3], up[3], dsdx[3], dsdy[3];
};

// The triangle each lane hit (zeros where a lane is no candidate), gathered from the mesh: its first
// vertex, TriangleBasis, vertex normals and uvs (zeros when the mesh has none).
struct Triangles {
  alignas(64) double p0[3][kLanes], e1[3][kLanes], e2[3][kLanes];
  alignas(64) double ng[3][kLanes], dpdu[3][kLanes], dpdv[3][kLanes];
  alignas(64) double n0[3][kLanes], n1[3][kLanes], n2[3][kLanes];
  alignas(64) double t0[2][kLanes], t1[2][kLanes], t2[2][kLanes];
  alignas(64) double b1u[kLanes], b2u[kLanes], b1v[kLanes], b2v[kLanes];
  bool uv_valid[kLanes], candidate[kLanes];
};

struct Kernels {
  // Camera::generate for a pinhole at film points (x[i], y[i]), i < kLanes, differentials times `scale`.
  void (*pinhole)(const Pinhole& cam, const double* x, const double* y, double scale, RayLanes& out);
  // Moller-Trumbore and triangle_frame for lanes i < n, into out's Frame arrays; framed[i] (i below n
  // rounded up to whole vectors) when the lane is a candidate and passes refine's checks with all three
  // barycentrics above edge_margin.
  void (*frame)(const RayLanes& rays, const Triangles& tri, int n, double edge_margin, HitLanes& out, bool* framed);
  // The footprint's J of each lane i < n: compute_differentials then hit_footprint.
  void (*footprints)(const RayLanes& rays, const HitLanes& hits, int n, double (*dx)[kLanes], double (*dy)[kLanes]);
};

const Kernels& kernels();

extern const Kernels kBaselineKernels;
extern const Kernels kAvx2Kernels;  // only where the build has it (TT_X86_LANES)

}  // namespace tt::lanes
