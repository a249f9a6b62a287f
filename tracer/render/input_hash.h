#pragma once
// A 64-bit FNV-1a hash of what a render reads: the one key both the reference cache (reference_cache.h)
// and the identity of a cropped render's parts (render_identity.h) are built from, so the two never
// disagree about what counts as "the same scene".
//
// FNV-1a is not cryptographic; it only has to make an accidental match of two different inputs unlikely
// (2^-64 per pair), and it is the same on every machine, so keys made on different hosts agree.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tracer/scene/scene_description.h"

namespace tt {

struct Fnv1a {
  uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* p, size_t n);
  // The text and a terminating NUL, so "ab" + "c" differs from "a" + "bc".
  void text(const std::string& s);
  // The path as given, then the file's bytes; throws tt::Error naming the path when it cannot be read.
  void file(const std::string& path);
  std::string hex() const;  // 16 lower-case hex digits
};

// Adds every input of the scene: the scene file's bytes, then the decoded texels of images embedded in a
// model (they have no file of their own), then each image texture and model file, sorted and unique so
// declaration order does not matter. Paths are hashed as the scene names them (textures and models are
// absolute; the scene file is as given on the command line).
void hash_scene_inputs(Fnv1a& f, const SceneDescription& scene);

}  // namespace tt
