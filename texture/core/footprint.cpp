#include "texture/core/footprint.h"

namespace tt {

Footprint FootprintColumns::operator[](size_t i) const {
  return {{u[i], v[i]}, {dudx[i], dvdx[i]}, {dudy[i], dvdy[i]}};
}

FootprintColumns FootprintColumns::from(size_t offset) const {
  return {u + offset, v + offset, dudx + offset, dvdx + offset, dudy + offset, dvdy + offset};
}

}  // namespace tt
