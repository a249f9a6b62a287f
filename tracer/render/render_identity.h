#pragma once
// What identifies a render, written into the header of every part made with `tracer render --crop` and
// compared by `tracer merge`: two windows may only be assembled into one image when they are pieces of
// the same render. A pixel's value depends only on (seed, x, y, sample) and on these fields, so parts that
// agree on all of them are exactly the pixels the full render would have made.
//
// Each field is one EXR string attribute named "tracer:<field>":
//   scene       FNV-1a of the scene file and every file it reads (input_hash.h; the reference cache's key)
//   resolution  the full image, "WxH" (the EXR display window says the same; merge checks both)
//   spp, seed, filter, footprint, reference ("1"/"0"), samples (jittered/centred; the reference's are
//   always jittered), max_aniso, ewa_alpha, ewa_radius (as resolved), pixel_filter
//   mip_filters each texture's pyramid low-pass filter after --mip-filter, comma-separated in scene order
//   texel_format  the levels' storage (--texel-format: half and srgb8 round texels; the layout is not
//               recorded, as tiled levels give the row-major pixels bit for bit)
//   max_depth   the scene's recursion limit
//   channels    the channel list in output order, comma-separated
// The tracer binary itself is not part of it: parts from different builds of the renderer are only
// identical if the builds are (the distributed bench keys its tasks by the binary's hash for that).
#include <string>
#include <utility>
#include <vector>

#include "tracer/render/render.h"
#include "tracer/scene/scene_description.h"

namespace tt {

inline constexpr const char* kIdentityPrefix = "tracer:";

// The fields above, in that order, named with kIdentityPrefix. Reads the scene's input files to hash them.
std::vector<std::pair<std::string, std::string>> render_identity(const SceneDescription& scene,
                                                                 const RenderOptions& opt);

}  // namespace tt
