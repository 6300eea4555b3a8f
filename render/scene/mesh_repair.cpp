#include "scene/mesh_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <deque>
#include <string_view>
#include <unordered_map>

#include <spdlog/fmt/fmt.h>

#include "scene/content_hash.h"

namespace hatchlight::scene {
namespace {

// Vertices closer than this fraction of the model's bounding-box diagonal are one: exporters'
// duplicates differ by float rounding (about 1e-7 relative), real neighbours by far more.
constexpr double kWeldToleranceFraction = 1e-6;
// A triangle whose doubled area is below this fraction of its longest edge squared has no area
// worth drawing (a corner within 1e-7 of the opposite edge's line).
constexpr double kDegenerateAreaFraction = 1e-7;

struct Merged {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
  std::uint64_t distinct_vertices = 0;
};

std::string mesh_name(const ImportedModel& model, std::size_t m) {
  const std::string& name = model.meshes[m].name;
  return model.meshes.size() == 1 && name.empty() ? std::string("mesh")
         : name.empty()                           ? fmt::format("mesh {}", m)
                                                  : fmt::format("mesh {} \"{}\"", m, name);
}

// The meshes as one list, each checked; vertices with the same position and normal (the file's
// own sharing, lost by formats like STL) become one, so only true duplicates count as welded.
control::Result<Merged, std::string> merge_checked(const ImportedModel& model) {
  Merged merged;
  struct ExactKey {
    std::array<float, 6> values;
    bool operator==(const ExactKey& other) const {
      return std::memcmp(values.data(), other.values.data(), sizeof(values)) == 0;
    }
  };
  struct ExactHash {
    std::size_t operator()(const ExactKey& key) const {
      return content_hash({reinterpret_cast<const char*>(key.values.data()), sizeof(key.values)});
    }
  };
  std::unordered_map<ExactKey, std::uint32_t, ExactHash> distinct;
  for (std::size_t m = 0; m < model.meshes.size(); ++m) {
    const ImportedMesh& mesh = model.meshes[m];
    if (mesh.indices.size() % 3 != 0) return mesh_name(model, m) + ": indices are not triangles";
    std::vector<std::uint32_t> local(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const glm::vec3& p = mesh.positions[v];
      for (int axis = 0; axis < 3; ++axis) {
        if (!std::isfinite(p[axis])) {
          return fmt::format("{}: vertex {} has a position that is not a finite number",
                             mesh_name(model, m), v);
        }
        if (std::abs(p[axis]) > kMaxModelCoordinate) {
          return fmt::format(
              "{}: vertex {} is {:g} from the origin; at most {:g} in the file's units",
              mesh_name(model, m), v, double(std::abs(p[axis])), double(kMaxModelCoordinate));
        }
      }
      ExactKey key{{p.x + 0.0f, p.y + 0.0f, p.z + 0.0f, 0.0f, 0.0f, 0.0f}};  // +0: -0 is 0
      if (v < mesh.normals.size()) std::memcpy(&key.values[3], &mesh.normals[v], sizeof(glm::vec3));
      const auto [it, added] = distinct.try_emplace(key, std::uint32_t(merged.positions.size()));
      if (added) merged.positions.push_back(p);
      local[v] = it->second;
    }
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
      if (mesh.indices[i] >= mesh.positions.size()) {
        return fmt::format("{}: index {} of triangle {} is past its {} vertices",
                           mesh_name(model, m), mesh.indices[i], i / 3, mesh.positions.size());
      }
      merged.indices.push_back(local[mesh.indices[i]]);
    }
  }
  merged.distinct_vertices = merged.positions.size();
  return merged;
}

// Vertices within `tolerance` of an earlier kept one take its index. Grid cells of twice the
// tolerance: a point's neighbours lie in the cells its tolerance box touches, 1 to 8 of them.
std::vector<std::uint32_t> weld(const std::vector<glm::vec3>& positions, double tolerance,
                                std::vector<glm::vec3>& kept) {
  std::vector<std::uint32_t> remap(positions.size());
  if (tolerance <= 0.0) {  // all at one point (or none)
    for (std::size_t v = 0; v < positions.size(); ++v) remap[v] = 0;
    if (!positions.empty()) kept.push_back(positions[0]);
    return remap;
  }
  const double cell = 2.0 * tolerance, tolerance2 = tolerance * tolerance;
  auto cell_key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return std::uint64_t(x) * 0x9E3779B97F4A7C15ull ^ std::uint64_t(y) * 0xC2B2AE3D27D4EB4Full ^
           std::uint64_t(z) * 0x165667B19E3779F9ull;
  };
  std::unordered_multimap<std::uint64_t, std::uint32_t> grid;
  grid.reserve(positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const glm::dvec3 p(positions[v]);
    const glm::dvec3 low = glm::floor((p - tolerance) / cell),
                     high = glm::floor((p + tolerance) / cell);
    std::int64_t found = -1;
    for (double x = low.x; x <= high.x && found < 0; ++x) {
      for (double y = low.y; y <= high.y && found < 0; ++y) {
        for (double z = low.z; z <= high.z && found < 0; ++z) {
          auto [first, last] =
              grid.equal_range(cell_key(std::int64_t(x), std::int64_t(y), std::int64_t(z)));
          for (auto it = first; it != last; ++it) {
            const glm::dvec3 d = glm::dvec3(kept[it->second]) - p;
            if (glm::dot(d, d) <= tolerance2) {
              found = it->second;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = std::int64_t(kept.size());
      kept.push_back(positions[v]);
      const glm::dvec3 home = glm::floor(p / cell);
      grid.emplace(cell_key(std::int64_t(home.x), std::int64_t(home.y), std::int64_t(home.z)),
                   std::uint32_t(found));
    }
    remap[v] = std::uint32_t(found);
  }
  return remap;
}

bool degenerate(const std::vector<glm::vec3>& p, std::uint32_t a, std::uint32_t b,
                std::uint32_t c) {
  if (a == b || b == c || c == a) return true;
  const glm::dvec3 ab = glm::dvec3(p[b]) - glm::dvec3(p[a]),
                   ac = glm::dvec3(p[c]) - glm::dvec3(p[a]),
                   bc = glm::dvec3(p[c]) - glm::dvec3(p[b]);
  const double longest2 = std::max({glm::dot(ab, ab), glm::dot(ac, ac), glm::dot(bc, bc)});
  return glm::length(glm::cross(ab, ac)) <= kDegenerateAreaFraction * longest2;
}

// Triangles turned so that neighbours across each two-triangle edge run it opposite ways, in
// each piece where that is possible; a closed piece then faces out (positive signed volume), an
// open one keeps the winding most of its triangles had. Returns how many were turned.
std::uint64_t orient(const std::vector<glm::vec3>& positions, std::vector<std::uint32_t>& indices,
                     const TriangleEdges& edges, std::uint64_t& components,
                     std::uint64_t& non_orientable) {
  const std::size_t triangles = indices.size() / 3;
  // Neighbours across two-triangle edges, and whether they run that edge the same way.
  std::vector<std::uint32_t> first(triangles + 1, 0);
  for (std::size_t e = 0; e < edges.count(); ++e) {
    if (edges.use_count(e) != 2) continue;
    ++first[edges.uses[edges.offsets[e]].triangle + 1];
    ++first[edges.uses[edges.offsets[e] + 1].triangle + 1];
  }
  for (std::size_t t = 0; t < triangles; ++t) first[t + 1] += first[t];
  std::vector<std::pair<std::uint32_t, bool>> neighbours(first[triangles]);
  std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
  std::vector<bool> open_piece_edge(triangles, false);
  for (std::size_t e = 0; e < edges.count(); ++e) {
    const TriangleEdges::Use* use = &edges.uses[edges.offsets[e]];
    if (edges.use_count(e) != 2) {
      for (std::uint32_t u = 0; u < edges.use_count(e); ++u)
        open_piece_edge[use[u].triangle] = true;
      continue;
    }
    const bool same_way = use[0].forward == use[1].forward;
    neighbours[fill[use[0].triangle]++] = {use[1].triangle, same_way};
    neighbours[fill[use[1].triangle]++] = {use[0].triangle, same_way};
  }
  constexpr std::uint32_t kUnseen = ~0u;
  std::vector<std::uint32_t> piece(triangles, kUnseen);
  std::vector<bool> flip(triangles, false);
  std::vector<std::uint32_t> members;
  std::uint64_t turned = 0;
  for (std::size_t seed = 0; seed < triangles; ++seed) {
    if (piece[seed] != kUnseen) continue;
    const auto id = std::uint32_t(components++);
    members.assign(1, std::uint32_t(seed));
    piece[seed] = id;
    bool orientable = true, closed = true;
    for (std::size_t i = 0; i < members.size(); ++i) {
      const std::uint32_t t = members[i];
      closed = closed && !open_piece_edge[t];
      for (std::uint32_t n = first[t]; n < first[t + 1]; ++n) {
        const auto [other, same_way] = neighbours[n];
        const bool wanted = flip[t] != same_way;
        if (piece[other] == kUnseen) {
          piece[other] = id;
          flip[other] = wanted;
          members.push_back(other);
        } else if (flip[other] != wanted) {
          orientable = false;
        }
      }
    }
    if (!orientable) {
      ++non_orientable;
      continue;  // no winding is right everywhere: leave it as the file has it
    }
    std::uint64_t flips = 0;
    double volume6 = 0.0;
    const glm::dvec3 origin(positions[indices[3 * seed]]);
    for (std::uint32_t t : members) {
      flips += flip[t];
      glm::dvec3 a = glm::dvec3(positions[indices[3 * t]]) - origin,
                 b = glm::dvec3(positions[indices[3 * t + 1]]) - origin,
                 c = glm::dvec3(positions[indices[3 * t + 2]]) - origin;
      if (flip[t]) std::swap(b, c);
      volume6 += glm::dot(a, glm::cross(b, c));
    }
    const bool invert = closed ? volume6 < 0.0 : 2 * flips > members.size();
    for (std::uint32_t t : members) {
      if (flip[t] == invert) continue;
      std::swap(indices[3 * t + 1], indices[3 * t + 2]);
      ++turned;
    }
  }
  return turned;
}

}  // namespace

control::Result<RepairedMesh, std::string> repair_mesh(const ImportedModel& model) {
  auto merged_or = merge_checked(model);
  if (!merged_or) return merged_or.error();
  Merged& merged = merged_or.value();
  RepairedMesh out;
  RepairReport& report = out.report;
  report.imported_vertices = merged.distinct_vertices;
  report.imported_triangles = merged.indices.size() / 3;
  if (merged.indices.empty()) return std::string("nothing to draw: the file has no triangles");

  Aabb box = Aabb::empty();
  for (const glm::vec3& p : merged.positions) box.expand(p);
  const double diagonal = glm::distance(glm::dvec3(box.min_m), glm::dvec3(box.max_m));
  std::vector<glm::vec3> welded;
  const std::vector<std::uint32_t> remap =
      weld(merged.positions, kWeldToleranceFraction * diagonal, welded);
  report.welded_vertices = merged.positions.size() - welded.size();

  // Degenerate and repeated triangles out (a repeat in either winding: the same three vertices).
  std::vector<std::uint32_t> kept;
  kept.reserve(merged.indices.size());
  std::vector<std::array<std::uint32_t, 4>> sorted;  // sorted corners, then the triangle
  for (std::size_t i = 0; i < merged.indices.size(); i += 3) {
    const std::uint32_t a = remap[merged.indices[i]], b = remap[merged.indices[i + 1]],
                        c = remap[merged.indices[i + 2]];
    if (degenerate(welded, a, b, c)) {
      ++report.degenerate_triangles;
      continue;
    }
    std::array<std::uint32_t, 3> corners{a, b, c};
    std::sort(corners.begin(), corners.end());
    sorted.push_back({corners[0], corners[1], corners[2], std::uint32_t(kept.size() / 3)});
    kept.insert(kept.end(), {a, b, c});
  }
  if (kept.empty()) {
    return fmt::format("nothing to draw: all {} triangles are degenerate",
                       report.imported_triangles);
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<bool> repeat(kept.size() / 3, false);
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    if (std::equal(sorted[i].begin(), sorted[i].begin() + 3, sorted[i - 1].begin())) {
      repeat[sorted[i][3]] = true;
      ++report.repeated_triangles;
    }
  }
  // Only the vertices still used, in first-use order.
  std::vector<std::uint32_t> compact(welded.size(), ~0u);
  for (std::size_t t = 0; t < repeat.size(); ++t) {
    if (repeat[t]) continue;
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& index = compact[kept[3 * t + k]];
      if (index == ~0u) {
        index = std::uint32_t(out.positions.size());
        out.positions.push_back(welded[kept[3 * t + k]]);
      }
      out.indices.push_back(index);
    }
  }
  const TriangleEdges edges = triangle_edges(out.indices);
  std::uint64_t components = 0, non_orientable = 0;
  report.flipped_triangles = orient(out.positions, out.indices, edges, components, non_orientable);
  report.topology =
      measure_topology(edges, std::uint32_t(out.positions.size()), components, non_orientable);
  return out;
}

std::string describe_repair(const RepairReport& report) {
  std::vector<std::string> parts;
  auto add = [&](std::uint64_t count, std::string_view what) {
    if (count > 0) parts.push_back(fmt::format("{} {}", count, what));
  };
  add(report.welded_vertices, "duplicate vertices welded");
  add(report.degenerate_triangles, "degenerate triangles dropped");
  add(report.repeated_triangles, "repeated triangles dropped");
  add(report.flipped_triangles, "triangles turned to a consistent winding");
  if (parts.empty()) parts.push_back("nothing repaired");
  const MeshTopology& topology = report.topology;
  if (topology.closed()) {
    parts.push_back("closed");
  } else {
    if (topology.boundary_edges > 0) {
      parts.push_back(fmt::format("open: {} holes ({} boundary edges)", topology.holes,
                                  topology.boundary_edges));
    }
    if (topology.non_manifold_edges > 0) {
      parts.push_back(fmt::format("non-manifold: {} edges", topology.non_manifold_edges));
    }
    if (topology.non_orientable_components > 0) {
      parts.push_back(fmt::format("non-orientable: {} pieces", topology.non_orientable_components));
    }
  }
  if (topology.components > 1) parts.push_back(fmt::format("{} pieces", topology.components));
  return fmt::format("{}", fmt::join(parts, ", "));
}

}  // namespace hatchlight::scene
