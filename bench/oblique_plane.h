#pragma once
// An oblique view of a textured ground plane, computed analytically: for each pixel of a pinhole camera
// the uv where its centre ray meets the plane z = 0, and the exact Jacobian J = d(uv)/d(pixel). Shared by
// the picture tool (bench/oblique_view.cpp) and the filter benchmark (the receding-plane footprints), so
// both measure the filters on the same footprints without the renderer.
//
// Camera at height 1 above the plane, looking along +y, pitched down by `pitch`; horizontal field of view
// `fov`; the texture repeats every `period` units of the plane. With ray direction d(px, py) =
// F + a R + b U (a = (px + 1/2 - W/2) / f, b = -(py + 1/2 - H/2) / f, f = W / (2 tan(fov / 2))), the hit
// is P = C + t d with t = -1 / d_z (C at height 1), so by the product rule
//   dP/dp = t dd/dp + (dt/dp) d,   dt/dp = (dd_z/dp) / d_z^2   (p = px or py; dd/dpx = R / f,
//   dd/dpy = -U / f), and uv = P.xy / period. Pixels above the horizon have no footprint.
#include <cmath>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "texture/core/footprint.h"

namespace tt::bench {

struct ObliqueView {
  int width = 256;
  int height = 160;
  double pitch = 0.30;  // radians below the horizon (~17 degrees)
  double fov = 1.05;    // radians, horizontal (~60 degrees)
  double period = 1.5;  // plane units per texture period

  // The pixel's footprint, or nothing above the horizon (and within a sliver of it, where t explodes).
  std::optional<Footprint> footprint(int px, int py) const {
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    const glm::dvec3 F(0.0, cp, -sp), R(1.0, 0.0, 0.0), U(0.0, sp, cp);  // forward, right, up
    const double f = width / (2.0 * std::tan(0.5 * fov));
    const double a = (px + 0.5 - 0.5 * width) / f, b = -(py + 0.5 - 0.5 * height) / f;
    const glm::dvec3 d = F + a * R + b * U;
    if (d.z > -1e-3) return std::nullopt;
    const double t = -1.0 / d.z;
    const glm::dvec3 P = glm::dvec3(0.0, 0.0, 1.0) + t * d;
    const glm::dvec3 ddx = R / f, ddy = -U / f;
    const glm::dvec3 dPx = t * ddx + (ddx.z / (d.z * d.z)) * d;
    const glm::dvec3 dPy = t * ddy + (ddy.z / (d.z * d.z)) * d;
    return Footprint{{P.x / period, P.y / period}, {dPx.x / period, dPx.y / period}, {dPy.x / period, dPy.y / period}};
  }

  // Every footprint in scan order (pixels above the horizon skipped).
  std::vector<Footprint> scan() const {
    std::vector<Footprint> out;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        if (auto fp = footprint(x, y)) out.push_back(*fp);
    return out;
  }
};

}  // namespace tt::bench
