#include "texture/filters/filter_registry.h"

#include "texture/filters/aniso_filter.h"
#include "texture/filters/basic_filters.h"
#include "texture/core/error.h"
#include "texture/filters/oiio_filter.h"
#include "texture/filters/ewa_filter.h"
#include "texture/filters/reference_filter.h"
#include "texture/filters/ripmap_filter.h"
#include "texture/filters/sat_filter.h"
#include "texture/filters/sat_tent_filter.h"

namespace tt {
namespace {

template <auto Mode>
FilterEntry oiio_entry(std::string summary) {
  return {std::string(OiioFilter::name_of(Mode)), std::move(summary), true,
          [](TexturePtr t, const FilterOptions& o) -> std::unique_ptr<TextureFilter> {
            return std::make_unique<OiioFilter>(std::move(t), o, Mode);
          }};
}

template <class F>
FilterEntry entry(std::string summary, bool non_negative) {
  return {std::string(F::kName), std::move(summary), non_negative,
          [](TexturePtr t, const FilterOptions& o) -> std::unique_ptr<TextureFilter> {
            return std::make_unique<F>(std::move(t), o);
          }};
}

}  // namespace

const std::vector<FilterEntry>& filter_catalog() {
  static const std::vector<FilterEntry> catalog = {
      entry<PointFilter>("nearest level-0 texel", true),
      entry<BilinearFilter>("bilinear at level 0", true),
      entry<MipNearestFilter>("nearest MIP level, bilinear inside it", true),
      entry<TrilinearFilter>("two MIP levels blended by lod (Williams 1983)", true),
      entry<AnisoFilter>("N trilinear probes along the major axis, N <= max_aniso (GPU rule)", true),
      entry<EwaFilter>("elliptical weighted average, Gaussian, anisotropy-clamped (Greene-Heckbert)", true),
      entry<RipMapFilter>("per-axis levels from the axis-aligned extents, 4 images blended", true),
      entry<SatFilter>("box over the bounding rectangle, summed-area table (Crow 1984), exact sums", true),
      entry<SatTentFilter>("tent over the bounding rectangle, second-order table (Heckbert 1986)", true),
      entry<ReferenceFilter>("footprint parallelogram integrated at level 0 (ground truth)", true),
      oiio_entry<OiioFilter::Mode::Trilinear>("the peer: OpenImageIO TextureSystem, trilinear"),
      oiio_entry<OiioFilter::Mode::Aniso>("the peer: OpenImageIO TextureSystem, anisotropic (max_aniso)"),
  };
  return catalog;
}

std::string filter_names() {
  std::string s;
  for (const FilterEntry& e : filter_catalog()) s += (s.empty() ? "" : ", ") + e.name;
  return s;
}

void require_filter_name(std::string_view name) {
  for (const FilterEntry& e : filter_catalog())
    if (e.name == name) return;
  throw Error("unknown filter '" + std::string(name) + "' (valid: " + filter_names() + ")");
}

std::unique_ptr<TextureFilter> make_filter(std::string_view name, TexturePtr tex, const FilterOptions& opt) {
  for (const FilterEntry& e : filter_catalog())
    if (e.name == name) return e.make(std::move(tex), opt);
  require_filter_name(name);  // throws
  return nullptr;
}

}  // namespace tt
