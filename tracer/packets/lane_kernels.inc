// The lane kernels of lane_kernels.h, written once for every vector width (lane_math.h's kW). Included
// by lane_kernels.cpp, lane_kernels_avx2.cpp and lane_kernels_avx512.cpp inside an anonymous namespace;
// each then lists the four in its Kernels table. Lanes are processed kW at a time up to n rounded up to
// whole vectors (the arrays hold kLanes, a multiple of every kW); the extra lanes compute on whatever
// their slots hold and are never read.

using namespace tt;
using namespace tt::lanes;

static_assert(kW <= kMaxLaneWidth && kLanes % kW == 0);

// Camera::generate's pinhole branch: D = w + sx r + sy u, d = D |D|^-1 (glm::normalize), dd/dx by
// normalized_derivative (ray.h), do/dx = 0; each differential then times `scale`.
void pinhole(const Pinhole& c, const double* x, const double* y, double scale, RayLanes& out) {
  const DV s = splat(scale), zero = splat(0.0) * s;
  for (int g = 0; g < kLanes; g += kW) {
    const DV sx = (load(x + g) * splat(c.two_over_w) - splat(1.0)) * splat(c.aspect) * splat(c.half_h);
    const DV sy = (splat(1.0) - load(y + g) * splat(c.two_over_h)) * splat(c.half_h);
    DV D[3];
    for (int k = 0; k < 3; ++k) D[k] = splat(c.forward[k]) + sx * splat(c.right[k]) + sy * splat(c.up[k]);
    const DV dd = D[0] * D[0] + D[1] * D[1] + D[2] * D[2];
    const DV len = lanes::sqrt(dd), inv = splat(1.0) / len, inv3 = splat(1.0) / (dd * len);
    const DV ddx = D[0] * splat(c.dsdx[0]) + D[1] * splat(c.dsdx[1]) + D[2] * splat(c.dsdx[2]);
    const DV ddy = D[0] * splat(c.dsdy[0]) + D[1] * splat(c.dsdy[1]) + D[2] * splat(c.dsdy[2]);
    for (int k = 0; k < 3; ++k) {
      store(out.o[k] + g, splat(c.eye[k]));
      store(out.d[k] + g, D[k] * inv);
      store(out.dodx[k] + g, zero);
      store(out.dody[k] + g, zero);
      store(out.dddx[k] + g, (splat(c.dsdx[k]) * dd - D[k] * ddx) * inv3 * s);
      store(out.dddy[k] + g, (splat(c.dsdy[k]) * dd - D[k] * ddy) * inv3 * s);
    }
  }
}

// triangle_hit (Moller-Trumbore with s = o - p0, pv = d x e2, qv = s x e1 in glm::cross's order), refine's
// checks for a camera ray (t in (0, 1e300)), finish_lane's edge margin on all three barycentrics (a
// NaN fails and the lane goes to the one-ray code, which is always allowed), then triangle_frame.
void frame(const RayLanes& R, const LaneTriangle* const* tri, const bool* candidate, int n, double edge_margin,
           HitLanes& out, bool* framed) {
  using T = LaneTriangle;
  // One group of kW lanes; `uniform` (a compile-time flag) when they all hit one triangle, as most
  // camera rays' neighbours do, so each field is one broadcast instead of kW loads; `flat` when that
  // triangle's normal differences are +0 (LaneTriangle::flat), so no lane is curved and the normal's
  // derivatives along the edges are +0 without being computed.
  auto group = [&](int g, auto uniform, auto flat) {
    auto at = [g](const double(&a)[kLanes]) { return load(a + g); };
    // A field of the lanes' triangles as one vector, loaded straight from the records: a component of
    // an array member, or a number.
    auto field = [&](auto member, int c) {
      auto value = [&](const T& t) {
        if constexpr (std::is_same_v<decltype(member), double T::*>) {
          return t.*member;
        } else {
          return (t.*member)[c];
        }
      };
      if constexpr (decltype(uniform)::value) return splat(value(*tri[g]));
      DV v;
      for (int k = 0; k < kW; ++k) v[k] = value(*tri[g + k]);
      return v;
    };
    const DV ox = at(R.o[0]), oy = at(R.o[1]), oz = at(R.o[2]), dx = at(R.d[0]), dy = at(R.d[1]), dz = at(R.d[2]);
    const DV sx = ox - field(&T::p0, 0), sy = oy - field(&T::p0, 1), sz = oz - field(&T::p0, 2);
    const DV ax = field(&T::e1, 0), ay = field(&T::e1, 1), az = field(&T::e1, 2), bx = field(&T::e2, 0),
             by = field(&T::e2, 1), bz = field(&T::e2, 2);
    const DV pvx = dy * bz - by * dz, pvy = dz * bx - bz * dx, pvz = dx * by - bx * dy;
    const DV det = ax * pvx + ay * pvy + az * pvz;
    const DV inv = splat(1.0) / det;
    const DV b1 = (sx * pvx + sy * pvy + sz * pvz) * inv;
    const DV qvx = sy * az - ay * sz, qvy = sz * ax - az * sx, qvz = sx * ay - ax * sy;
    const DV b2 = (dx * qvx + dy * qvy + dz * qvz) * inv;
    const DV t = (bx * qvx + by * qvy + bz * qvz) * inv;
    const DV b0 = splat(1.0) - b1 - b2;
    const DV margin = splat(edge_margin);
    store_mask(framed + g, load_mask(candidate + g) & (det != splat(0.0)) & finite(det) & finite(t) & (t > splat(0.0)) &
                               (t < splat(1e300)) & (b0 > margin) & (b1 > margin) & (b2 > margin));
    store(out.t + g, t);
    store(out.p[0] + g, ox + t * dx);
    store(out.p[1] + g, oy + t * dy);
    store(out.p[2] + g, oz + t * dz);
    // The interpolated normal where the mesh has normals and they do not cancel, else the geometric one;
    // a flat triangle's stored unit normal instead (then the normal's derivatives are +0).
    DV N[3], dN1[3], dN2[3], gn[3], ns[3], nn{}, len{};
    for (int k = 0; k < 3; ++k) gn[k] = field(&T::ng, k);
    if constexpr (decltype(flat)::value) {
      for (int k = 0; k < 3; ++k) ns[k] = field(&T::ns, k);
    } else {
      DV Ni[3];
      for (int k = 0; k < 3; ++k) Ni[k] = b0 * field(&T::n0, k) + b1 * field(&T::n1, k) + b2 * field(&T::n2, k);
      const MV interpolated = Ni[0] * Ni[0] + Ni[1] * Ni[1] + Ni[2] * Ni[2] > splat(0.0);
      for (int k = 0; k < 3; ++k) {
        N[k] = select(interpolated, Ni[k], gn[k]);
        dN1[k] = select(interpolated, field(&T::n1, k) - field(&T::n0, k), splat(0.0));
        dN2[k] = select(interpolated, field(&T::n2, k) - field(&T::n0, k), splat(0.0));
      }
      nn = N[0] * N[0] + N[1] * N[1] + N[2] * N[2];
      len = lanes::sqrt(nn);
      const DV inv_len = splat(1.0) / len;
      MV flat_lane;  // (a group of several triangles may mix flat and curved ones)
      for (int k = 0; k < kW; ++k) flat_lane[k] = -int64_t(tri[g + k]->flat);
      for (int k = 0; k < 3; ++k) ns[k] = select(flat_lane, field(&T::ns, k), N[k] * inv_len);
    }
    const MV flip = ns[0] * gn[0] + ns[1] * gn[1] + ns[2] * gn[2] < splat(0.0);
    const DV z = splat(0.0);
    MV curved{};
    DV d1 = z, d2 = z, inv3 = z;
    if constexpr (!decltype(flat)::value) {
      curved = (dN1[0] != z) | (dN1[1] != z) | (dN1[2] != z) | (dN2[0] != z) | (dN2[1] != z) | (dN2[2] != z);
      d1 = N[0] * dN1[0] + N[1] * dN1[1] + N[2] * dN1[2];
      d2 = N[0] * dN2[0] + N[1] * dN2[1] + N[2] * dN2[2];
      inv3 = splat(1.0) / (nn * len);
    }
    MV uv_valid;
    for (int k = 0; k < kW; ++k) uv_valid[k] = -int64_t(tri[g + k]->uv_valid);
    for (int k = 0; k < 3; ++k) {
      store(out.ns[k] + g, ns[k]);
      store(out.ng[k] + g, select(flip, -gn[k], gn[k]));
      store(out.dpdu[k] + g, field(&T::dpdu, k));
      store(out.dpdv[k] + g, field(&T::dpdv, k));
      DV db1 = z, db2 = z;  // flat: dN1 = dN2 = +0 and not curved
      if constexpr (!decltype(flat)::value) {
        db1 = select(curved, (dN1[k] * nn - N[k] * d1) * inv3, dN1[k]);
        db2 = select(curved, (dN2[k] * nn - N[k] * d2) * inv3, dN2[k]);
      }
      store(out.dndu[k] + g, select(uv_valid, field(&T::b1u, 0) * db1 + field(&T::b2u, 0) * db2, db1));
      store(out.dndv[k] + g, select(uv_valid, field(&T::b1v, 0) * db1 + field(&T::b2v, 0) * db2, db2));
    }
    for (int k = 0; k < 2; ++k)
      store(out.uv[k] + g, b0 * field(&T::t0, k) + b1 * field(&T::t1, k) + b2 * field(&T::t2, k));
  };
  for (int g = 0; g < n; g += kW) {
    bool same = true;
    for (int k = 1; k < kW; ++k) same = same && tri[g + k] == tri[g];
    if (same && tri[g]->flat) {
      group(g, std::true_type{}, std::true_type{});
    } else if (same) {
      group(g, std::true_type{}, std::false_type{});
    } else {
      group(g, std::false_type{}, std::false_type{});
    }
  }
}

// compute_differentials and hit_footprint (surface_hit.cpp) with every early return a flag: the valid
// lanes compute what the one-ray code computes, the others take its fallback J = identity.
void footprints(const RayLanes& r, const HitLanes& h, int n, double (*fdx)[kLanes], double (*fdy)[kLanes]) {
  for (int g = 0; g < n; g += kW) {
    auto at = [g](const double(&a)[kLanes]) { return load(a + g); };
    const DV dx = at(r.d[0]), dy = at(r.d[1]), dz = at(r.d[2]);
    const DV nx = at(h.ng[0]), ny = at(h.ng[1]), nz = at(h.ng[2]), t = at(h.t);
    const DV nd = nx * dx + ny * dy + nz * dz;
    MV ok = lanes::abs(nd) >= splat(kGrazingCos);
    const DV inv_nd = splat(1.0) / nd;
    // transfer(): moved = do/dx + t dd/dx, dt/dx = -(n . moved) / (n . d), dp/dx = moved + dt/dx d.
    const DV mx = at(r.dodx[0]) + t * at(r.dddx[0]), my = at(r.dodx[1]) + t * at(r.dddx[1]),
             mz = at(r.dodx[2]) + t * at(r.dddx[2]);
    const DV tx = -(nx * mx + ny * my + nz * mz) * inv_nd;
    const DV px = mx + tx * dx, py = my + tx * dy, pz = mz + tx * dz;
    const DV ux = at(r.dody[0]) + t * at(r.dddy[0]), uy = at(r.dody[1]) + t * at(r.dddy[1]),
             uz = at(r.dody[2]) + t * at(r.dddy[2]);
    const DV ty = -(nx * ux + ny * uy + nz * uz) * inv_nd;
    const DV qx = ux + ty * dx, qy = uy + ty * dy, qz = uz + ty * dz;
    ok &= finite3(px, py, pz) & finite3(qx, qy, qz);
    // TangentToUv: the normal equations of [dp/du dp/dv].
    const DV au = at(h.dpdu[0]), av = at(h.dpdu[1]), aw = at(h.dpdu[2]);
    const DV bu = at(h.dpdv[0]), bv = at(h.dpdv[1]), bw = at(h.dpdv[2]);
    const DV a = au * au + av * av + aw * aw, b = au * bu + av * bv + aw * bw, c = bu * bu + bv * bv + bw * bw;
    const DV det = a * c - b * b, inv_det = splat(1.0) / det;
    ok &= (a > splat(0.0)) & (c > splat(0.0)) & (det > splat(kSingular) * a * c);
    const DV rux = au * px + av * py + aw * pz, rvx = bu * px + bv * py + bw * pz;
    const DV ruy = au * qx + av * qy + aw * qz, rvy = bu * qx + bv * qy + bw * qz;
    const DV sxu = (c * rux - b * rvx) * inv_det, sxv = (a * rvx - b * rux) * inv_det;
    const DV syu = (c * ruy - b * rvy) * inv_det, syv = (a * rvy - b * ruy) * inv_det;
    const DV cap = splat(kMaxJacobian);
    auto bounded = [&](DV v) { return finite(v) & (lanes::abs(v) <= cap); };
    ok &= bounded(sxu) & bounded(sxv) & bounded(syu) & bounded(syv);
    // The shading normal's change must be finite too (compute_differentials' last check).
    for (int k = 0; k < 3; ++k)
      ok &= finite(at(h.dndu[k]) * sxu + at(h.dndv[k]) * sxv) & finite(at(h.dndu[k]) * syu + at(h.dndv[k]) * syv);
    const MV uv = load_mask(h.uv_valid + g);
    const DV zero = splat(0.0), one = splat(1.0);
    store(fdx[0] + g, select(ok, select(uv, sxu, zero), one));
    store(fdx[1] + g, select(ok, select(uv, sxv, zero), zero));
    store(fdy[0] + g, select(ok, select(uv, syu, zero), zero));
    store(fdy[1] + g, select(ok, select(uv, syv, zero), one));
  }
}

// SampleRng's state mix64(mix64(seed ^ (x | y << 32)) ^ s) and its next() twice, kW lanes at a time.
// Only where AVX-512DQ multiplies 64-bit lanes: AVX2 and SSE2 emulate each multiply with three 32-bit
// ones and shifts, which measured slower than the scalar hash (docs/simd.md), so their tables leave it out.
#if defined(__AVX512DQ__)
#define TT_LANE_JITTER jitter
void jitter(uint64_t seed, const int* x, const int* y, int s, double* u0, double* u1) {
  for (int g = 0; g < kLanes; g += kW) {
    UV key;
    for (int k = 0; k < kW; ++k) key[k] = uint64_t(uint32_t(x[g + k])) | uint64_t(uint32_t(y[g + k])) << 32;
    UV state = lanes::mix64(lanes::mix64(splat_u(seed) ^ key) ^ splat_u(uint64_t(s)));
    state = lanes::mix64(state);
    store(u0 + g, unit_from_bits(state));
    state = lanes::mix64(state);
    store(u1 + g, unit_from_bits(state));
  }
}
#else
#define TT_LANE_JITTER nullptr
#endif
