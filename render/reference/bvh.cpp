#include "reference/bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "reference/ray_triangle.h"

namespace hatchlight::reference {
namespace {

// Leaves hold at most this many triangles unless their centroids cannot be separated
// (duplicates): a split then gains nothing.
constexpr uint32_t kMaxLeafTriangles = 4;
// Up to this many, a leaf is kept when the SAH says splitting costs more than it saves.
constexpr uint32_t kMaxSahLeafTriangles = 16;
constexpr int kSahBinCount = 16;
// Traversal cost relative to one triangle test, in the surface area heuristic.
constexpr float kTraversalCost = 1.0f;
// The traversal stack holds at most one entry per level; the build stops splitting here.
constexpr int kMaxDepth = 60;
constexpr int kStackSize = kMaxDepth + 4;
// Slab exits are widened by 2·gamma(3) so a box is never missed through rounding
// (Pharr, Jakob, Humphreys: PBRT 3, 3.9.2).
constexpr float kSlabExitWidening = 1.0f + 2.0f * 3.0f * 0.5f * 1.1920929e-7f;

struct Box {
  glm::vec3 min_m{std::numeric_limits<float>::max()};
  glm::vec3 max_m{-std::numeric_limits<float>::max()};
  void expand(const glm::vec3& p) {
    min_m = glm::min(min_m, p);
    max_m = glm::max(max_m, p);
  }
  void expand(const Box& other) {
    min_m = glm::min(min_m, other.min_m);
    max_m = glm::max(max_m, other.max_m);
  }
  bool empty() const { return min_m.x > max_m.x; }
  float half_area() const {
    if (empty()) return 0.0f;
    glm::vec3 e = max_m - min_m;
    return e.x * e.y + e.y * e.z + e.z * e.x;
  }
};

Box triangle_box(const Triangle& t) {
  Box box;
  box.expand(t.a);
  box.expand(t.b);
  box.expand(t.c);
  return box;
}

// 1/d with zeros replaced by a huge finite value of the same sign, so slab products are
// never 0·∞ = NaN.
glm::vec3 safe_inverse(const glm::vec3& d) {
  glm::vec3 inverse;
  for (int axis = 0; axis < 3; ++axis) {
    float component = std::abs(d[axis]) > 1e-30f ? d[axis] : std::copysign(1e-30f, d[axis]);
    inverse[axis] = 1.0f / component;
  }
  return inverse;
}

// Entry distance of the ray into the box, or +inf when it misses within (t_min, t_max).
float slab_entry(const glm::vec3& min_m, const glm::vec3& max_m, const glm::vec3& origin,
                 const glm::vec3& inverse_direction, float t_min, float t_max) {
  const glm::vec3 t0 = (min_m - origin) * inverse_direction;
  const glm::vec3 t1 = (max_m - origin) * inverse_direction;
  const glm::vec3 near = glm::min(t0, t1), far = glm::max(t0, t1) * kSlabExitWidening;
  const float entry = std::max({t_min, near.x, near.y, near.z});
  const float exit = std::min({t_max, far.x, far.y, far.z});
  return entry <= exit ? entry : std::numeric_limits<float>::infinity();
}

}  // namespace

struct Bvh::BuildItem {
  Box box;
  glm::vec3 centroid{0.0f};
  uint32_t triangle = 0;
};

Bvh::Bvh(std::span<const Triangle> triangles) {
  std::vector<BuildItem> items(triangles.size());
  for (uint32_t i = 0; i < triangles.size(); ++i) {
    items[i].box = triangle_box(triangles[i]);
    items[i].centroid = 0.5f * (items[i].box.min_m + items[i].box.max_m);
    items[i].triangle = i;
  }
  build(items);
  triangles_.reserve(items.size());
  original_index_.reserve(items.size());
  for (const BuildItem& item : items) {
    triangles_.push_back(triangles[item.triangle]);
    original_index_.push_back(item.triangle);
  }
}

void Bvh::build(std::vector<BuildItem>& items) {
  struct Pending {
    uint32_t node, begin, end;
    int depth;
  };
  nodes_.clear();
  nodes_.reserve(std::max<size_t>(1, 2 * items.size()));
  nodes_.push_back(Node{});
  std::vector<Pending> pending{{0, 0, uint32_t(items.size()), 0}};
  while (!pending.empty()) {
    const Pending task = pending.back();
    pending.pop_back();
    Box bounds, centroid_bounds;
    for (uint32_t i = task.begin; i < task.end; ++i) {
      bounds.expand(items[i].box);
      centroid_bounds.expand(items[i].centroid);
    }
    Node& node = nodes_[task.node];
    node.min_m = bounds.empty() ? glm::vec3(0.0f) : bounds.min_m;
    node.max_m = bounds.empty() ? glm::vec3(0.0f) : bounds.max_m;
    node.first = task.begin;
    node.count = task.end - task.begin;
    if (node.count <= kMaxLeafTriangles || task.depth >= kMaxDepth) continue;

    // Binned SAH over each axis on which the centroids spread.
    float best_cost = std::numeric_limits<float>::infinity();
    int best_axis = -1, best_split = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const float lo = centroid_bounds.min_m[axis], hi = centroid_bounds.max_m[axis];
      if (!(hi > lo)) continue;
      const float bins_per_m = float(kSahBinCount) / (hi - lo);
      std::array<Box, kSahBinCount> bin_box{};
      std::array<uint32_t, kSahBinCount> bin_count{};
      for (uint32_t i = task.begin; i < task.end; ++i) {
        int bin = std::min(kSahBinCount - 1, int((items[i].centroid[axis] - lo) * bins_per_m));
        bin_box[bin].expand(items[i].box);
        ++bin_count[bin];
      }
      std::array<float, kSahBinCount> right_area{};
      std::array<uint32_t, kSahBinCount> right_count{};
      Box right;
      uint32_t count = 0;
      for (int bin = kSahBinCount - 1; bin > 0; --bin) {
        right.expand(bin_box[bin]);
        count += bin_count[bin];
        right_area[bin] = right.half_area();
        right_count[bin] = count;
      }
      Box left;
      count = 0;
      for (int split = 1; split < kSahBinCount; ++split) {
        left.expand(bin_box[split - 1]);
        count += bin_count[split - 1];
        const float cost =
            left.half_area() * float(count) + right_area[split] * float(right_count[split]);
        if (count > 0 && right_count[split] > 0 && cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_split = split;
        }
      }
    }
    if (best_axis < 0) continue;  // every centroid in one place: splitting gains nothing
    const float parent_area = bounds.half_area();
    const float leaf_cost = float(node.count);
    const float split_cost = kTraversalCost + (parent_area > 0.0f ? best_cost / parent_area : 0.0f);
    if (split_cost >= leaf_cost && node.count <= kMaxSahLeafTriangles) continue;

    const float lo = centroid_bounds.min_m[best_axis];
    const float bins_per_m = float(kSahBinCount) / (centroid_bounds.max_m[best_axis] - lo);
    auto middle = std::partition(
        items.begin() + task.begin, items.begin() + task.end, [&](const BuildItem& item) {
          int bin = std::min(kSahBinCount - 1, int((item.centroid[best_axis] - lo) * bins_per_m));
          return bin < best_split;
        });
    const uint32_t mid = uint32_t(middle - items.begin());
    const uint32_t left_child = uint32_t(nodes_.size());
    node.first = left_child;
    node.count = 0;
    nodes_.push_back(Node{});
    nodes_.push_back(Node{});
    pending.push_back({left_child, task.begin, mid, task.depth + 1});
    pending.push_back({left_child + 1, mid, task.end, task.depth + 1});
  }
}

template <bool kStopAtFirst>
Hit Bvh::traverse(const Ray& ray, const AcceptHit* accept) const {
  Hit best;
  if (triangles_.empty()) return best;
  const RayShear shear(ray);
  const glm::vec3 inverse_direction = safe_inverse(ray.direction);
  float t_max = ray.t_max;
  std::array<uint32_t, kStackSize> stack;
  int top = 0;
  if (slab_entry(nodes_[0].min_m, nodes_[0].max_m, ray.origin, inverse_direction, ray.t_min,
                 t_max) == std::numeric_limits<float>::infinity()) {
    return best;
  }
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (node.count > 0) {
      for (uint32_t i = node.first; i < node.first + node.count; ++i) {
        std::optional<Hit> hit = shear.intersect(triangles_[i]);
        if (!hit || hit->t >= t_max) continue;
        if (accept != nullptr && !(*accept)(original_index_[i], hit->barycentric)) continue;
        best = *hit;
        best.triangle = original_index_[i];
        if constexpr (kStopAtFirst) return best;
        t_max = hit->t;
      }
      continue;
    }
    const uint32_t left = node.first, right = node.first + 1;
    const float left_entry = slab_entry(nodes_[left].min_m, nodes_[left].max_m, ray.origin,
                                        inverse_direction, ray.t_min, t_max);
    const float right_entry = slab_entry(nodes_[right].min_m, nodes_[right].max_m, ray.origin,
                                         inverse_direction, ray.t_min, t_max);
    constexpr float kMiss = std::numeric_limits<float>::infinity();
    // Push the farther child first so the nearer one is visited first.
    if (left_entry <= right_entry) {
      if (right_entry != kMiss) stack[top++] = right;
      if (left_entry != kMiss) stack[top++] = left;
    } else {
      if (left_entry != kMiss) stack[top++] = left;
      stack[top++] = right;
    }
  }
  return best;
}

Hit Bvh::closest_hit(const Ray& ray) const { return traverse<false>(ray, nullptr); }

bool Bvh::any_hit(const Ray& ray) const { return bool(traverse<true>(ray, nullptr)); }

Hit Bvh::closest_hit(const Ray& ray, const AcceptHit& accept) const {
  return traverse<false>(ray, &accept);
}

bool Bvh::any_hit(const Ray& ray, const AcceptHit& accept) const {
  return bool(traverse<true>(ray, &accept));
}

}  // namespace hatchlight::reference
