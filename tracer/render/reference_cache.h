#pragma once
// High-sample references are expensive and reused by every comparison, test and sweep, so they are kept
// under a cache folder (out/refs/ by default), named by the scene's stem and a key.
//
// The key is a 64-bit FNV-1a hash over everything the image depends on: the bytes of the scene file and
// of every file it reads (image textures, OBJ and glTF models; the decoded texels of images embedded in a
// model), the resolution, the sample count, the seed, the pixel filter when it is not the box,
// and a version of the reference rules (bumped when the renderer's reference changes). A changed input
// gives a different key, so a stale reference is never reused; old entries are simply left behind.
#include <optional>
#include <string>

#include "tracer/render/render.h"
#include "tracer/scene/scene_description.h"

namespace tt {

// The cache file for this scene and these options, e.g. out/refs/checker-plane-0123456789abcdef.exr.
std::string reference_cache_path(const std::string& cache_dir, const SceneDescription& scene, const RenderOptions& opt);

// The cached reference if it exists and has the expected size and channels.
std::optional<OutputImage> read_cached_reference(const std::string& path, const RenderOptions& opt,
                                                 const std::vector<std::string>& channels);

}  // namespace tt
