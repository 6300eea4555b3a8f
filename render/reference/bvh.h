#pragma once
// A bounding volume hierarchy over triangles: binned SAH, built once, stored as a flat node
// array (a node's two children are adjacent), traversed with a fixed-size stack.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "reference/ray.h"

namespace hatchlight::reference {

class Bvh {
 public:
  explicit Bvh(std::span<const Triangle> triangles);

  // The nearest hit in (t_min, t_max); Hit::triangle indexes the span given to the constructor.
  Hit closest_hit(const Ray& ray) const;
  // Whether anything is hit in (t_min, t_max): stops at the first triangle found.
  bool any_hit(const Ray& ray) const;
  // The same, counting only the hits `accept(triangle, barycentric)` takes (a sprite's opaque
  // texels, sprite_cutouts.h); the others are passed through.
  using AcceptHit = std::function<bool(uint32_t triangle, const glm::vec3& barycentric)>;
  Hit closest_hit(const Ray& ray, const AcceptHit& accept) const;
  bool any_hit(const Ray& ray, const AcceptHit& accept) const;

  std::size_t triangle_count() const { return triangles_.size(); }
  std::size_t node_count() const { return nodes_.size(); }

 private:
  struct Node {
    glm::vec3 min_m{0.0f};
    uint32_t first = 0;  // leaf: first triangle in triangles_; interior: left child (right = +1)
    glm::vec3 max_m{0.0f};
    uint32_t count = 0;  // leaf: triangle count (> 0); interior: 0
  };
  struct BuildItem;

  void build(std::vector<BuildItem>& items);
  template <bool kStopAtFirst>
  Hit traverse(const Ray& ray, const AcceptHit* accept) const;

  std::vector<Node> nodes_;
  std::vector<Triangle> triangles_;       // in leaf order
  std::vector<uint32_t> original_index_;  // leaf order → constructor order
};

}  // namespace hatchlight::reference
