// Integrator::radiance_stream: shade() for many rays at once, breadth first (integrator.h).
//
// Each ray's tree of specular branches is unrolled into nodes, level by level: a level's nodes are
// bounced (Integrator::bounce, the same code shade() runs), its diffuse nodes are lit with one
// eval_batch per texture, and the branches of its mirror and glass nodes become the next level, traced
// as one stream. Children always follow their parent in the node array, so one backward pass combines
// them: a Product node takes factor x L of its child, a Sum node 0 + factor x L of each child in branch
// order, exactly the operations shade() performs when its recursion returns.
#include <algorithm>
#include <memory>
#include <vector>

#include "tracer/render/integrator.h"

namespace tt {

struct Integrator::StreamNode {
  Bounce b;
  glm::dvec3 value{0.0};  // final for Black nodes (0, or the background of a miss) and once lit or combined
  int child = -1;         // the node of its first branch; the others follow it
  int depth = 0;
  FirstHit* first = nullptr;
};

namespace {

// Per-thread scratch, kept between calls so a block's walk allocates nothing once warm.
struct StreamScratch {
  std::vector<Ray> rays;
  std::vector<SurfaceHit> hits;
  std::unique_ptr<bool[]> found;
  size_t found_size = 0;
  std::vector<size_t> lit;
  std::vector<Footprint> fps;
  std::vector<glm::dvec3> values;

  bool* found_for(size_t n) {
    if (n > found_size) {
      found = std::make_unique<bool[]>(n);
      found_size = n;
    }
    return found.get();
  }
};

}  // namespace

void Integrator::radiance_stream(const RayDifferential* rays, const SurfaceHit* const* hits, int n, const RayCone& cone,
                                 glm::dvec3* L, FirstHit* const* first, uint64_t& rays_traced) const {
  thread_local std::vector<StreamNode> nodes;
  thread_local StreamScratch x;
  nodes.clear();
  for (int i = 0; i < n; ++i) {
    ++rays_traced;
    StreamNode& s = nodes.emplace_back();
    s.first = first ? first[i] : nullptr;
    if (hits[i]) {
      s.b = bounce(rays[i], cone, *hits[i], 0, 1.0, s.first);
    } else {
      s.value = scene_.film.background;
    }
  }
  for (size_t begin = 0, end = nodes.size(); begin < end; begin = end, end = nodes.size()) {
    // Diffuse nodes: the untextured at once, the textured in one batch per texture (a level nearly
    // always sees one or two), each in its node order.
    x.lit.clear();
    for (size_t k = begin; k < end; ++k) {
      StreamNode& s = nodes[k];
      if (s.b.kind != Bounce::Kind::Diffuse) continue;
      if (s.b.texture < 0) {
        s.value = diffuse(s.b, glm::dvec3(1.0), rays_traced);
      } else {
        x.lit.push_back(k);
      }
    }
    while (!x.lit.empty()) {
      const int tex = nodes[x.lit.front()].b.texture;
      x.fps.clear();
      for (size_t k : x.lit)
        if (nodes[k].b.texture == tex) x.fps.push_back(nodes[k].b.fp);
      x.values.resize(x.fps.size());
      textures_[size_t(tex)]->eval_batch(x.fps.data(), int(x.fps.size()), x.values.data());
      size_t j = 0;
      for (size_t k : x.lit) {
        StreamNode& s = nodes[k];
        if (s.b.texture != tex) continue;
        if (s.first) s.first->record_lookup(textures_[size_t(tex)]->lookup_info(s.b.fp));  // what eval reports
        s.value = diffuse(s.b, x.values[j++], rays_traced);
      }
      x.lit.erase(std::remove_if(x.lit.begin(), x.lit.end(), [&](size_t k) { return nodes[k].b.texture == tex; }),
                  x.lit.end());
    }
    // The next level: every branch of this level, in node and branch order, as one stream.
    x.rays.clear();
    for (size_t k = begin; k < end; ++k) {
      StreamNode& s = nodes[k];
      if (s.b.branches == 0) continue;
      s.child = int(end + x.rays.size());
      for (int j = 0; j < s.b.branches; ++j) x.rays.push_back(s.b.branch[j].ray.ray);
    }
    if (x.rays.empty()) break;
    const size_t m = x.rays.size();
    x.hits.resize(m);
    bool* found = x.found_for(m);
    geometry_.intersect_stream(x.rays.data(), int(m), x.hits.data(), found);
    nodes.reserve(end + m);  // no reallocation below: the parents are read while children are added
    size_t c = 0;
    for (size_t k = begin; k < end; ++k) {
      const StreamNode& parent = nodes[k];
      for (int j = 0; j < parent.b.branches; ++j, ++c) {
        ++rays_traced;
        const Bounce::Branch& br = parent.b.branch[j];
        StreamNode& child = nodes.emplace_back();
        child.depth = parent.depth + 1;
        if (found[c]) {
          child.b = bounce(br.ray, br.cone, x.hits[c], child.depth, br.weight, nullptr);
        } else {
          child.value = scene_.film.background;
        }
      }
    }
  }
  // Children after parents: combine from the last node back.
  for (size_t k = nodes.size(); k-- > 0;) {
    StreamNode& s = nodes[k];
    if (s.b.kind == Bounce::Kind::Product) {
      s.value = s.b.branch[0].factor * nodes[size_t(s.child)].value;
    } else if (s.b.kind == Bounce::Kind::Sum) {
      glm::dvec3 sum(0.0);
      for (int j = 0; j < s.b.branches; ++j) sum += s.b.branch[j].factor * nodes[size_t(s.child + j)].value;
      s.value = sum;
    }
  }
  for (int i = 0; i < n; ++i) L[i] = finite_or_black(nodes[size_t(i)].value);
}

}  // namespace tt
