#pragma once
// A model's triangles made fit to draw and to shadow, once at load (pure CPU, no GL): its meshes
// merged into one, checked (indices in range, finite positions within a bound), duplicated
// vertices welded, degenerate and repeated triangles dropped, winding made consistent per
// connected piece where it can be, and outward where the piece is closed. What was repaired and
// what the mesh is (closed, manifold, holes) is reported, once per model, in one log line.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "control/util/result.h"
#include "scene/mesh.h"
#include "scene/mesh_topology.h"
#include "scene/model_import.h"

namespace hatchlight::scene {

struct RepairReport {
  std::uint64_t imported_vertices = 0;  // distinct (position, normal) pairs in the file
  std::uint64_t imported_triangles = 0;
  std::uint64_t welded_vertices = 0;       // merged into another at (nearly) the same position
  std::uint64_t degenerate_triangles = 0;  // dropped: two corners one vertex, or no area
  std::uint64_t repeated_triangles = 0;    // dropped: the same three vertices again
  std::uint64_t flipped_triangles = 0;     // turned to agree with their neighbours / outward
  MeshTopology topology;                   // of what is kept
  bool operator==(const RepairReport&) const = default;
};

struct RepairedMesh {
  std::vector<glm::vec3> positions;  // welded, each used
  std::vector<std::uint32_t> indices;
  RepairReport report;
};

// Positions whose magnitude passes this (in the file's units) are refused: a float keeps only
// about 0.1 mm at 10^6 m, and a hostile file's 1e30 would overflow the bounds' arithmetic.
inline constexpr float kMaxModelCoordinate = 1e7f;

// The error, for the caller to prefix with the path: "mesh 2 "body": index 9 of triangle 4 is
// past its 3 vertices", "vertex 17 has a position that is not a finite number", "nothing to
// draw: every triangle is degenerate".
control::Result<RepairedMesh, std::string> repair_mesh(const ImportedModel& model);

// "1 204 duplicate vertices welded, 37 degenerate triangles dropped, open: 3 holes", or
// "nothing repaired, closed". Mentions only what happened, and always the topology.
std::string describe_repair(const RepairReport& report);

}  // namespace hatchlight::scene
