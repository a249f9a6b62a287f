#pragma once
// The filter interface: one footprint in, one linear RGBA colour out.
//
// A filter is made for one texture with its options (texture/filters/filter_options.h) and is immutable
// afterwards, so one filter serves any number of threads. `lookup` may fill a LookupStats with what it
// did: the continuous level it chose, the levels it read with their weights, and the texels it read.
// Passing nullptr costs one predictable branch per texel group.
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "texture/core/footprint.h"
#include "texture/core/simd_path.h"
#include "texture/filters/batch_plan.h"
#include "texture/filters/filter_options.h"
#include "texture/image/image.h"

namespace tt {

// One level read by a lookup. For a rip-map, `level` is the u index and `level_v` the v index.
struct LevelWeight {
  int level = 0;
  int level_v = -1;  // -1: a pyramid level, not a rip-map image
  double weight = 0.0;
};

struct LookupStats {
  double lod = std::numeric_limits<double>::quiet_NaN();  // NaN: the filter has no level
  std::vector<LevelWeight> levels;
  long long texels = 0;
  // Counting mode only (counted_lookup, texture/measure/counted_lookup.h): texel and table-node reads seen by
  // Image::fetch / PrefixTable::node, and the distinct 64-byte cache lines they fall in. -1: not counted.
  long long reads = -1;
  long long cache_lines = -1;

  void add_level(int level, double weight) { levels.push_back({level, -1, weight}); }
};

class TextureFilter {
 public:
  virtual ~TextureFilter() = default;

  virtual Texel lookup(const Footprint& fp, LookupStats* stats = nullptr) const = 0;
  // out[i] = lookup(fps[i]) for every i (within the bounds texture/batch/batch_lookup.h states), through
  // batch_plan(path) where the filter has one, else through lookup. No LookupStats. out.size() must equal
  // fps.size(), and `path` must be one the CPU has (else Error).
  void lookup_batch(std::span<const Footprint> fps, std::span<Texel> out, SimdPath path = active_simd_path()) const;
  // The plan lookup_batch follows for `path`, its decisions made once; nullptr where the filter has no
  // kernel for it (the default). Filters with SIMD kernels override this, in their own files.
  virtual std::unique_ptr<const BatchPlan> batch_plan(SimdPath path) const;
  // Whether lookup_batch gives lookup's bits (texture/batch/batch_lookup.h: all but sat's kernel).
  virtual bool batch_bits_exact() const { return true; }
  virtual std::string_view name() const = 0;
  // Bytes of the structure the filter reads (the base texture alone, the pyramid, the tables ...).
  virtual size_t bytes() const = 0;
  // Whether every read goes through Image::fetch or PrefixTable::node, so counted_lookup sees it (the
  // OIIO filters read through OIIO's own cache).
  virtual bool counts_reads() const { return true; }
};

}  // namespace tt
